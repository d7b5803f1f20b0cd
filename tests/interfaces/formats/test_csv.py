"""CSV benchmarks: stories as text or list literals, column names of the user's own, and bad
rows refused one by one."""

from __future__ import annotations

import csv
import json

import pytest
from typer.testing import CliRunner

from tests.support.benchmark_files import NUMBERED, QUESTION, passed
from tomcli.errors import TomError
from tomcli.interfaces.formats import formats

runner = CliRunner()


def test_csv_stories_as_text_or_list_literals(tmp_path, tom_app):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer", "question_type"])
        writer.writerow([NUMBERED, QUESTION, "box", "first_order"])
        writer.writerow([repr(NUMBERED.splitlines()), QUESTION, "box", "first_order"])
        writer.writerow([json.dumps(NUMBERED.splitlines()), "Is the apple in the basket?", "True", "reality"])
    assert passed("csv", path) == [True, True, True]
    result = runner.invoke(tom_app, ["eval", "csv", str(path)])
    assert result.exit_code == 0 and "3 passed, 0 failed" in result.output


def test_csv_column_names_are_the_user_s_and_a_missing_one_is_named(tmp_path, tom_app):
    path = tmp_path / "s.csv"
    path.write_text(f'text,q,gold\n"{NUMBERED}",{QUESTION},box\n', encoding="utf-8")
    with pytest.raises(TomError, match="no column story, question, answer"):
        list(formats()["csv"].read(str(path)))
    options = ["--story-column", "text", "--question-column", "q", "--answer-column", "gold"]
    result = runner.invoke(tom_app, ["eval", "csv", str(path), *options])
    assert result.exit_code == 0 and "1 passed, 0 failed" in result.output


def test_a_bad_csv_row_is_refused_and_the_rows_after_it_are_read(tmp_path):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer"])
        writer.writerow(["only a story"])
        writer.writerow(["[" * 30_000, QUESTION, "box"])
        writer.writerow([NUMBERED, QUESTION, "box"])
    short, deep, good = formats()["csv"].read(str(path))
    assert short.refusal is not None and short.refusal.message == "a row without question, answer"
    assert short.refusal.line == 2 and short.refusal.hint
    assert deep.refusal is not None and "nested too deeply" in deep.refusal.message and deep.refusal.line == 3
    assert good.refusal is None and (good.line, good.index) == (4 + NUMBERED.count("\n"), 3)


@pytest.mark.parametrize(
    ("answer", "message"),
    [
        ("{[1]: 2}", "unhashable type: 'list'"),
        ("{{}}", "unhashable type: 'dict'"),
        ("['\\ud800']", "not valid Unicode"),
    ],
)
def test_a_csv_cell_python_cannot_build_refuses_its_row(tmp_path, answer, message):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer"])
        writer.writerow(["Mila entered the den.", "Where is Mila?", answer])
        writer.writerow([NUMBERED, QUESTION, "box"])
    bad, good = formats()["csv"].read(str(path))
    assert bad.refusal is not None and message in bad.refusal.message
    assert (bad.refusal.source, bad.refusal.line, bad.refusal.text) == (str(path), 2, answer)
    assert good.refusal is None


def test_a_csv_row_past_the_line_limit_is_refused_and_the_rest_read(tmp_path):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer"])
        writer.writerow(["A enters. " * 7_000, QUESTION, "box"])
        writer.writerow([NUMBERED, QUESTION, "box"])
    long, good = formats()["csv"].read(str(path))
    assert long.refusal is not None and long.refusal.message == "a row longer than 65536 bytes"
    assert long.refusal.line == 2 and good.refusal is None
