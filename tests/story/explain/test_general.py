"""`Why …?` on the general engine (tomcli/story/explain/general.py): watching and telling.

The faithfulness property: on random stories with watching and telling (and, told on the
general engine, with named rooms and open containers), replaying the story's actions on the
general engine with every assignment to φ's atom taken out (of moves, and of the change a
telling's hearer may come to believe) but those of the events the explanation names as seen
(with or without those it names as missed) gives the same answer at the view.  Events before a
telling about the object stay as they were (`_replayed` says why).
"""

from __future__ import annotations

from dataclasses import replace

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support import room_stories as rooms
from tests.support.examples import examples
from tests.support.general_stories import CHAINS, CONTAINERS, OBJECTS, plans, story_lines
from tests.support.storytelling import SAW_ONESELF, say, told
from tomcli.errors import TomError
from tomcli.logic.actions import Action, Claim, GeneralSpec, Tell, Witnessed
from tomcli.logic.engines import create
from tomcli.logic.engines.general.histories import Said, events
from tomcli.logic.formulas import Atom, GroundAtom, in_atom
from tomcli.story.explain.explanation import Explanation, Target, explain
from tomcli.story.session import Session

WINDOW = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Sally watches Anne through the window.
Anne moves the marble to the box."""
LIE = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne moves the marble to the box.
Anne writes to Sally that the marble is in the crate."""


# ---------------------------------------------------------------- watching


def test_a_watcher_saw_what_happened_out_of_the_room():
    session = told(WINDOW)
    assert session.story.engine_name == "general"
    assert say(session, "Why does Sally believe the marble is in the box?") == (
        "Sally saw Anne move the marble to the box (line 5)."
    )


def test_who_did_not_notice_the_watch_thinks_the_watcher_missed_the_move():
    session = told(WINDOW)
    assert say(session, "Why does Anne believe that Sally believes the marble is in the basket?") == (
        "Anne and Sally both saw Sally put the marble in the basket (line 2). Anne thinks Sally did not "
        "see Anne move the marble to the box (line 5): Sally had left the room (line 3); Anne did not "
        "notice that Sally watches Anne through the window (line 4)."
    )


def test_a_secret_watch_is_the_reason_too():
    session = told(WINDOW.replace("watches Anne through the window", "secretly watches Anne"))
    answer = say(session, "Why does Anne believe that Sally believes the marble is in the basket?")
    assert answer.endswith("Anne did not notice that Sally secretly watches Anne (line 4).")


def test_a_missed_move_after_the_watch_ended_names_the_exit():
    session = told(WINDOW + "\nSally stops watching.\nAnne moves the marble to the basket.")
    assert say(session, "Why does Sally believe the marble is in the box?") == (
        "Sally saw Anne move the marble to the box (line 5). Sally did not see Anne move the marble to "
        "the basket (line 7): Sally had stopped watching (line 6)."
    )


# ---------------------------------------------------------------- telling


def test_a_believed_lie_is_explained_by_the_telling():
    session = told(LIE)
    assert say(session, "Why does Sally believe the marble is in the crate?") == (
        "Sally believed Anne: Anne told Sally that the marble is in the crate (line 5)."
    )
    assert say(session, "Why does Anne believe the marble is in the box?") == (
        "Anne moved the marble to the box (line 4). Anne told Sally that the marble is in the crate (line 5)."
    )


def test_a_telling_missed_is_explained_by_the_exit_that_took_the_speaker_out_of_sight():
    """Every presence change sets who sees whom again; the reason is the one that changed it."""
    session = told(
        """
        Sally, Anne and Bob are in the room.
        Sally puts the marble in the basket.
        Sally leaves.
        Anne moves the marble to the box.
        Anne leaves the room.
        Bob wrote to Anne that the marble is in the basket.
        """
    )
    assert say(session, "Why does Sally believe the marble is in the basket?").endswith(
        "Sally did not see Bob tell Anne that the marble is in the basket (line 6): Sally had left the "
        "room (line 3)."
    )


def test_a_telling_not_trusted_says_the_policy():
    session = told("Agents trust nobody.\n" + LIE.replace("crate", "box") + "\nSally enters the room.")
    answer = say(session, "Why does Sally believe the marble is in the basket?")
    assert answer.endswith(
        "Anne told Sally that the marble is in the box (line 6), but Sally did not believe it: "
        "agents trust nobody (line 1)."
    ), answer
    assert "Sally heard Anne tell Sally" not in answer


def test_a_hearer_told_in_public_heard_the_announcement():
    session = told(
        "Agents trust nobody.\n"
        + WINDOW.replace("Sally watches Anne through the window", "Sally enters the room")
        + "\nAnne announces that the marble is in the crate."
    )
    answer = say(session, "Why does Sally believe the marble is in the basket?")
    assert answer.endswith(
        "Sally heard Anne announce that the marble is in the crate (line 7) but did not believe it: "
        "agents trust nobody (line 1)."
    ), answer


def test_a_trust_policy_no_file_has_is_named_without_a_line():
    """`tom eval hitom` tells `Agents trust those who left after them.` before each story (line 0)."""
    session = told("Agents trust nobody.\n" + LIE.replace("crate", "box") + "\nSally enters the room.")
    target = Target(("Sally",), in_atom("marble", "basket"))
    explanation = explain(session.story, target, lambda index: (index, ""))
    assert explanation.say.endswith("but Sally did not believe it: agents trust nobody."), explanation.say


def test_a_bystander_saw_them_talk_but_did_not_hear_what():
    session = told(
        "Sally, Anne and Bob are in the room.\nSally puts the marble in the basket.\n"
        "Anne privately told Sally that the marble is in the box."
    )
    assert say(session, "Why does Bob believe the marble is in the basket?") == (
        "Bob saw Sally put the marble in the basket (line 2). Bob saw Anne tell Sally something (line 3) "
        "but did not hear what."
    )
    assert say(session, "Why does Bob believe that Sally believes the marble is in the basket?") == (
        "No. Bob is not sure where Sally believes the marble is. Bob saw Anne tell Sally something "
        "(line 3) but did not hear what: if it was that the marble is in the box, Sally believed it."
    )


def test_who_did_not_see_the_telling_says_why():
    session = told(
        "Sally, Anne and Bob are in the room.\nSally puts the marble in the basket.\nBob leaves the room.\n"
        "Anne announces that the marble is in the box."
    )
    assert say(session, "Why does Bob believe the marble is in the basket?") == (
        "Bob saw Sally put the marble in the basket (line 2). Bob did not see Anne announce that the "
        "marble is in the box (line 4): Bob had left the room (line 3)."
    )


def test_the_explain_option_and_json_on_the_general_engine():
    session = Session("<test>", explain=True)
    for number, line in enumerate(LIE.splitlines(), start=1):
        session.feed(line, number)
    (reply,) = session.feed("Where does Sally believe the marble is?")
    assert reply.because is not None and reply.because.available
    assert reply.to_json()["because"] == [
        {
            "line": 5,
            "sentence": "Anne writes to Sally that the marble is in the crate",
            "seen": True,
            "reason": "Sally believed it",
        }
    ]


def test_every_world_records_the_events_that_made_it():
    """A world's label is s0 changed by the assignments of the events on its record (for where
    things are: who sees whom is also changed by presence changes, which are public)."""
    session = told(LIE)
    model = session.story.engine.plausibility_model()
    actions = session.story.actions
    for label in model.labels:
        atoms = {atom for atom in session.story.initial_facts if isinstance(atom, Atom)}
        for step, event in sorted(events(label).items()):
            spec = actions[step]
            if isinstance(event, Said):
                change = event.repair if event.hidden else frozenset()
            else:
                change = spec.assignments if isinstance(spec, (Action, Witnessed)) else frozenset()
            atoms |= {a.atom for a in change if a.positive}
            atoms -= {a.atom for a in change if not a.positive}
        assert atoms == {atom for atom in label if isinstance(atom, Atom)}


# ---------------------------------------------------------------- faithfulness on random stories


def _without(spec: GeneralSpec, atom: GroundAtom) -> GeneralSpec:
    """The action with every assignment to `atom` taken out (a telling's: of the changes it may make true)."""
    if isinstance(spec, Action):
        return Action(spec.actor, frozenset(a for a in spec.assignments if a.atom != atom))
    if isinstance(spec, Witnessed):
        return Witnessed(frozenset(a for a in spec.assignments if a.atom != atom), spec.observers)
    if isinstance(spec, Tell):
        repair = frozenset(a for a in spec.repair if a.atom != atom)
        alternatives = tuple(
            Claim(c.formula, frozenset(a for a in c.repair if a.atom != atom)) for c in spec.alternatives
        )
        return replace(spec, repair=repair, alternatives=alternatives)
    return spec


def _replayed(session: Session, explanation: Explanation, keep_missed: bool) -> bool:
    """The answer after replaying with the atom's assignments taken out of the events not named
    (and, unless `keep_missed`, of those named as missed) — but not of events a telling about the
    object comes after: a telling reads where the object is when it is told (is the claim true,
    does the speaker believe it), so those stay as they were."""
    story, target = session.story, explanation.target
    kept = {step for event in explanation.because if event.seen or keep_missed for step in event.times}
    obj = target.atom.args[0]
    tellings = [
        step
        for step, action in enumerate(story.actions)
        if isinstance(action, Tell) and any(a.atom.args[0] == obj for a in action.repair)
    ]
    engine = create("general", list(story.world.agents), story.initial_facts)
    for step, action in enumerate(story.actions):
        told_after = any(telling > step for telling in tellings)
        engine.apply(action if step in kept or told_after else _without(action, target.atom))
    return engine.holds(target.formula)


def _assert_faithful(session: Session, target: Target) -> None:
    explanation = explain(session.story, target, lambda index: (index + 1, ""))
    assert explanation.available
    answer = session.story.holds(target.formula)
    assert not SAW_ONESELF.search(explanation.say), explanation.say
    assert _replayed(session, explanation, keep_missed=False) == answer, (target, explanation.say)
    assert _replayed(session, explanation, keep_missed=True) == answer, (target, explanation.say)


@settings(max_examples=examples(2))
@given(plans, st.integers(0, len(CHAINS) - 1), st.integers(0, 1))
def test_explanations_are_faithful_on_random_stories_with_watching_and_telling(plan, chain, obj):
    trust, steps = plan
    session = Session("<test>", engines=("general",))  # also the stories the fast engine could tell
    for number, line in enumerate(story_lines(trust, steps), start=1):
        mark = session.mark()
        try:
            session.feed(line, number)
        except TomError:
            continue  # refused, and nothing changed: the story goes on without it
        if session.story.engine.past_bound is not None:  # no more worlds, so nothing to explain from
            session.rollback(mark)
    named = set(session.story.world.agents)
    for container in CONTAINERS:
        if set(CHAINS[chain]) <= named:
            _assert_faithful(session, Target(CHAINS[chain], in_atom(OBJECTS[obj], container)))


@given(
    st.lists(st.tuples(st.integers(0, 2), st.integers(0, 5), st.integers(0, 5)), max_size=14), st.booleans()
)
def test_explanations_are_faithful_on_the_general_engine_with_named_rooms(draws, open_containers):
    session = Session("<test>", engines=("general",), open_containers=open_containers)
    lines = rooms.SETUP + rooms.plan(draws, rooms.Literal(open_containers))
    for number, line in enumerate(lines, start=1):
        session.feed(line, number)
    named = set(session.story.world.agents)
    for chain in (chain for chain in rooms.CHAINS if set(chain) <= named):
        for obj in rooms.OBJECTS:
            for container in rooms.PLACED:
                _assert_faithful(session, Target(chain, in_atom(obj, container)))


# ---------------------------------------------------------------- said to the listener (Section 6.3)


def _why_after(lines: list[str], engines: tuple[str, ...]) -> Explanation:
    session = Session("<test>", engines=engines)
    for number, line in enumerate(lines, start=1):
        session.feed(line, number)
    (reply,) = session.feed("Why?")
    assert reply.because is not None
    return reply.because


def test_after_an_announcement_the_listener_is_told_in_the_second_person_as_on_the_fast_engine():
    lines = [*LIE.splitlines()[:4], "Sally enters the room.", "Sally reaches for the basket."]
    general, fast = _why_after(lines, ("general",)), _why_after(lines, ("view",))
    assert (
        general.say
        == fast.say
        == (
            "You put the marble in the basket (line 2). You did not see Anne move the marble to the box "
            "(line 4): you had left the room (line 3)."
        )
    )
    assert (
        general.spoken
        == fast.spoken
        == "You did not see Anne move the marble to the box: you had left the room."
    )
    assert [event.reason for event in general.because] == ["Sally saw it", "Sally had left the room (line 3)"]


def test_a_lie_the_listener_believed_is_told_to_them():
    lines = [*LIE.splitlines(), "Sally enters the room.", "Sally reaches for the crate."]
    explanation = _why_after(lines, ("general",))
    assert explanation.spoken == "You believed Anne: Anne told you that the marble is in the crate."
    assert [event.reason for event in explanation.because] == ["Sally believed it"]


def test_a_yes_resting_on_several_most_plausible_worlds_is_explained_faithfully_by_the_first():
    """Bob does not know what Anne told Sally: his most plausible worlds differ in Sally's belief,
    and in each the marble is in the basket.  The explanation follows the first; replaying only its
    events still gives yes (`_assert_faithful`)."""
    session = told(
        "Sally, Anne and Bob are in the room.\nSally puts the marble in the basket.\n"
        "Anne privately told Sally that the marble is in the box."
    )
    target = Target(("Bob",), in_atom("marble", "basket"))
    model = session.story.engine.plausibility_model()
    assert session.story.holds(target.formula) and len(model.successors(0, "Bob")) > 1
    _assert_faithful(session, target)
