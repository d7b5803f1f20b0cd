"""`tom eval`: the format readers, scoring per question type, and the command's outputs.

The stories here are written for the tests in the benchmarks' styles; the shared ToMi
splits (never copied into the project) are read where they exist.
"""

from __future__ import annotations

import itertools
import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.support.storytelling import SHARED
from tomcli.errors import TomError
from tomcli.interfaces.evaluate.evaluator import Evaluator, gold_expected
from tomcli.interfaces.evaluate.scoring import summary
from tomcli.interfaces.formats import formats
from tomcli.interfaces.formats.tomi import question_form

STORY = """\
1 Mia hates the red_pepper
2 Theo entered the sun_room.
3 Mia entered the sun_room.
4 The plum is in the blue_crate.
5 Mia exited the sun_room.
6 Theo moved the plum to the green_tub.
7 Where will Mia look for the plum?\tblue_crate\t1
8 Where is the plum really?\tgreen_tub\t1
1 Ava entered the garage.
2 Ben entered the garage.
3 The lime is in the red_box.
4 Ben exited the garage.
5 Ava moved the lime to the green_bin.
6 Ava exited the garage.
7 Ben entered the garage.
8 Where does Ava think that Ben searches for the lime?\tgreen_bin\t1
9 Where was the lime at the beginning?\tred_box\t1
"""
TRACE = "a,b,first_order_1_tom,false_belief\na,reality,true_belief\nx,second_order_0_no_tom,y\nmemory,t\n"
TOMI = formats()["tomi"]
runner = CliRunner()


@pytest.fixture
def tomi_file(tmp_path: Path) -> Path:
    path = tmp_path / "stories.txt"
    path.write_text(STORY)
    (tmp_path / "stories.trace").write_text(TRACE)
    return path


# ---------------------------------------------------------------- readers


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


# ---------------------------------------------------------------- the command


def test_eval_prints_accuracy_per_type_and_the_closing_line(tomi_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file)])
    lines = result.output.splitlines()
    assert result.exit_code == 1  # one disagreement
    assert any(line.split() == ["second_order_0_no_tom", "0", "1", "0.0%"] for line in lines)
    assert lines[-1] == "3 passed, 1 failed"


def test_eval_json_and_disagreements(tomi_file, tmp_path, tom_app):
    report = tmp_path / "disagreements.txt"
    result = runner.invoke(
        tom_app, ["eval", "tomi", str(tomi_file), "--json", "--disagreements", str(report)]
    )
    records = [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]
    assert len(records) == 4
    assert records[2] == {
        "file": str(tomi_file),
        "line": 16,
        "index": 3,
        "type": "second_order_0_no_tom",
        "question": "Where does Ava think that Ben searches for the lime?",
        "gold": "green_bin",
        "answer": ["red_box"],
        "say": "Ava believes Ben will look for the lime in the red_box.",
        "passed": False,
    }
    written = report.read_text()
    assert written == (
        f"# {tomi_file}:16  question 3  second_order_0_no_tom\n"
        "The containers are open.\nAgents trust everyone.\n"  # the settings it was scored under
        "Ava entered the garage.\nBen entered the garage.\nThe lime is in the red_box.\n"
        "Ben exited the garage.\nAva moved the lime to the green_bin.\nAva exited the garage.\n"
        "Ben entered the garage.\n"
        "Where does Ava think that Ben searches for the lime? => green_bin   # tom: Ava believes"
        " Ben will look for the lime in the red_box.\n"
        "# why: Ava and Ben both saw that the lime was in the red_box (line 11). Ben did not see Ava"
        " move the lime to the green_bin (line 13): Ben had left the garage (line 12). Ava did not see"
        " Ben come in and see inside the red_box (line 15): Ava had left the garage (line 14).\n"
    )
    assert "Mia" not in written  # only the disagreeing story


def test_closed_containers_change_the_answers(tomi_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), "--containers", "closed"])
    assert result.output.splitlines()[-1] == "3 passed, 1 failed"


def test_an_unknown_format_is_a_usage_error(tomi_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "babi", str(tomi_file)])
    assert result.exit_code == 2 and "unknown format 'babi'" in result.output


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

REFUSED = """\
1 Ava entered the garage.
2 The lime is in the red_box.
3 Ava hung out in the garage.
4 Where is the lime really?\tred_box\t1
5 Where was the lime at the beginning?\tred_box\t1
1 Ben entered the den.
2 Ben hung out in the den.
3 Where is Ben really?\tden\t1
1 Ava entered the garage.
2 The lime is in the red_box.
3 Where is the lime hiding?\tred_box\t1
"""


@pytest.fixture
def refused_file(tmp_path: Path) -> Path:
    path = tmp_path / "refused.txt"
    path.write_text(REFUSED)
    return path


def test_refusals_are_counted_apart_shown_and_summed_up_by_shape(tomi_file, refused_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), str(refused_file)])
    lines = result.stdout.splitlines()
    assert result.exit_code == 1
    assert lines[0].split() == ["question", "type", "passed", "refused", "total", "accuracy"]
    assert lines[lines.index("refused sentences, by shape:") - 1].split() == ["total", "3", "4", "8", "37.5%"]
    assert lines[-4:] == [
        "refused sentences, by shape:",
        '      2 × "<Agent> hung out in the <room>."',  # one per story, however many questions it has
        '      1 × "Where is the <object> hiding?"',
        "3 passed, 1 failed, 4 refused",
    ]
    errors = [line for line in result.stderr.splitlines() if ": error: " in line]
    assert errors == [
        f"{refused_file}:3:5: error: unexpected word 'hung'",
        f"{refused_file}:7:5: error: unexpected word 'hung'",
        f"{refused_file}:11:14: error: no object or container called 'lime hiding' in the story",
    ]


def test_only_the_first_few_refusals_are_shown(tmp_path, tom_app):
    path = tmp_path / "many.txt"
    path.write_text(
        "".join(f"1 Ava entered the garage.\n2 Ava sat down {n}.\n3 Is Ava here?\tyes\t1\n" for n in range(8))
    )
    result = runner.invoke(tom_app, ["eval", "tomi", str(path)])
    assert sum(": error: " in line for line in result.stderr.splitlines()) == 5
    assert result.stderr.splitlines()[-1] == "… 3 more refusals not shown (--json lists them all)"
    assert result.stdout.splitlines()[-1] == "0 passed, 0 failed, 8 refused"


def test_json_records_carry_the_refusal_with_its_column(refused_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(refused_file), "--json"])
    records = [json.loads(line) for line in result.stdout.splitlines()]
    assert [(r["error_line"], r["error_column"]) for r in records] == [(3, 5), (3, 5), (7, 5), (11, 14)]
    assert records[0]["error"].startswith(f"{refused_file}:3:5: error: unexpected word 'hung'")
    assert records[0]["passed"] is False and records[0]["answer"] is None
    assert result.stderr.splitlines()[-1] == "0 passed, 0 failed, 4 refused"  # the summary on stderr


def test_the_summary_as_json(tomi_file, refused_file, tmp_path, tom_app):
    out = tmp_path / "summary.json"
    runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), str(refused_file), "--summary-json", str(out)])
    written = json.loads(out.read_text())
    assert written["types"]["second_order_0_no_tom"] == {"passed": 0, "failed": 1, "refused": 0, "total": 1}
    assert written["types"]["reality"] == {"passed": 1, "failed": 0, "refused": 2, "total": 3}
    assert written["total"] == {"passed": 3, "failed": 1, "refused": 4, "total": 8}
    assert written["refused_shapes"] == {
        "<Agent> hung out in the <room>.": 2,
        "Where is the <object> hiding?": 1,
    }
    assert written["unreadable_files"] == []


def test_an_unreadable_file_is_reported_and_the_others_are_read(tomi_file, tmp_path, tom_app):
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"1 Jack\xff entered the hallway.\n")
    result = runner.invoke(tom_app, ["eval", "tomi", str(bad), str(tomi_file)])
    assert result.exit_code == 1 and f"{bad}:1:7: error: the file is not valid UTF-8" in result.stderr
    assert result.stdout.splitlines()[-1] == "3 passed, 1 failed"


def test_a_bad_record_is_refused_and_the_rest_of_its_file_is_read(tomi_file, tmp_path, tom_app):
    bad = tmp_path / "bad.txt"
    bad.write_text("Jack entered the hallway.\n" + tomi_file.read_text())
    result = runner.invoke(tom_app, ["eval", "tomi", str(bad), "--json"])
    assert result.exit_code == 1 and f"{bad}:1:1: error: a bAbI line starts with its number" in result.stderr
    records = [json.loads(line) for line in result.stdout.splitlines()]
    assert [r["passed"] for r in records] == [False, True, True, False, True]
    assert records[0]["type"] == "unreadable" and records[0]["error_line"] == 1
    assert result.stderr.rstrip().endswith("3 passed, 1 failed, 1 refused")
    deep = tmp_path / "deep.jsonl"
    good = {"story": "Ava entered the garage. The lime is in the red_box.", "question": "Where is the lime?"}
    deep.write_text("[" * 30_000 + "]" * 30_000 + "\n" + json.dumps({**good, "answer": "red_box"}) + "\n")
    result = runner.invoke(tom_app, ["eval", "jsonl", str(deep)])
    assert result.exit_code == 1 and "not JSON: nested too deeply" in result.stderr
    assert "Traceback" not in result.output
    assert result.stdout.splitlines()[-1] == "1 passed, 0 failed, 1 refused"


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


# ---------------------------------------------------------------- disagreements replayed, outputs


def test_disagreements_are_stories_that_check_replays_failing_as_reported(
    tomi_file, refused_file, tmp_path, tom_app
):
    """Each disagreement is a story of its own, with its settings: `tom check` fails each one
    exactly as `tom eval` reported it (a wrong answer as the same answer, a refusal as the same error)."""
    report = tmp_path / "disagreements.tom"
    evaluated = runner.invoke(
        tom_app, ["eval", "tomi", str(tomi_file), str(refused_file), "--disagreements", str(report)]
    )
    written = report.read_text()
    assert written.count("\n---\n") == 4  # five blocks
    checked = runner.invoke(
        tom_app, ["check", str(report)]
    )  # closed containers by default: the file says open
    assert checked.exit_code == 1 and checked.stdout.splitlines()[-1] == "0 passed, 5 failed"
    reported = re.findall(r"# tom: (.*)", written)
    got = re.findall(r"^  got:      .* \((.*)\)$", checked.stdout, re.MULTILINE)
    assert got == [reported[0]] == ["Ava believes Ben will look for the lime in the red_box."]
    refused = [line for line in checked.stderr.splitlines() if ": error: " in line]
    assert [line.split(": error: ")[1] for line in refused] == [r.split(": error: ")[1] for r in reported[1:]]
    assert evaluated.stdout.splitlines()[-1] == "3 passed, 1 failed, 4 refused"


@pytest.mark.parametrize("option", ["--disagreements", "--summary-json"])
def test_an_output_that_is_an_input_is_refused_before_anything_is_written(tomi_file, option, tom_app):
    before = tomi_file.read_text()
    same_file = str(tomi_file.parent / "." / tomi_file.name)
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), option, same_file])
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr == f"error: {option} '{same_file}' is also an input; writing it would destroy it\n"
    assert tomi_file.read_text() == before


def test_an_output_in_a_missing_folder_is_a_usage_error(tomi_file, tmp_path, tom_app):
    result = runner.invoke(
        tom_app, ["eval", "tomi", str(tomi_file), "--summary-json", str(tmp_path / "no" / "s.json")]
    )
    assert result.exit_code == 2 and "cannot write --summary-json" in result.stderr
    assert "No such file or directory" in result.stderr


@pytest.mark.parametrize("options", [[], ["--json"]])
def test_every_number_of_jobs_gives_what_one_job_gives(tomi_file, refused_file, tmp_path, options, tom_app):
    files = [str(tomi_file), str(refused_file), str(tomi_file)]
    results, summaries = [], []
    for jobs in ("1", "2", "5"):
        out = tmp_path / f"summary-{jobs}.json"
        result = runner.invoke(
            tom_app, ["eval", "tomi", *files, *options, "--jobs", jobs, "--summary-json", str(out)]
        )
        results.append((result.exit_code, result.stdout, result.stderr))
        summaries.append(out.read_text())
    assert results[0][0] == 1 and "refused sentences, by shape:" in results[0][2 if options else 1]
    assert results[1:] == [results[0], results[0]]
    assert summaries[1:] == [summaries[0], summaries[0]]


def test_examples_are_answered_story_by_story_wherever_a_story_is_told(tomi_file):
    from tomcli.interfaces.evaluate.parallel import story_groups

    examples = list(TOMI.read(str(tomi_file))) * 3
    stories = story_groups(examples)
    assert sorted(i for story in stories for i in story) == list(range(len(examples)))
    assert [story[0] for story in stories] == sorted(story[0] for story in stories)
    for story in stories:
        assert len({tuple(text for _, text in examples[i].story) for i in story}) == 1
    assert len(stories) == len({e.story for e in examples}) == 2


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


def test_the_refused_shapes_add_up_in_file_order_for_every_number_of_jobs(tmp_path, tom_app):
    """Two shapes refused once each: their order in the summary is the order they are met in."""
    path = tmp_path / "interleaved.jsonl"
    stories = ["Ava entered the garage. Ava hung out in the garage.", "Ben entered the den."]
    records = [
        {"story": stories[1], "question": "Where is Ben?", "answer": "den"},
        {"story": stories[0], "question": "Where is Ava?", "answer": "garage"},
        {"story": stories[1], "question": "Where is Ben hiding?", "answer": "den"},
    ]  # answered story by story, Ben's question would be refused first
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    evaluator = Evaluator(open_containers=True)
    in_order = [evaluator.outcome(e) for e in formats()["jsonl"].read(str(path))]
    expected = summary(in_order, evaluator.shapes)
    first, second = evaluator.shapes  # each refused once: the summary lists them as met
    assert "hung out" in first and "hiding" in second
    for jobs in ("1", "2", "3"):
        result = runner.invoke(tom_app, ["eval", "jsonl", str(path), "--jobs", jobs])
        assert result.stdout.splitlines() == expected
