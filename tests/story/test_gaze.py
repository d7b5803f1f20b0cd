"""`Sally looks away.` / `Sally looks back.`: checked against the literal Definition 3."""

from __future__ import annotations

from itertools import product

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.support.literal_del import LiteralStory, sees
from tests.support.storytelling import tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.formulas import Atom, Sees, believes_chain

AGENTS = ("A", "B", "C")
OBJECTS = ("marble",)
CONTAINERS = ("box 1", "box 2")


@pytest.mark.parametrize(
    ("line", "away"),
    [
        ("Sally looks away.", True),
        ("Sally looked away.", True),
        ("Sally turns away.", True),
        ("Sally looks back.", False),
        ("Sally turned back.", False),
    ],
)
def test_the_sentences(line, away):
    (gaze,) = parse_line(line)
    assert gaze == ast.Gaze(ast.Name("Sally"), away)


def test_who_looks_away_misses_the_move_and_the_others_know_it():
    session = tell(
        "Sally and Anne are in the room.\n"
        "Sally puts the marble in box 1.\n"
        "Sally looks away.\n"
        "Anne moves the marble to box 2."
    )
    engine = session.story.engine
    assert engine.holds(believes_chain(["Sally"], Atom("In", ("marble", "box 1"))))
    assert engine.holds(believes_chain(["Anne", "Sally"], Atom("In", ("marble", "box 1"))))
    assert not engine.holds(Sees("Sally", "Anne"))
    assert engine.holds(believes_chain(["Anne"], Sees("Anne", "Sally")))
    session.feed("Sally looks back.")
    session.feed("Anne moves the marble to box 1.")
    assert session.story.engine.holds(believes_chain(["Sally"], Atom("In", ("marble", "box 1"))))
    assert session.story.engine.holds(Sees("Sally", "Anne"))


def test_looking_away_outside_the_room_is_refused_and_changes_nothing():
    session = tell("Anne enters.")
    with pytest.raises(TomError, match="Sally is not in the room, so cannot look away"):
        session.feed("Sally looks away.")
    assert list(session.story.world.agents) == ["Anne"]


def test_with_named_rooms_only_the_agents_own_room_counts():
    session = tell(
        "Sally entered the kitchen.\nAnne entered the kitchen.\nBob entered the hall.\nSally looks away."
    )
    engine = session.story.engine
    assert not engine.holds(Sees("Sally", "Anne"))
    assert engine.holds(Sees("Anne", "Sally"))
    assert not engine.holds(believes_chain(["Bob"], Sees("Bob", "Sally")))


@pytest.mark.parametrize(
    ("enters", "leaves"), [("enters the room", "leaves the room"), ("entered the hall", "exited the hall")]
)
def test_someone_leaving_makes_those_who_stay_see_each_other_again(enters, leaves):
    """Section 5.1: after Φ changes, all in it are co-present, one who had looked away too; in a
    named room as in the paper's one room, so Sally sees the move made after Bob left."""
    session = tell(
        f"Sally {enters}.\nAnne {enters}.\nBob {enters}.\nSally puts the marble in box 1.\n"
        f"Sally looks away.\nBob {leaves}.\nAnne moves the marble to box 2."
    )
    engine = session.story.engine
    assert engine.holds(Sees("Sally", "Anne")) and engine.holds(
        believes_chain(["Anne"], Sees("Sally", "Anne"))
    )
    assert engine.holds(believes_chain(["Sally"], Atom("In", ("marble", "box 2"))))
    assert engine.holds(believes_chain(["Anne", "Sally"], Atom("In", ("marble", "box 2"))))
    assert engine.holds(believes_chain(["Bob"], Atom("In", ("marble", "box 1"))))


@st.composite
def gaze_stories(draw) -> list[tuple[str, ...]]:
    """Events of the paper's language with looking away and back: (kind, agent, obj, container)."""
    present: set[str] = set()
    placed = False
    events: list[tuple[str, ...]] = []
    for _ in range(draw(st.integers(1, 10))):
        agent = draw(st.sampled_from(AGENTS))
        if agent not in present:
            events.append(("enter", agent))
            present.add(agent)
            continue
        kind = draw(st.sampled_from(["leave", "move", "away", "back"]))
        container = draw(st.sampled_from(CONTAINERS))
        if kind == "leave":
            present.discard(agent)
            events.append(("leave", agent))
        elif kind == "move":
            events.append(("move" if placed else "put", agent, "marble", container))
            placed = True
        else:
            events.append((kind, agent))
    return events


def _sentence(event: tuple[str, ...]) -> str:
    kind, agent, *rest = event
    return {
        "enter": f"{agent} enters.",
        "leave": f"{agent} leaves.",
        "away": f"{agent} looks away.",
        "back": f"{agent} looks back.",
        "put": f"{agent} puts the marble in {rest[-1]}." if rest else "",
        "move": f"{agent} moves the marble to {rest[-1]}." if rest else "",
    }[kind]


def _literal(events: list[tuple[str, ...]]) -> LiteralStory:
    story = LiteralStory(AGENTS, CONTAINERS)
    story.begin()
    for kind, agent, *rest in events:
        if kind == "enter":
            story.enter(agent)
        elif kind == "leave":
            story.leave(agent)
        elif kind == "put":
            story.put(agent, rest[0], rest[1])
        elif kind == "move":
            story.move(agent, rest[0], rest[1])
        else:
            others = story.present - {agent}
            if others:
                story.act(agent, {(kind == "back", sees(agent, k)) for k in others})
    return story


@given(gaze_stories())
def test_looking_away_and_back_is_definition_3(events):
    session = tell("\n".join(_sentence(e) for e in events))
    literal = _literal(events).current()
    named = list(session.story.world.agents)
    for depth in range(3):
        for chain in product(named, repeat=depth):
            for container in CONTAINERS:
                formula = believes_chain(list(chain), Atom("In", ("marble", container)))
                assert session.story.engine.holds(formula) == literal.satisfies(formula), (formula, events)
            for i, j in product(named, repeat=2):
                formula = believes_chain(list(chain), Sees(i, j))
                assert session.story.engine.holds(formula) == literal.satisfies(formula), (formula, events)
