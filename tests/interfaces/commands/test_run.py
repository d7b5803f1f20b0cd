"""`tom run` end to end: output, the `--json` schema, standard input, errors and the lines not read."""

from __future__ import annotations

import json

from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS


def test_run_prints_each_question_with_its_answer():
    result = tom("run", str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 0, result.stderr
    lines = result.stdout.decode().splitlines()
    at = lines.index("Where does A believe the red cube is?")
    assert lines[at + 1] == "  A believes the red cube is in box 1."


def test_json_schema_one_object_per_question():
    result = tom("run", "--json", str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 0
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    questions = [line for line in (SCENARIOS / "sally_anne.tom").read_text().splitlines() if "=>" in line]
    assert len(records) == len(questions)
    for record in records:
        assert {"file", "line", "question", "formula", "answer", "say"} <= set(record)
        assert isinstance(record["file"], str) and isinstance(record["line"], int)
        assert isinstance(record["answer"], bool | list)
    by_question = {r["question"]: r for r in records}
    where = by_question["Where does A believe the red cube is?"]
    assert where["answer"] == ["box 1"] and where["formula"] == "B_A In(red cube, x)"
    assert by_question["Does A see B?"]["answer"] is False
    assert by_question["B_x In(red cube, y)"]["answer"] == [["A", "box 1"], ["B", "box 2"]]
    assert by_question["Who believes the red cube is in box 1?"]["answer"] == ["A"]


def test_run_reads_standard_input_and_several_files():
    story = b"A and B are in the room.\nA puts the cube in box 1.\nWhere is the cube?\n"
    result = tom("run", "--json", "-", str(SCENARIOS / "second_order.tom"), stdin=story)
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert records[0]["file"] == "<stdin>" and records[0]["answer"] == ["box 1"]
    assert records[1]["file"].endswith("second_order.tom")


def test_bad_input_is_one_clear_error_without_traceback(tmp_path):
    story = tmp_path / "bad.tom"
    story.write_text("A is in the room.\nA jumpz into box 1.\n")
    result = tom("run", str(story))
    err = result.stderr.decode()
    assert result.returncode == 1
    assert err.startswith(f"{story}:2:3: error: unexpected word 'jumpz'")
    assert "Traceback" not in err and "^" in err and "expected:" in err


def test_binary_and_non_utf8_files(tmp_path):
    nul = tmp_path / "nul.tom"
    nul.write_bytes(b"A is in the room.\nA en\0ters.\n")
    result = tom("run", str(nul))
    assert (
        result.returncode == 1 and f"{nul}:2:5: error: the file contains a NUL byte" in result.stderr.decode()
    )
    latin = tmp_path / "latin.tom"
    latin.write_bytes("A is in the room.\nA puts the cr\xe8me in box 1.\n".encode("latin-1"))
    result = tom("run", str(latin))
    assert (
        result.returncode == 1
        and f"{latin}:2:14: error: the file is not valid UTF-8" in result.stderr.decode()
    )


def test_an_error_keeps_the_answers_before_it(tmp_path):
    story = tmp_path / "half.tom"
    story.write_text("A is in the room.\nA puts the cube in box 1.\nWhere is the cube?\nB leaves.\n")
    result = tom("run", str(story))
    assert "The cube is in box 1." in result.stdout.decode()
    assert f"{story}:4:1: error: B is not in the room" in result.stderr.decode()


def test_run_says_how_many_lines_of_the_story_were_not_read(tmp_path):
    story = tmp_path / "half.tom"
    story.write_text("A enters.\nB leaves.\nA leaves.\n\nDoes A see A?\n")
    err = tom("run", str(story)).stderr.decode()
    assert err.startswith(f"{story}:2:1: error: B is not in the room")
    assert err.endswith("\n  2 more lines of this story not read\n")  # the blank line aside
    story.write_text("A enters.\nB leaves.\n")
    assert "not read" not in tom("run", str(story)).stderr.decode()


def test_json_with_the_console_asked_for_says_the_console_is_replaced():
    story = str(SCENARIOS / "sally_anne.tom")
    warned = tom("run", "--json", "--say", "console", story)
    assert warned.returncode == 0 and all(line.startswith(b"{") for line in warned.stdout.splitlines())
    assert warned.stderr.decode() == "warning: --json prints JSON records in place of the console's answers\n"
    assert tom("run", "--json", story).stderr == b""


def test_a_story_past_the_bound_on_worlds_is_warned_of_at_its_line_and_answered(tmp_path):
    story = tmp_path / "tellings.tom"
    story.write_text(
        "A, B, C and D are in the room.\nA puts the marble in box 1.\n"
        + "".join(
            f"{'ABCD'[k % 4]} tells {'ABCD'[(k + 3) % 4]} that the marble is in box {k % 3 + 1}.\n"
            for k in range(5)
        )
        + "Where does D think the marble is? => box 2\n"
    )
    result = tom("run", str(story), "--max-worlds", "40")
    assert result.returncode == 0, result.stderr
    warning = result.stderr.decode()
    assert (
        f"{story}:" in warning and ": warning: the belief model would grow past --max-worlds here" in warning
    )
    assert "Traceback" not in warning and warning.count("warning:") == 1
    assert "D believes the marble is in box 2." in result.stdout.decode()


def test_a_refused_question_is_an_error_for_its_line_and_the_story_goes_on(tmp_path):
    """Asking changes no belief: the lines after a refused question are told as if it was answered."""
    story = tmp_path / "asked.tom"
    story.write_text(
        "Sally and Anne are in the room.\nWhere is the zorb?\nThe marble is in the basket.\n"
        "Where does Sally thinks the marble is?\nWho is the zorb in?\nSally leaves.\nWhere is the marble?\n"
    )
    result = tom("run", str(story))
    assert result.returncode == 1
    assert result.stdout.decode().count("The marble is in the basket.") == 1
    errors = result.stderr.decode()
    assert f"{story}:2:14: error: no object or container called 'zorb'" in errors
    assert f"{story}:5:" in errors and "not read" not in errors


def test_a_line_that_does_not_parse_goes_on_only_if_it_reads_as_a_question(tmp_path):
    story = tmp_path / "typo.tom"
    story.write_text(
        "A is in the room.\nWhere iz the cube now?\nA puts the cube in box 1.\nWhere is the cube?\n"
    )
    goes_on = tom("run", str(story))
    assert "The cube is in box 1." in goes_on.stdout.decode() and "not read" not in goes_on.stderr.decode()
    story.write_text("A is in the room.\nA putz the cube in box 1.\nWhere is the cube?\n")
    stops = tom("run", str(story))
    assert "1 more line of this story not read" in stops.stderr.decode()


def test_several_files_each_get_a_header_on_the_console_and_none_in_json():
    story = b"A is in the room.\nA puts the cube in box 1.\nWhere is the cube?\n"
    shown = tom("run", "-", str(SCENARIOS / "sally_anne.tom"), stdin=story).stdout.decode().splitlines()
    assert shown[:3] == ["==> <stdin> <==", "Where is the cube?", "  The cube is in box 1."]
    assert shown[3:5] == ["", f"==> {SCENARIOS / 'sally_anne.tom'} <=="]
    assert "==>" not in tom("run", str(SCENARIOS / "sally_anne.tom")).stdout.decode()
    records = tom("run", "--json", "-", str(SCENARIOS / "sally_anne.tom"), stdin=story).stdout.decode()
    assert all(line.startswith("{") for line in records.splitlines())


def test_a_question_too_large_for_the_regression_is_refused_and_the_story_read_on(
    tmp_path, tom_app, monkeypatch
):
    """Guards that a question refused past the regression's budget is an error for its line only:
    `tom run` answers the lines after it (it once stopped reading the story there)."""
    from typer.testing import CliRunner

    from tomcli.logic.engines.general import engine

    monkeypatch.setattr(engine, "MIN_STEPS", 300)  # room for a simple question, not a deep one
    monkeypatch.setattr(engine, "STEPS_PER_WORLD", 0)
    story = tmp_path / "deep.tom"
    story.write_text(
        "A, B, C and D are in the room.\nA puts the marble in box 1.\n"
        + "".join(
            f"{'ABCD'[k % 4]} tells {'ABCD'[(k + 3) % 4]} that the marble is in box {k % 3 + 1}.\n"
            for k in range(5)
        )
        + "Where does A think that B thinks that D thinks the marble is?\n"
        + "D moves the marble to box 3.\nWhere is the marble?\n"
    )
    result = CliRunner().invoke(tom_app, ["run", str(story), "--max-worlds", "40"])
    assert result.exit_code == 1
    assert f"{story}:8:1: error: this question is too large to answer" in result.output
    assert "steps of work" in result.output and "not read" not in result.output
    assert "The marble is in box 3." in result.output
