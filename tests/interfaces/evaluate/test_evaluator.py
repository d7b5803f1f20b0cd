"""`tom eval`: the format readers, scoring per question type, and the command's outputs.

The stories here are written for the tests in the benchmarks' styles; the shared ToMi
splits (never copied into the project) are read where they exist.
"""

from __future__ import annotations

import itertools
import json

import pytest

from tests.support.storytelling import SHARED
from tests.support.tomi import STORY
from tomcli.errors import TomError
from tomcli.interfaces.evaluate.evaluator import Evaluator, gold_expected
from tomcli.interfaces.evaluate.scoring import summary
from tomcli.interfaces.formats import formats
from tomcli.interfaces.formats.tomi import question_form

TOMI = formats()["tomi"]


def test_the_formats_are_registered_and_pluggable():
    known = formats()
    assert {"tomi", "jsonl"} <= set(known)
    assert known["tomi"].open_containers and known["jsonl"].open_containers


def test_tomi_lines_become_examples_with_types_from_the_trace(tomi_file):
    examples = list(TOMI.read(str(tomi_file)))
    assert [e.question_type for e in examples] == [
        "first_order_1_tom",
        "reality",
        "second_order_0_no_tom",
        "memory",
    ]
    first, second = examples[0], examples[1]
    assert first.story[-1] == (6, "Theo moved the plum to the green_tub.")
    assert second.story == first.story  # a later question sees the same story, not the question
    assert examples[2].story[0] == (9, "Ava entered the garage.")
    assert (first.gold, first.line, first.index) == ("blue_crate", 7, 1)


def test_without_a_trace_the_type_comes_from_the_question(tmp_path):
    path = tmp_path / "plain.txt"
    path.write_text(STORY)
    kinds = [e.question_type for e in TOMI.read(str(path))]
    assert kinds == ["first_order", "reality", "second_order", "memory"]
    assert question_form("Where does Jack really think the milk is?") == "first_order"


def test_tom_babi_observer_ids_after_a_tab_are_dropped(tmp_path):
    path = tmp_path / "babi.txt"
    path.write_text(
        "1 Jack entered the hallway.\t1\n2 The milk is in the box.\t1\n"
        "3 Where will Jack look for the milk?\tbox\t1\n"
    )
    (example,) = TOMI.read(str(path))
    assert example.story == ((1, "Jack entered the hallway."), (2, "The milk is in the box."))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("Jack entered the hallway.\n", "a bAbI line starts with its number"),
        ("1 Where is the milk?\n", "a question without its answer"),
    ],
)
def test_unreadable_tomi_lines_are_placed_errors(tmp_path, text, message):
    path = tmp_path / "bad.txt"
    path.write_text(text)
    [unread] = TOMI.read(str(path))
    assert unread.refusal is not None
    assert unread.refusal.message == message and unread.refusal.line == 1 and unread.line == 1


def test_a_bad_tomi_line_refuses_its_story_s_questions_and_reading_goes_on(tmp_path):
    path = tmp_path / "bad.txt"
    path.write_text(
        "1 Jack entered the hallway.\nJack moved the milk.\n2 Where is Jack?\thallway\t1\n"
        "1 Ann entered the den.\n2 Where is Ann?\tden\t1\n"
    )
    bad_line, its_question, next_story = TOMI.read(str(path))
    assert bad_line.refusal is not None and bad_line.refusal.line == 2
    assert its_question.refusal is not None and "(line 2)" in its_question.refusal.message
    assert next_story.refusal is None and next_story.question == "Where is Ann?"
    assert [o.passed for o in map(Evaluator(open_containers=True).outcome, [its_question, next_story])] == [
        False,
        True,
    ]


def test_a_short_trace_is_refused(tmp_path):
    path = tmp_path / "short.txt"
    path.write_text(STORY)
    (tmp_path / "short.trace").write_text("a,memory,b\n")
    first, *rest = TOMI.read(str(path))
    assert first.refusal is None and rest and all(e.refusal is not None for e in rest)
    assert "only 1 lines" in rest[0].refusal.message and rest[0].refusal.line == 8


def test_jsonl_records(tmp_path):
    path = tmp_path / "qa.jsonl"
    records = [
        {
            "story": "Ava entered the garage. The lime is in the red_box.",
            "question": "Where is the lime?",
            "answer": "red_box",
            "question_type": "reality",
        },
        {
            "story": ["Ava entered the garage.", "Ben entered the garage."],
            "question": "Does Ava see Ben?",
            "answer": True,
        },
    ]
    path.write_text("\n".join(json.dumps(r) for r in records) + "\n")
    first, second = formats()["jsonl"].read(str(path))
    assert first.story == ((1, "Ava entered the garage. The lime is in the red_box."),)
    assert (second.gold, second.question_type, len(second.story)) == ("yes", "question", 2)
    evaluator = Evaluator(open_containers=True)
    assert evaluator.outcome(first).passed and evaluator.outcome(second).passed


@pytest.mark.parametrize(
    ("text", "message"), [("{nope\n", "not JSON"), ('{"story": "x"}\n', "without question")]
)
def test_bad_jsonl_is_a_placed_error(tmp_path, text, message):
    path = tmp_path / "bad.jsonl"
    path.write_text(text)
    [unread] = formats()["jsonl"].read(str(path))
    assert unread.refusal is not None and message in unread.refusal.message and unread.refusal.line == 1
    outcome = Evaluator(open_containers=True).outcome(unread)
    assert not outcome.passed and outcome.refusal is unread.refusal


# ---------------------------------------------------------------- scoring


def test_gold_labels_read_as_expectations():
    assert gold_expected("green_bin") == (("green_bin",),)
    assert gold_expected("Yes") is True and gold_expected("no") is False
    assert gold_expected("nowhere") == ()
    assert gold_expected("box 1, box 2") == (("box 1",), ("box 2",))


def test_outcomes_and_the_summary(tomi_file):
    evaluator = Evaluator(open_containers=True)
    outcomes = [evaluator.outcome(e) for e in TOMI.read(str(tomi_file))]
    # Ava left before Ben came back: she cannot know he saw the lime move (the gold says she does).
    assert [o.passed for o in outcomes] == [True, True, False, True]
    assert outcomes[2].answer == ("red_box",)
    lines = summary(outcomes)
    assert lines[0].split() == ["question", "type", "passed", "total", "accuracy"]
    assert lines[-2].split() == ["total", "3", "4", "75.0%"]
    assert lines[-1] == "3 passed, 1 failed"


def test_a_story_that_cannot_be_read_fails_its_questions_with_the_reason(tmp_path):
    path = tmp_path / "wrong.txt"
    path.write_text("1 Ava moved the lime to the box.\n2 Where is the lime really?\tbox\t1\n")
    (outcome,) = [Evaluator(True).outcome(e) for e in TOMI.read(str(path))]
    assert not outcome.passed and "wrong.txt:1:1: error: Ava is not in the room" in outcome.error


# ---------------------------------------------------------------- the shared ToMi splits

TOMI_DATA = SHARED / "data" / "tomi" / "fb_all_val.txt"


@pytest.mark.skipif(not TOMI_DATA.is_file(), reason="the ToMi splits are not in ../shared/data/tomi")
def test_tomi_agrees_with_every_sound_label():
    """All types but second_order_*_no_tom agree fully; those disagree only where the gold
    gives the true location although one of the two agents was away when it was moved there."""
    evaluator = Evaluator(open_containers=True)
    for example in itertools.islice(TOMI.read(str(TOMI_DATA)), 1800):
        outcome = evaluator.outcome(example)
        if outcome.passed:
            continue
        assert example.question_type in ("second_order_0_no_tom", "second_order_1_no_tom"), example
        obj = example.question.rsplit("the ", 1)[1].rstrip("?")
        (reality,) = evaluator._session(example).feed(f"Where is the {obj} really?")
        assert reality.answer.value == (example.gold,)


# ---------------------------------------------------------------- refusals


def test_the_shape_of_a_refused_sentence():
    from tomcli.interfaces.shapes import refused_sentence, sentence_shape
    from tomcli.story.session import Session

    session = Session("s", open_containers=True)
    session.feed("Jackson entered the TV_room. The apple is in the green_box.")
    error = TomError("x", column=36, text="Jackson hung out. Mila moved the apple to the green box now.")
    assert refused_sentence(error) == "Mila moved the apple to the green box now."
    assert sentence_shape("Mila moved the apple to the green box now.", session.story.world) == (
        "<Agent> moved the <object> to the <container> now."
    )
    assert sentence_shape("Jackson hung out in the tv room.", session.story.world) == (
        "<Agent> hung out in the <room>."
    )
    assert refused_sentence(TomError("x", text="Only one.")) == "Only one."


REPEATED = """1 Ava entered the garage.
2 The lime is in the red_box.
3 Ava exited the garage.
4 Ben entered the garage.
5 Ben moved the lime to the green_bin.
6 Where will Ava look for the lime?\tred_box\t1
1 Ava entered the garage.
2 The lime is in the red_box.
3 Ava exited the garage.
4 Ben entered the garage.
5 Ben moved the lime to the green_bin.
6 Where will Ava look for the lime?\tgreen_bin\t1
1 Ava entered the garage.
2 The lime is in the red_box.
3 Ava exited the garage.
4 Ben entered the garage.
5 Ben moved the lime to the green_bin.
6 Where is the lime hiding?\tgreen_bin\t1
1 Ava entered the garage.
2 The lime is in the red_box.
3 Ava exited the garage.
4 Ben entered the garage.
5 Ben moved the lime to the green_bin.
6 Where is the lime really?\tgreen_bin\t1
"""


def test_a_story_told_again_on_other_lines_answers_as_if_read_on_its_own_lines(tmp_path):
    path = tmp_path / "repeated.txt"
    path.write_text(REPEATED)
    examples = list(TOMI.read(str(path)))
    shared = Evaluator(open_containers=True)
    together = [shared.outcome(e) for e in examples]
    alone = [Evaluator(open_containers=True).outcome(e) for e in examples]

    def seen(o):
        return (o.answer, o.say, o.passed, o.error, o.because)

    assert [seen(o) for o in together] == [seen(o) for o in alone]
    assert [o.passed for o in together] == [True, False, False, True]
    assert "(line 8)" in together[1].because and together[2].error.startswith(f"{path}:18:")
    assert sum(shared.shapes.values()) == 1  # the refused question, counted once
