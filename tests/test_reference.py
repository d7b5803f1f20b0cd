"""The whole pipeline against an independent model of the paper: English story in, answers out.

`tests.support.reference` implements Definitions 1-4 and Section 5.1 from scratch (no tomcli
code); the stories of `tests.support.reference_stories` are told to it and, in the story
language, ToMi's wording or Hi-ToM's, to `tomcli.api` or to `tom eval`'s readers and evaluator.
Every answer, of belief depth 0 to 4, must be the reference's.
"""

from __future__ import annotations

import itertools
import json
import tempfile
from collections import Counter
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import tomcli
from tests.support.cli import tom
from tests.support.examples import examples
from tests.support.reference import Story
from tests.support.reference_stories import (
    Planned,
    Question,
    benchmark_answer,
    benchmark_reference,
    chains,
    draws,
    expected,
    plan,
    question,
)
from tests.support.samples import WHOLE_BENCHMARKS
from tests.support.storytelling import SHARED
from tomcli.interfaces.evaluate.evaluator import Evaluator
from tomcli.interfaces.formats import formats

questions = st.lists(st.tuples(chains, st.integers(0, 11)), min_size=1, max_size=8)


def test_the_reference_passes_the_paper_s_sally_anne_task():
    """Example 2 and Figure 3: A falsely believes the cube is in box 1; B knows it."""
    story = Story(("A", "B"))
    story.enter("A", "room")
    story.enter("B", "room")
    story.put("A", "cube", "box 1")
    story.leave("A")
    story.move("B", "cube", "box 2")
    assert story.where_believed((), "cube") == {"box 2"}
    assert story.where_believed(("A",), "cube") == {"box 1"}
    assert story.where_believed(("B", "A"), "cube") == {"box 1"}
    assert story.believes_in(("B",), "cube", "box 2") and not story.believes_in(("A",), "cube", "box 2")
    assert len(story.state.label) == 2  # s4: w_l and w_r


def test_the_reference_passes_the_paper_s_second_order_task():
    """Section 6.2, Figure 4: both know the cube is in box 2, each thinks the other thinks box 1."""
    story = Story(("A", "B", "C"))
    for agent in "ABC":
        story.enter(agent, "room")
    story.put("C", "cube", "box 1")
    story.leave("A")
    story.move("B", "cube", "box 2")
    story.leave("B")
    story.move("C", "cube", "box 1")
    story.enter("A", "room")
    story.move("A", "cube", "box 2")
    story.leave("A")
    assert story.where_believed(("A",), "cube") == story.where_believed(("B",), "cube") == {"box 2"}
    assert story.where_believed(("A", "B"), "cube") == story.where_believed(("B", "A"), "cube") == {"box 1"}


def test_an_agent_who_saw_nothing_believes_the_object_is_nowhere():
    story = Story(("A", "B"))
    story.enter("A", "room")
    story.put("A", "cube", "box 1")
    story.enter("B", "room")
    assert story.where_believed(("B",), "cube") == set()
    assert story.where_believed(("A", "B"), "cube") == set()  # A saw B come in after the put


def _asked(story: Planned, picked: list[tuple[list[int], int]], everyone: bool = False) -> list[Question]:
    """The picked questions; `everyone`: also where each agent thinks each object is."""
    firsts = (
        [([k], m) for k in range(len(story.named)) for m in range(len(story.objects))] if everyone else []
    )
    return [q for q in (question(story.wording, story, p, w) for p, w in [*picked, *firsts]) if q is not None]


def _agrees(answer: tomcli.Answer, asked: Question, want: bool | set[str], lines: list[str]) -> None:
    """The value is the reference's, and a `Where …?` answer's words say it (Example 4's answers)."""
    context = (lines, asked.text, answer.say)
    if isinstance(want, bool):
        assert answer.value is want, context
        return
    assert set(answer.value) == want, context
    if asked.form or asked.container or asked.first:
        return
    if want:
        assert f"in the {min(want)}" in answer.say, context
    else:
        assert "not in any" in answer.say, context


@pytest.mark.parametrize("engines", [("view", "general"), ("explicit",), ("contracting",), ("general",)])
@settings(max_examples=examples(2))
@given(open_containers=st.booleans(), setup=st.integers(0, 63), drawn=draws, picked=questions)
def test_tomcli_answers_as_the_reference_in_the_story_language(
    engines, open_containers, setup, drawn, picked
):
    """The default engines (the view engine gives way to the general one where the story looks
    away), and each of the others alone."""
    story = plan("story", open_containers, drawn, setup)
    teller = tomcli.Tom(open_containers=open_containers, engines=engines)
    told = 0
    for after, asked, want in story.asked:  # questions mid-story, on the story so far
        if after > told:
            teller.tell("\n".join(story.lines[told:after]))
            told = after
        _agrees(teller.ask(asked.text), asked, want, story.lines[:after])
    if len(story.lines) > told:
        teller.tell("\n".join(story.lines[told:]))
    for asked in _asked(story, picked):
        _agrees(teller.ask(asked.text), asked, expected(story, asked), story.lines)


def _as_set(value: object) -> bool | set[str]:
    return value if isinstance(value, bool) else set(value)  # type: ignore[arg-type]


@settings(max_examples=examples(1))
@given(open_containers=st.booleans(), setup=st.integers(0, 63), drawn=draws, picked=questions)
def test_tom_run_json_answers_as_the_reference(open_containers, setup, drawn, picked):
    """`tom run --json -` on the story with its questions among its lines, as a file has them."""
    story = plan("story", open_containers, drawn, setup)
    lines, asked = list(story.lines), [(after, q, want) for after, q, want in story.asked]
    asked += [(len(lines), q, expected(story, q)) for q in _asked(story, picked)]
    for shift, (after, q, _) in enumerate(asked):
        lines.insert(after + shift, q.text)
    containers = "open" if open_containers else "closed"
    ran = tom("run", "--json", "--containers", containers, "-", stdin="\n".join(lines).encode())
    assert ran.returncode == 0, ran.stderr.decode()
    records = [json.loads(line) for line in ran.stdout.decode().splitlines()]
    assert [r["question"] for r in records] == [q.text for _, q, _ in asked]
    for record, (_, _, want) in zip(records, asked, strict=True):
        assert _as_set(record["answer"]) == want, (lines, record)


def _evaluated(format_name: str, text: str, suffix: str, open_containers: bool) -> list:
    """`tom eval FORMAT` on that file's text: each example's outcome."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"stories{suffix}"
        path.write_text(text)
        read = formats()[format_name]
        evaluator = Evaluator(open_containers=open_containers)
        return [evaluator.outcome(example) for example in read.read(str(path))]


def _gold(want: set[str]) -> str:
    return ", ".join(sorted(want)) or "nowhere"


def _read_as_written(story: Planned, open_containers: bool) -> Callable[[Question], set[str]]:
    """The reference's answers to the story's own sentences, read as `tom eval` reads them: a
    container first narrated stands where later sentences show it (not where the plan put it)."""
    reference = benchmark_reference(story.lines, open_containers)
    assert reference is not None, story.lines

    def answer(asked: Question) -> set[str]:
        found = benchmark_answer(reference, asked.text)
        assert found is not None, asked.text
        return found

    return answer


@settings(max_examples=examples(2))
@given(st.booleans(), draws, questions)
def test_tom_eval_answers_toMi_stories_as_the_reference(open_containers, drawn, picked):
    story = plan("tomi", open_containers, drawn)
    asked, answer_of = _asked(story, picked, everyone=True), _read_as_written(story, open_containers)
    numbered = [f"{n} {line}" for n, line in enumerate(story.lines, start=1)]
    blocks = [
        "\n".join([*numbered, f"{len(numbered) + 1} {q.text}\t{_gold(answer_of(q))}\t1"]) for q in asked
    ]
    outcomes = _evaluated("tomi", "\n".join(blocks) + "\n", ".txt", open_containers)
    assert len(outcomes) == len(asked)
    for q, outcome in zip(asked, outcomes, strict=True):
        assert outcome.refusal is None, (story.lines, q.text, outcome.error)
        assert set(outcome.answer) == answer_of(q), (story.lines, q.text, outcome.say)


@settings(max_examples=examples(2))
@given(st.booleans(), draws, questions)
def test_tom_eval_answers_hi_tom_stories_as_the_reference(open_containers, drawn, picked):
    story = plan("hitom", open_containers, drawn)
    asked, answer_of = _asked(story, picked, everyone=True), _read_as_written(story, open_containers)
    text = "\n".join(f"{n} {line}" for n, line in enumerate(story.lines, start=1))
    rows = [
        {
            "story": text,
            "question": q.text,
            "answer": _gold(answer_of(q)),
            "question_order": len(q.chain),
            "deception": False,
            "prompting_type": "CoTP",
        }
        for q in asked
    ]
    outcomes = _evaluated("hitom", json.dumps({"data": rows}), ".json", open_containers)
    assert len(outcomes) == len(asked)
    for q, outcome in zip(asked, outcomes, strict=True):
        assert outcome.refusal is None, (story.lines, q.text, outcome.error)
        assert set(outcome.answer) == answer_of(q), (story.lines, q.text, outcome.say)


TOMI_DATA = SHARED / "data" / "tomi" / "fb_all_val.txt"
HITOM_DATA = SHARED / "data" / "hitom" / "Hi-ToM_data.json"
LABEL_BUG = ("second_order_0_no_tom", "second_order_1_no_tom")  # ToMi's README: gold contradicts story


def _benchmark_against_reference(format_name: str, path: Path, every: int) -> Counter[str]:
    """`tom eval`'s answers to every `every`-th example equal the reference's; where the gold
    label differs from the reference (the paper wins), its question type is counted."""
    evaluator = Evaluator(open_containers=True)
    differs: Counter[str] = Counter()
    compared = 0
    for example in itertools.islice(formats()[format_name].read(str(path)), 0, None, every):
        story = benchmark_reference([s for n, s in example.story if n > 0], open_containers=True)
        want = None if story is None else benchmark_answer(story, example.question)
        if want is None:  # a telling: beyond what the reference models
            continue
        outcome = evaluator.outcome(example)
        assert outcome.refusal is None and set(outcome.answer) == want, (example, outcome.say, want)
        compared += 1
        if {example.gold} != want:
            differs[example.question_type] += 1
    assert compared > 0
    return differs


@pytest.mark.skipif(not TOMI_DATA.is_file(), reason="the ToMi splits are not in ../shared/data/tomi")
def test_tom_eval_answers_the_toMi_split_as_the_reference():
    """Where the gold label disagrees, it is the label bug ToMi's README names, never another type."""
    differs = _benchmark_against_reference("tomi", TOMI_DATA, 1 if WHOLE_BENCHMARKS else 20)
    assert set(differs) <= set(LABEL_BUG), differs


@pytest.mark.skipif(not HITOM_DATA.is_file(), reason="Hi-ToM is not in ../shared/data/hitom")
def test_tom_eval_answers_hi_tom_s_stories_without_tellings_as_the_reference():
    differs = _benchmark_against_reference("hitom", HITOM_DATA, 1 if WHOLE_BENCHMARKS else 10)
    assert all("No_Tell" in kind for kind in differs), differs
