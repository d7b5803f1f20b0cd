"""JSON Lines benchmarks: numbered stories as text or lists, and field names of the user's own."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from tests.support.benchmark_files import NUMBERED, QUESTION, passed
from tomcli.interfaces.formats import Fields, formats

runner = CliRunner()


@pytest.mark.parametrize("story", [NUMBERED, NUMBERED.splitlines()])
def test_numbered_json_lines_stories_are_read(tmp_path, story):
    path = tmp_path / "s.jsonl"
    path.write_text(json.dumps({"story": story, "question": QUESTION, "answer": "box"}) + "\n")
    assert passed("jsonl", path) == [True]


def test_json_lines_field_names_are_the_user_s(tmp_path, tom_app):
    path = tmp_path / "s.jsonl"
    record = {"context": NUMBERED, "q": QUESTION, "label": "box", "kind": "first_order"}
    path.write_text(json.dumps(record) + "\n")
    assert passed("jsonl", path, Fields("context", "q", "label", "kind")) == [True]
    options = [
        "--story-field",
        "context",
        "--question-field",
        "q",
        "--answer-field",
        "label",
        "--type-field",
        "kind",
    ]
    result = runner.invoke(tom_app, ["eval", "jsonl", str(path), *options])
    assert result.exit_code == 0, result.output
    assert "first_order" in result.output and "1 passed, 0 failed" in result.output
    [unread] = formats()["jsonl"].read(str(path))
    assert unread.refusal is not None and unread.question_type == "unreadable"
    assert "a record without story, question, answer" in unread.refusal.message


GOOD_RECORD = json.dumps({"story": NUMBERED, "question": QUESTION, "answer": "box"})


@pytest.mark.parametrize(
    ("bad_line", "message"),
    [
        ('{"story": "x", "question": "q", "answer": ' + "9" * 5000 + "}", "a number longer than 4300 digits"),
        ('{"story": "x", "question": "q", "answer": "\\ud800"}', "not valid Unicode: a lone surrogate"),
        (
            json.dumps({"story": "x" * 70_000, "question": "q", "answer": "a"}),
            "the line is longer than 65536",
        ),
    ],
)
def test_a_json_line_that_cannot_be_held_is_one_refused_record(tmp_path, bad_line, message):
    path = tmp_path / "s.jsonl"
    path.write_text(f"{GOOD_RECORD}\n{bad_line}\n{GOOD_RECORD}\n", encoding="utf-8")
    first, bad, last = formats()["jsonl"].read(str(path))
    assert first.refusal is None and last.refusal is None and last.line == 3
    assert bad.refusal is not None and message in bad.refusal.message and bad.refusal.line == 2
