"""`tom draw --why QUESTION`, `:draw --why`, `:show --why`: the worlds a question's chain follows.

The highlighted worlds are checked against the chain followed independently here, on the
engine's explicit model before contraction, and the answer against the one `tom run` gives.
"""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
from dataclasses import replace
from itertools import product

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from rich.console import Console
from typer.testing import CliRunner

from tests.support.examples import examples
from tests.support.paper_stories import AGENTS as TOLD_AGENTS
from tests.support.paper_stories import CONTAINERS as TOLD_CONTAINERS
from tests.support.paper_stories import OBJECTS as TOLD_OBJECTS
from tests.support.paper_stories import paper_stories
from tests.support.programs import requires
from tests.support.random_stories import as_set, make_question, stories
from tests.support.room_stories import CHAINS as ROOM_CHAINS
from tests.support.room_stories import OBJECTS as ROOM_OBJECTS
from tests.support.room_stories import SETUP as ROOM_SETUP
from tests.support.room_stories import Literal
from tests.support.room_stories import events as room_events
from tests.support.room_stories import plan as plan_rooms
from tests.support.shell import told_shell
from tests.support.storytelling import SCENARIOS, tell
from tomcli.interfaces.draw.graphs import Replay, Snapshot, state_graph, state_table, world_name
from tomcli.interfaces.draw.models_json import models_json
from tomcli.interfaces.draw.why import highlight
from tomcli.interfaces.shell.commands import run_command
from tomcli.interfaces.shell.state import ShellState
from tomcli.logic.engines import DEFAULT_ENGINES
from tomcli.logic.formulas import Believes, Formula
from tomcli.logic.models import World

runner = CliRunner()
SALLY_ANNE = [
    "A and B are in the room.",
    "A puts the red cube into box 1.",
    "A leaves the room.",
    "B moves the red cube to box 2.",
]
SECOND_ORDER = "Where does B think that A believes the red cube is?"


def drawn(lines: list[str], question: str) -> tuple[Replay, Snapshot]:
    """The story's end state with the question's path, as `tom draw --why` draws it."""
    replay = Replay.of_lines("<test>", enumerate(lines, start=1))
    snapshot = replay.final()
    return replay, replace(
        snapshot, why=highlight(snapshot.state, replay.session, question, engines=DEFAULT_ENGINES)
    )


def chain_of(formula: Formula) -> list[str]:
    """The named believers a query starts with, read off the formula the test built."""
    chain = []
    while isinstance(formula, Believes) and isinstance(formula.agent, str):
        chain.append(formula.agent)
        formula = formula.operand
    return chain


def reached(replay: Replay, snapshot: Snapshot, chain: list[str]) -> tuple[set[World], set[World]]:
    """Every world the chain passes and the worlds it ends in, followed on the engine's own explicit
    model before contraction, then named as the drawing names them (their contracted world)."""
    state = replay.engine.explicit_state()
    frontier, passed = {state.actual}, {state.actual}
    for agent in chain:
        frontier = {v for w, v in state.model.relations[agent] if w in frontier}
        passed |= frontier
    block = snapshot.contraction.block_of
    return {block[w] for w in passed}, {block[w] for w in frontier}


def highlighted_nodes(dot: str) -> set[str]:
    return set(re.findall(r"^\s*(w\d+) \[[^\]]*penwidth=2\.5", dot, flags=re.MULTILINE))


def assert_path_is_the_chain(replay: Replay, snapshot: Snapshot, chain: list[str]) -> None:
    why = snapshot.why
    assert why is not None
    passed, ends = reached(replay, snapshot, chain)
    assert why.followed.chain == tuple(chain)
    assert why.followed.path.worlds == passed and why.followed.path.ends == ends
    assert highlighted_nodes(state_graph(snapshot).source) == {world_name(w) for w in passed}
    if ends:  # the answer is φ where every end agrees (Definition 2), found on the drawn model
        agreed = set.intersection(*(set(found) for found in why.followed.found.values()))
        assert as_set(why.reply.answer.value) == agreed


def test_the_second_order_question_of_sally_anne_follows_b_then_a():
    replay, snapshot = drawn(SALLY_ANNE, SECOND_ORDER)
    why = snapshot.why
    assert why is not None
    (told,) = tell("\n".join(SALLY_ANNE)).feed(SECOND_ORDER)  # as `tom run` answers it
    assert why.reply.answer == told.answer
    assert why.say == "B believes that A believes the red cube is in box 1."
    steps = why.followed.path.steps
    assert [(step.agent, set(step.edges)) for step in steps] == [("B", {(0, 0)}), ("A", {(0, 1)})]
    assert why.followed.found == {1: {("box 1",)}}
    assert_path_is_the_chain(replay, snapshot, ["B", "A"])


@pytest.mark.parametrize("chain", [c for k in range(4) for c in product("AB", repeat=k)], ids=" ".join)
def test_every_chain_of_sally_anne_highlights_the_worlds_it_reaches(chain):
    believes = " that ".join(f"{agent} believes" for agent in chain)
    question = f"Does {believes} the red cube is in box 1?" if chain else "Is the red cube in box 1?"
    replay, snapshot = drawn(SALLY_ANNE, question)
    assert_path_is_the_chain(replay, snapshot, list(chain))


@given(
    stories, st.integers(0, 8), st.lists(st.integers(0, 9), max_size=4), st.integers(0, 9), st.integers(0, 9)
)
def test_on_random_stories_the_highlighted_worlds_are_those_the_chain_reaches(plan, kind, chain, a, b):
    agents, things = plan.mentioned[-1]
    question = make_question(kind, chain, a, b, agents, things)
    if question is None:
        return
    replay, snapshot = drawn(plan.lines(), question.text)
    assert_path_is_the_chain(replay, snapshot, chain_of(question.formula))


@settings(max_examples=examples(0.3))
@given(room_events, st.sampled_from(ROOM_CHAINS), st.sampled_from(ROOM_OBJECTS))
def test_in_named_rooms_the_highlighted_worlds_are_those_the_chain_reaches(draws, chain, obj):
    lines = ROOM_SETUP + plan_rooms(draws, Literal(open_containers=False))
    named = set(tell("\n".join(lines)).story.world.agents)
    chain = tuple(agent for agent in chain if agent in named)
    believes = " that ".join(f"{agent} believes" for agent in chain)
    replay, snapshot = drawn(
        lines, f"Where does {believes} the {obj} is?" if chain else f"Where is the {obj}?"
    )
    assert_path_is_the_chain(replay, snapshot, list(chain))


@st.composite
def told_stories(draw) -> tuple[list[str], str]:
    """A paper story ending in a telling (a plausibility model), and a question of depth 0–3."""
    lines = draw(paper_stories())
    speaker, listener = draw(st.permutations(TOLD_AGENTS))[:2]
    obj, container = draw(st.sampled_from(TOLD_OBJECTS)), draw(st.sampled_from(TOLD_CONTAINERS))
    world = tell("\n".join(lines)).story.world
    lines += [f"{agent} enters the room." for agent in (speaker, listener) if world.room_of(agent) is None]
    lines.append(f"{speaker} tells {listener} that the {obj} is in {container}.")
    chain = draw(st.lists(st.sampled_from([speaker, listener]), max_size=3))
    believes = " that ".join(f"{agent} believes" for agent in chain)
    question = f"Where does {believes} the {obj} is?" if chain else f"Where is the {obj}?"
    return lines, question


@settings(max_examples=examples(0.3))
@given(told_stories())
def test_after_telling_the_path_follows_the_most_plausible_worlds(told):
    lines, question = told
    replay, snapshot = drawn(lines, question)
    assert_path_is_the_chain(replay, snapshot, chain_of(snapshot.why.reply.answer.formula))


def test_the_dot_text_marks_the_path_its_steps_and_phi_at_its_ends():
    _, snapshot = drawn(SALLY_ANNE, SECOND_ORDER)
    dot = state_graph(snapshot).source
    assert re.search(
        r'w0 -> w0 \[label="B\n\[1: B\]" color="#c0392b" fontcolor="#c0392b" penwidth=2\.5\]', dot
    )
    assert re.search(r'w0 -> w1 \[label="A\n\[2: A\]" color="#c0392b"', dot)
    assert re.search(r'w1 -> w1 \[label="A, B"\]', dot), "an edge off the path is drawn as before"
    assert re.search(
        r'w1 \[label="w1\nIn\(red cube, box 1\)\nφ for x = box 1" [^\]]*fillcolor="#d4efdf"', dot
    )
    assert f"{SECOND_ORDER} B believes that A believes the red cube is in box 1." in dot.replace("\n", " ")
    assert "B_B then B_A" in dot


def test_a_false_formula_at_an_end_is_pink():
    _, snapshot = drawn(SALLY_ANNE, "Does A believe the red cube is in box 2?")
    assert snapshot.why is not None and snapshot.why.say == "No."
    assert re.search(
        r'w1 \[label="w1\nIn\(red cube, box 1\)\nφ false" [^\]]*fillcolor="#fadbd8"',
        state_graph(snapshot).source,
    )


def test_a_query_with_no_chain_highlights_the_actual_world_and_its_values():
    replay, snapshot = drawn(SALLY_ANNE, "B_x In(red cube, box 1)")
    assert snapshot.why is not None and snapshot.why.followed.found == {0: {("A",)}}
    assert_path_is_the_chain(replay, snapshot, [])


def test_a_chain_thousands_deep_is_labelled_briefly():
    question = "Does " + " that ".join(["A believes", "B believes"] * 1000) + " the red cube is in box 1?"
    _, snapshot = drawn(SALLY_ANNE, question)
    assert snapshot.why is not None and len(snapshot.why.followed.path.steps) == 2000
    dot = state_graph(snapshot).source
    assert 'w0 -> w1 [label="A\n[1: A]"' in dot and 'w1 -> w1 [label="A, B\n[2: B, 3: A, 4: B, …]"' in dot
    assert len(dot) < 2000, "the caption shortens the question"


def test_json_holds_the_question_its_answer_and_the_path():
    _, snapshot = drawn(SALLY_ANNE, SECOND_ORDER)
    (state,) = models_json([snapshot])["states"]
    assert state["why"] == {
        "question": SECOND_ORDER,
        "formula": "B_B B_A In(red cube, x)",
        "answer": ["box 1"],
        "say": "B believes that A believes the red cube is in box 1.",
        "chain": ["B", "A"],
        "inner": "In(red cube, x)",
        "start": "w0",
        "path": [{"agent": "B", "edges": [["w0", "w0"]]}, {"agent": "A", "edges": [["w0", "w1"]]}],
        "ends": [{"world": "w1", "values": ["box 1"]}],
    }


def test_the_table_says_when_the_chain_stands_at_each_world():
    _, snapshot = drawn(SALLY_ANNE, SECOND_ORDER)
    console = Console(record=True, width=200, color_system=None)
    console.print(state_table(snapshot))
    text = console.export_text()
    assert re.search(r"│ w0 \(actual\) .*│ start, 1: B +│", text)
    assert re.search(r"│ w1 .*│ 2: A \(φ for x = box 1\) +│", text)
    assert "B believes that A believes the red cube is in box 1." in " ".join(text.split())


def test_why_questions_draw_their_claims_path_with_tom_runs_explanation():
    _, snapshot = drawn(SALLY_ANNE, "Why does A believe the red cube is in box 1?")
    assert snapshot.why is not None and snapshot.why.followed.chain == ("A",)
    assert snapshot.why.say.startswith("A put the red cube in box 1 (line 2).")


# ---------------------------------------------------------------- the command line and the shell


@pytest.fixture
def draw(tom_app):
    return lambda *args: runner.invoke(tom_app, ["draw", *args])


def test_tom_draw_why_writes_the_json_path_and_says_the_answer(draw, tmp_path):
    result = draw(str(SCENARIOS / "sally_anne.tom"), "--why", SECOND_ORDER, "-o", str(tmp_path / "w.json"))
    assert result.exit_code == 0, result.output
    assert f"{SECOND_ORDER} B believes that A believes the red cube is in box 1." in result.output
    (state,) = json.loads((tmp_path / "w.json").read_text())["states"]
    assert [step["agent"] for step in state["why"]["path"]] == ["B", "A"]


@requires("dot", "graphviz")
def test_tom_draw_why_renders_with_graphviz(draw, tmp_path):
    out = tmp_path / "why.svg"
    result = draw(
        str(SCENARIOS / "second_order.tom"),
        "--why",
        "Does A think that B believes the red cube is in box 1?",
        "-o",
        str(out),
    )
    assert result.exit_code == 0, result.output
    root = ET.parse(out).getroot()
    texts = [t.text or "" for t in root.iter("{http://www.w3.org/2000/svg}text")]
    assert "[1: A]" in texts and "[2: B]" in texts and "φ true" in texts
    assert any("#c0392b" in (element.get("stroke") or "") for element in root.iter())


@pytest.mark.parametrize(
    ("question", "says"),
    [
        (
            "Where does A belive the red cube is?",
            ["--why:1:14: error: unexpected word 'belive'", "expected: ", "hint: did you mean 'believe'?"],
        ),
        (
            "Where is the blue cube?",
            ["--why:1:14: error: no object or container called 'blue cube'", "hint: "],
        ),
        (
            "A leaves the room.",
            ["--why:1:1: error: --why takes a question, not a story sentence", "expected: a question"],
        ),
        ("Who is in the room?", ["no path of worlds to draw for this question: who is where is read from"]),
        ("Why?", ["'Why?' alone explains the answer before it"]),
        ("Is the red cube in box 1? => yes", ["an expectation ('=> …') has no place here"]),
    ],
)
def test_a_bad_question_is_a_placed_error_without_a_traceback(draw, tmp_path, question, says):
    result = draw(str(SCENARIOS / "sally_anne.tom"), "--why", question, "-o", str(tmp_path / "w.json"))
    assert result.exit_code == 1
    for said in says:
        assert said in result.output
    assert "Traceback" not in result.output and not (tmp_path / "w.json").exists()


def test_why_at_a_line_asks_the_state_after_it(draw, tmp_path):
    question = "Where does A believe the red cube is?"
    result = draw(
        str(SCENARIOS / "sally_anne.tom"), "--at", "5", "--why", question, "-o", str(tmp_path / "w.json")
    )
    assert result.exit_code == 0, result.output
    assert (
        "s1: 1 world" in result.output and f"{question} A believes the red cube is in box 1." in result.output
    )
    (state,) = json.loads((tmp_path / "w.json").read_text())["states"]
    assert state["why"]["path"] == [{"agent": "A", "edges": [["w0", "w0"]]}]


def test_why_with_steps_is_refused(draw, tmp_path):
    result = draw(
        str(SCENARIOS / "sally_anne.tom"), "--steps", "--why", SECOND_ORDER, "-o", str(tmp_path / "w.svg")
    )
    assert result.exit_code == 2 and "--why highlights one state" in result.output


@pytest.fixture
def shell() -> ShellState:
    return told_shell(SALLY_ANNE)


def test_the_shell_draws_and_shows_a_questions_path(shell, tmp_path):
    run_command(shell, f":draw {tmp_path / 'now.json'} --why {SECOND_ORDER}")
    run_command(shell, f":show --why {SECOND_ORDER}")
    text = shell.console.export_text()
    assert shell.failures == 0, text
    (state,) = json.loads((tmp_path / "now.json").read_text())["states"]
    assert state["why"]["ends"] == [{"world": "w1", "values": ["box 1"]}]
    assert re.search(r"│ w1 .*│ 2: A \(φ for x = box 1\) +│", text)
    assert shell.session.last == (), "drawing asks a copy of the story, not the shell's own"


def test_the_shell_refuses_a_bad_why_and_goes_on(shell):
    run_command(shell, ":show --why")
    run_command(shell, ":show --why Where does A belive the red cube is?")
    text = shell.console.export_text()
    assert "--why needs a question after it" in text
    assert ":show --why:1:14: error: unexpected word 'belive'" in text
    assert shell.failures == 2 and shell.running
