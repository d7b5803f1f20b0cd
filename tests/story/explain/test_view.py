"""`Why …?` explanations (tomcli/story/explain/view.py): the events a view saw and missed, and why.

The faithfulness property: on random stories (the paper's language, named rooms, open
containers), replaying the story's actions on the explicit engine with every assignment to
φ's atom taken out but the one the explanation names as seen (or with the missed ones kept
as well) gives the same answer for φ at the view.
"""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from tests.support.examples import examples
from tests.support.random_stories import AGENTS as PAPER_AGENTS
from tests.support.random_stories import CONTAINERS as PAPER_CONTAINERS
from tests.support.random_stories import OBJECTS as PAPER_OBJECTS
from tests.support.random_stories import stories
from tests.support.room_stories import CHAINS, OBJECTS, PLACED, SETUP, Literal, plan
from tests.support.storytelling import SAW_ONESELF, say, told
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.actions import Action, Assigning, Witnessed, obs
from tomcli.logic.engines import create
from tomcli.logic.formulas import GroundAtom, Sees, in_atom
from tomcli.story.explain.explanation import Explanation, Target, explain
from tomcli.story.session import Session
from tomcli.story.story import Story

SALLY_ANNE = """Sally and Anne are in the room.
Sally puts the cube in box 1.
Sally leaves the room.
Anne moves the cube to box 2."""
SALLY_SAW = "Sally put the cube in box 1 (line 2)."
SALLY_MISSED = "Sally did not see Anne move the cube to box 2 (line 4): Sally had left the room (line 3)."
TO_SALLY = (  # the same explanation, said to Sally after the robot spoke to her (Section 6.3)
    "You put the cube in box 1 (line 2). "
    "You did not see Anne move the cube to box 2 (line 4): you had left the room (line 3)."
)
TO_SALLY_SHORT = "You did not see Anne move the cube to box 2: you had left the room."


# ---------------------------------------------------------------- the question forms


@pytest.mark.parametrize(
    ("question", "expected"),
    [
        ("Why does Sally believe the cube is in box 1?", f"{SALLY_SAW} {SALLY_MISSED}"),
        ("Why does Sally think that the cube is in box 1?", f"{SALLY_SAW} {SALLY_MISSED}"),
        ("Why will Sally look for the cube in box 1?", f"{SALLY_SAW} {SALLY_MISSED}"),
        (
            "Why does Anne think that Sally believes the cube is in box 1?",
            f"Anne and Sally both saw Sally put the cube in box 1 (line 2). {SALLY_MISSED}",
        ),
        ("Why is the cube in box 2?", "Anne moved the cube to box 2 (line 4)."),
        ("Why does Anne believe the cube is in box 2?", "Anne moved the cube to box 2 (line 4)."),
    ],
)
def test_why_questions_name_the_events_seen_and_missed(question, expected):
    assert say(told(SALLY_ANNE), question) == expected


def test_looking_away_witnesses_and_other_rooms_are_reasons():
    session = told(
        """Sally and Anne are in the kitchen.
        Sally puts the cube in box 1.
        Sally looks away.
        Anne moves the cube to box 2.
        Sally looks back.
        Anne moves the cube to box 1, but Sally did not witness it.
        Sally leaves the kitchen.
        Sally enters the garden.
        Anne moves the cube to box 2."""
    )
    answer = say(session, "Why does Sally believe the cube is in box 1?")
    assert "(line 4): Sally had looked away (line 3)." in answer
    assert "(line 6): Sally did not witness it (line 6)." in answer
    assert answer.endswith("(line 9): Sally was in the garden (line 8).")


def test_a_line_of_several_sentences_names_its_own_line():
    session = told("Sally and Anne are in the room.\nSally puts the cube in box 1. Sally leaves the room.")
    assert say(session, "Anne moves the cube to box 2. Why is the cube in box 2?") == (
        "Anne moved the cube to box 2 (line 3)."
    )


def test_the_english_expectation_of_a_story_file():
    (item,) = parse_line('Why? => "Sally saw it (line 2)."')
    assert isinstance(item, ast.Asked) and item.expected == ast.Said("Sally saw it (line 2).")
    session = told(SALLY_ANNE)
    session.feed("Where is the cube?")
    (reply,) = session.feed('Why? => "Anne moved the cube to box 2 (line 4)."')
    assert reply.passed is True
    (reply,) = session.feed('Why? => "Anne did it."')
    assert reply.passed is False


def test_explain_option_says_each_answer_with_its_explanation_and_json_because():
    session = told(SALLY_ANNE, explain=True)
    (reply,) = session.feed("Where does Sally believe the cube is?")
    assert reply.say == f"Sally believes the cube is in box 1. {SALLY_SAW} {SALLY_MISSED}"
    record = reply.to_json()
    assert record["say"] == "Sally believes the cube is in box 1."
    assert record["because"] == [
        {"line": 2, "sentence": "Sally puts the cube in box 1", "seen": True, "reason": "Sally saw it"},
        {
            "line": 4,
            "sentence": "Anne moves the cube to box 2",
            "seen": False,
            "reason": "Sally had left the room (line 3)",
        },
    ]


def test_tom_run_explain(tmp_path):
    from tomcli.interfaces.cli import app

    story = tmp_path / "why.tom"
    story.write_text(SALLY_ANNE + "\nWhere does Sally believe the cube is?\n")
    result = CliRunner().invoke(app, ["run", "--explain", str(story)])
    assert result.exit_code == 0 and SALLY_MISSED in result.output
    result = CliRunner().invoke(app, ["run", "--explain", "--json", str(story)])
    assert [event["line"] for event in json.loads(result.output)["because"]] == [2, 4]


def test_the_shell_why_command():
    from tests.support.shell import new_shell
    from tomcli.interfaces.shell.commands import run_command

    shell = new_shell()
    for line in SALLY_ANNE.splitlines():
        shell.tell(line)
    shell.tell("Where does Sally believe the cube is?")
    run_command(shell, ":why")
    run_command(shell, ":why does Anne believe the cube is in box 2?")
    shown = shell.console.export_text()
    assert SALLY_MISSED in shown and "Anne moved the cube to box 2 (line 4)." in shown


# ---------------------------------------------------------------- faithfulness on random stories


def _replayed_without(session: Session, explanation: Explanation, keep_missed: bool) -> bool:
    """φ at the view after replaying the story on the explicit engine, every assignment to φ's atom
    taken out of its action but those the explanation names as seen (and, with `keep_missed`, missed)."""
    story, target = session.story, explanation.target
    kept = {time for event in explanation.because if event.seen or keep_missed for time in event.times}
    engine = create("explicit", list(story.world.agents), story.initial_facts)
    time = 0
    for action in story.actions:
        if isinstance(action, (Action, Witnessed)):
            if time not in kept:
                rest = frozenset(a for a in action.assignments if a.atom != target.atom)
                if isinstance(action, Action):
                    action = Action(action.actor, rest)
                else:
                    action = Witnessed(rest, action.observers)
            time += 1
        engine.apply(action)
    return engine.holds(target.formula)


def _assert_faithful(session: Session, target: Target) -> None:
    explanation = explain(session.story, target, lambda index: (index + 1, ""))
    assert explanation.available
    answer = session.story.holds(target.formula)
    assert explanation.holds == answer  # read from the records, as `Why?` says it
    assert not SAW_ONESELF.search(explanation.say), explanation.say
    seen = [event for event in explanation.because if event.seen]
    assert len(seen) <= 1 and all(not event.seen for event in explanation.because[1 if seen else 0 :])
    assert _replayed_without(session, explanation, keep_missed=False) == answer, target
    assert _replayed_without(session, explanation, keep_missed=True) == answer, target


@given(stories, st.integers(0, 6))
def test_explanations_are_faithful_on_random_stories_of_the_paper(plan, chain_draw):
    session = told("\n".join(plan.lines()))
    named = list(session.story.world.agents)
    chains = [(), *((a,) for a in named), *((a, b) for a in named for b in named if a != b)]
    chain = chains[chain_draw % len(chains)]
    for obj in PAPER_OBJECTS:
        for container in PAPER_CONTAINERS:
            if obj in session.story.world.things and container in session.story.world.things:
                _assert_faithful(session, Target(chain, in_atom(obj, container)))
    assert set(named) <= set(PAPER_AGENTS)


@given(
    st.lists(st.tuples(st.integers(0, 2), st.integers(0, 5), st.integers(0, 5)), max_size=14), st.booleans()
)
def test_explanations_are_faithful_on_random_stories_with_rooms(draws, open_containers):
    lines = SETUP + plan(draws, Literal(open_containers))
    session = told("\n".join(lines), open_containers=open_containers)
    named = set(session.story.world.agents)
    for chain in (chain for chain in CHAINS if set(chain) <= named):
        for obj in OBJECTS:
            for container in PLACED:
                _assert_faithful(session, Target(chain, in_atom(obj, container)))


@settings(max_examples=examples(0.3))
@given(
    st.lists(st.tuples(st.integers(0, 2), st.integers(0, 5), st.integers(0, 5)), max_size=14), st.booleans()
)
def test_an_explanation_is_the_same_whatever_was_explained_before(draws, open_containers):
    """The outings kept between explanations (read lazily, per engine) never change what one says."""
    text = "\n".join(SETUP + plan(draws, Literal(open_containers)))
    sessions = [told(text, open_containers=open_containers) for _ in range(2)]
    named = set(sessions[0].story.world.agents)
    targets = [
        Target(chain, in_atom(obj, container))
        for chain in CHAINS
        if set(chain) <= named
        for obj in OBJECTS
        for container in PLACED
    ]

    def said(session: Session, target: Target) -> tuple[str, str | None]:
        explanation = explain(session.story, target, lambda index: (index + 1, ""))
        return explanation.say, explanation.short

    forward = [said(sessions[0], target) for target in targets]
    backward = [said(sessions[1], target) for target in reversed(targets)]
    assert forward == backward[::-1]


def assignments_seen(story: Story, atom: GroundAtom) -> list[tuple[int, bool, frozenset[str]]]:
    """Reference, from the story's actions replayed one by one: each action that assigned the atom,
    newest first, as its time (among the actions `i:X` and `Witnessed` X), the atom's value after
    it (`-p` wins over `+p`) and who observed it (Definition 3: those who saw its actor, the
    actor, obs(X); a `Witnessed` X: the observers given)."""
    agents = list(story.world.agents)
    engine = create("view", agents, story.initial_facts)
    log, time = [], 0
    for action in story.actions:
        if isinstance(action, Assigning):
            if isinstance(action, Witnessed):
                observers = action.observers
            else:
                seeing = {k for k in agents if engine.holds(Sees(k, action.actor))}
                observers = frozenset({action.actor, *seeing, *obs(action.assignments)})
            values = [a.positive for a in action.assignments if a.atom == atom]
            if values:
                log.append((time, all(values), observers))
            time += 1
        engine.apply(action)
    return log[::-1]


@given(stories, st.integers(0, 6))
def test_who_missed_each_assignment_is_what_the_engine_says_of_each_one(plan, chain_draw):
    """`ViewEngine.unobserved` (flips leapfrogged) against the actions replayed one by one."""
    session = told("\n".join(plan.lines()))
    engine = session.story.engine
    named = [*session.story.world.agents, "Nobody"]  # an agent the engine never heard of misses all
    chains = [(), *((a,) for a in named), *((a, b) for a in named for b in named if a != b)]
    chain = chains[chain_draw % len(chains)]
    for obj in PAPER_OBJECTS:
        for container in PAPER_CONTAINERS:
            atom = in_atom(obj, container)
            expected, seen = [], None
            for time, value, observers in assignments_seen(session.story, atom):
                missing = sum(1 << j for j, agent in enumerate(chain) if agent not in observers)
                if not missing:
                    seen = (time, value)
                    break
                expected.append((time, missing))
            assert engine.unobserved(atom, chain) == (expected, seen)


def test_the_outings_kept_follow_a_story_taken_back_and_told_on():
    session = told(SALLY_ANNE)
    assert say(session, "Why does Sally believe the cube is in box 1?") == f"{SALLY_SAW} {SALLY_MISSED}"
    session.rollback(session.mark() - 2)
    for number, line in enumerate(["Sally looks away.", "Anne moves the cube to box 2."], start=3):
        session.feed(line, number)
    looked_away = "Sally did not see Anne move the cube to box 2 (line 4): Sally had looked away (line 3)."
    assert say(session, "Why does Sally believe the cube is in box 1?") == f"{SALLY_SAW} {looked_away}"
    for number, line in enumerate(
        ["Sally looks back.", "Sally leaves the room.", "Anne moves the cube to box 3."], start=5
    ):
        session.feed(line, number)
    assert say(session, "Why does Sally believe the cube is in box 1?") == (
        f"{SALLY_SAW} {looked_away} Sally did not see Anne move the cube to box 3 (line 7): "
        "Sally had left the room (line 6)."
    )


def test_explaining_reads_single_sentences_and_never_copies_the_history(monkeypatch):
    session = told(SALLY_ANNE)
    assert session.story.statement(3) == session.story.statements[3]

    def copied(story):
        raise AssertionError("an explanation copied Story.statements")

    monkeypatch.setattr(type(session.story), "statements", property(copied))
    assert say(session, "Why does Sally believe the cube is in box 1?") == f"{SALLY_SAW} {SALLY_MISSED}"


def test_the_explain_benchmark_tells_its_office_and_explains_every_question():
    from benchmarks.explain import office_session, question
    from benchmarks.scale import office_questions

    session = office_session(12, 400)
    for believers, obj, box in office_questions(12)[:20]:
        session.feed(question(believers, obj, box or "box 1"))
        (why,) = session.feed("Why?")
        assert why.because is not None and why.because.available and why.say.endswith(".")
