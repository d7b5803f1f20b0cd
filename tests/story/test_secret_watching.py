"""Secret watching: edge-conditioned observability, and the general engine equal to the core.

The general engine decides observers world by world; without secret watching or telling
it must answer exactly as Definition 3 (ExplicitEngine) and the fast ViewEngine do.
"""

from __future__ import annotations

from itertools import product

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.support.paper_stories import AGENTS, CONTAINERS, OBJECTS, paper_stories
from tests.support.storytelling import SCENARIOS, answer, tell
from tomcli.errors import TomError
from tomcli.logic.actions import Action, Assignment, PresenceChange, WatchAction
from tomcli.logic.engines import preferring
from tomcli.logic.engines.general.engine import GeneralEngine
from tomcli.logic.formulas import Sees, believes_chain, in_atom
from tomcli.story.session import Session


def beliefs(engine, agents=AGENTS, depth: int = 3) -> dict:
    """Every `B_i1 … B_ik In(o, c)` and `B_i1 … B_ik (i ◁ j)` up to `depth`, with its value."""
    out = {}
    for k in range(depth + 1):
        for chain in product(agents, repeat=k):
            for obj, container in product(OBJECTS, CONTAINERS):
                formula = believes_chain(chain, in_atom(obj, container))
                out[str(formula)] = engine.holds(formula)
            for i, j in product(agents, repeat=2):
                formula = believes_chain(chain, Sees(i, j))
                out[str(formula)] = engine.holds(formula)
    return out


@given(paper_stories())
def test_general_engine_equals_the_papers_semantics_without_the_new_features(lines):
    answers = []
    for engine in ("general", "explicit", "view"):
        session = Session("<test>", preferring(engine))
        for line in lines:
            session.feed(line)
        answers.append(beliefs(session.story.engine, list(session.story.world.agents)))
    assert answers[0] == answers[1], lines
    assert answers[0] == answers[2], lines


ROOMS = {"kitchen": ("box 1", "box 2"), "hall": ("box 3",)}


@st.composite
def room_stories(draw) -> list[str]:
    """A valid story with named rooms (the benchmarks' stories): entering, exiting, moving, narrating."""
    lines: list[str] = []  # a container is in the room where it is first used
    room_of: dict[str, str] = {}
    if draw(st.booleans()):
        lines.append("A, B and C entered the kitchen.")
        room_of = dict.fromkeys(AGENTS, "kitchen")
    where: dict[str, tuple[str, str]] = {}
    for _ in range(draw(st.integers(1, 12))):
        agent = draw(st.sampled_from(AGENTS))
        if agent not in room_of:
            room_of[agent] = draw(st.sampled_from(sorted(ROOMS)))
            lines.append(f"{agent} entered the {room_of[agent]}.")
            continue
        room, obj = room_of[agent], draw(st.sampled_from(OBJECTS))
        container = draw(st.sampled_from(ROOMS[room]))
        kind = draw(st.sampled_from(["exit", "move", "narrate"]))
        if kind == "exit":
            lines.append(f"{agent} exited the {room_of.pop(agent)}.")
        elif kind == "move" and where.get(obj, ("", ""))[1] == room and where[obj][0] != container:
            lines.append(f"{agent} moved the {obj} to the {container}.")
            where[obj] = (container, room)
        elif kind == "narrate" and obj not in where:
            lines.append(f"The {obj} is in the {container}.")
            where[obj] = (container, room)
    return lines


@given(room_stories(), st.booleans())
def test_general_engine_equals_definition_3_on_stories_with_named_rooms(lines, open_containers):
    answers = []
    for engine in ("general", "explicit"):
        session = Session("<test>", preferring(engine), open_containers=open_containers)
        for line in lines:
            session.feed(line)
        answers.append(beliefs(session.story.engine, list(session.story.world.agents)))
    assert answers[0] == answers[1], lines


def test_a_story_keeps_the_fast_engine_until_someone_watches():
    session = tell("Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.")
    assert session.story.engine_name == "view"
    session.feed("Sally secretly watches Anne.")
    assert session.story.engine_name == "general"
    assert answer(session, "Where does Anne believe that Sally believes the marble is?") == ("basket",)


@pytest.mark.parametrize(
    "watching", ["Sally secretly watches Anne.", "Sally watches Anne through the window."]
)
def test_the_papers_window_variant(watching):
    session = tell(
        "Sally and Anne are in the room.\n"
        "Sally puts the marble in the basket.\n"
        "Sally leaves the room.\n"
        f"{watching}\n"
        "Anne moves the marble to the box."
    )
    assert answer(session, "Where does Sally believe the marble is?") == ("box",)
    assert answer(session, "Where does Anne believe the marble is?") == ("box",)
    assert answer(session, "Where does Anne believe that Sally believes the marble is?") == ("basket",)
    assert answer(session, "Where does Sally believe Anne believes Sally believes the marble is?") == (
        "basket",
    )


def test_without_the_window_sally_keeps_the_false_belief():
    session = tell((SCENARIOS / "sally_anne.tom").read_text().split("# Example 4")[0])
    assert answer(session, "Where does A believe the red cube is?") == ("box 1",)


def test_secret_means_unnoticed_even_by_those_who_see_the_watcher():
    base = "A, B and C are in the room.\nThe cube is in box 1.\nA leaves.\nB leaves.\n"
    # A and B are both outside; B keeps an eye on A, then A starts watching C.
    secret = tell(base + "B watches A through the window.\nA secretly watches C.")
    open_ = tell(base + "B watches A through the window.\nA watches C through the window.")
    question = "Does B believe that A sees C?"
    assert answer(secret, question) is False  # B saw A, but not A starting to watch
    assert answer(open_, question) is True  # B saw A start watching C
    for session in (secret, open_):
        session.feed("C moves the cube to box 2.")
        assert answer(session, "Where does A believe the cube is?") == ("box 2",)
        assert answer(session, "Where does B believe that A believes the cube is?") == ("box 1",)


def test_the_watch_survives_someone_elses_presence_change():
    session = tell((SCENARIOS / "beyond_third_order.tom").read_text().split("B leaves the room.")[0])
    session.feed("B leaves the room.")
    assert answer(session, "Does A see C?") is True
    assert answer(session, "Does B believe that A sees C?") is False


def test_stopping_ends_the_watch_in_reality_and_in_the_watchers_mind():
    session = tell((SCENARIOS / "beyond_window.tom").read_text().split("Sally stops watching.")[0])
    session.feed("Sally stops watching Anne.")
    assert answer(session, "Does Sally see Anne?") is False
    assert answer(session, "Does Sally believe that Sally sees Anne?") is False
    with pytest.raises(TomError, match="not watching anyone"):
        session.feed("Sally stops watching.")


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("Sally secretly watches Sally.", "cannot watch themself"),
        ("Anne secretly watches Sally.", "already sees"),
        ("Anne stops watching.", "not watching anyone"),
    ],
)
def test_bad_watching_is_refused_with_a_position(line, message):
    session = tell("Sally and Anne are in the room.\nSally puts the marble in the basket.")
    with pytest.raises(TomError, match=message) as caught:
        session.feed(line, 3)
    assert caught.value.line == 3 and caught.value.column
    assert session.story.engine_name == "view"


@pytest.mark.parametrize(("secret", "noticed"), [(True, False), (False, True)])
def test_a_watch_is_noticed_by_those_who_see_the_watcher_unless_secret(secret, noticed):
    engine = GeneralEngine(["A", "B", "C"], [Sees("B", "A"), Sees("B", "C")])
    engine.apply(WatchAction(Action("A", frozenset({Assignment(Sees("A", "C"), True)})), secret))
    assert engine.holds(Sees("A", "C")) and engine.watched == {("A", "C")}
    assert engine.holds(believes_chain(["B"], Sees("A", "C"))) is noticed
    engine.apply(Action("C", frozenset({Assignment(in_atom("cube", "box"), True)})))
    assert engine.holds(believes_chain(["A"], in_atom("cube", "box")))
    assert engine.holds(believes_chain(["B", "A"], in_atom("cube", "box"))) is noticed
    assert not engine.holds(believes_chain(["C", "A"], in_atom("cube", "box")))
    engine.apply(PresenceChange("A", frozenset({"A", "C"})))
    assert not engine.holds(Sees("B", "A"))


def test_scenarios_with_watching_pass():
    for path in sorted(SCENARIOS.glob("beyond_*.tom")):
        session = Session(str(path))
        for number, line in enumerate(path.read_text().splitlines(), start=1):
            for reply in session.feed(line, number):
                assert reply.passed is not False, (
                    f"{path.name}:{number}: {reply.question} -> {reply.answer.say}"
                )


def test_stopping_a_watch_that_never_began_is_refused_with_both_ways_to_begin_one():
    session = Session("<test>")
    session.feed("Sally and Anne are in the room.")
    with pytest.raises(TomError, match="Sally is not watching anyone") as refused:
        session.feed("Sally stops watching.")
    assert "'Sally watches … through the window'" in (refused.value.hint or "")
    assert "'Sally secretly watches …'" in (refused.value.hint or "")
