"""Hostile input to the readers, in the manner of `test_fuzz.py`: JSON lines, CSV cells, limits
in the environment and numeric options built from the pieces that once crashed them (long
integers, surrogate escapes, unhashable literals, deep nesting, non-ASCII digits, nan).

Exactly these properties: a reader gives a value or a `TomError` (a setting: a `SettingError`,
an option: a usage error), never another exception; what is written as JSON Lines is one line
of UTF-8 that reads back as the same value.
"""

from __future__ import annotations

import csv
import json
import math

import pytest
import typer
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tomcli.errors import TomError
from tomcli.interfaces.commands.options import TIMEOUT_RANGE, finite_between
from tomcli.interfaces.formats import formats
from tomcli.json_lines import json_line
from tomcli.perception.reading import json_record
from tomcli.sources import LIMIT_RANGE, InputLimits, SettingError

PIECES = [
    "9" * 4301, "-" + "1" * 5000, "1e999", "\\ud800", "\\udc00x", "\\ud83d\\ude00", "\\\\ud800",
    "[" * 3000, "]", "{", "}", '"', ":", ",", "{[1]: 2}", "{{}}", "['\\ud800']", "\u2028", "\x85",
    "true", "null", "NaN", "Infinity", "'", "(", ")", "set()", "\\", "\n", "\r", "é",
]  # fmt: skip
FRAGMENTS = st.lists(st.one_of(st.sampled_from(PIECES), st.text(max_size=8)), max_size=12).map("".join)
SETTINGS = dict(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@settings(**SETTINGS)
@given(FRAGMENTS)
def test_a_stream_line_is_an_object_or_a_tom_error(text):
    line = text.replace("\n", " ")
    try:
        record = json_record(line, "s.jsonl", 1)
    except TomError as error:
        assert error.line == 1 and error.message
    else:
        assert record is None or isinstance(record, dict)
        json_line(record).encode("utf-8")


@settings(**SETTINGS)
@given(st.lists(FRAGMENTS, min_size=1, max_size=4))
def test_json_lines_files_give_examples_or_refusals(tmp_path_factory, lines):
    path = tmp_path_factory.mktemp("jsonl") / "s.jsonl"
    records = [
        '{"story": "A enters.", "question": "Where is A?", "answer": ' + json.dumps(t) + "}" for t in lines
    ]
    path.write_text("\n".join(records + [t.replace("\n", " ") for t in lines]) + "\n", encoding="utf-8")
    try:
        examples = list(formats()["jsonl"].read(str(path)))
    except TomError as error:  # the whole file (a NUL byte: a binary file)
        assert error.source == str(path) and error.line
        return
    for example in examples:
        json_line([example.story, example.question, example.gold]).encode("utf-8")
        assert example.refusal is None or example.refusal.line


@settings(**SETTINGS)
@given(st.lists(st.tuples(FRAGMENTS, FRAGMENTS), min_size=1, max_size=4))
def test_csv_cells_give_examples_or_refused_rows(tmp_path_factory, rows):
    path = tmp_path_factory.mktemp("csv") / "s.csv"
    with path.open("w", newline="", encoding="utf-8", errors="surrogatepass") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer"])
        writer.writerows([story, "Where is A?", answer] for story, answer in rows)
    try:
        examples = list(formats()["csv"].read(str(path)))
    except TomError as error:  # the whole file (a lone surrogate written as bytes is not UTF-8)
        assert error.source == str(path)
        return
    for example in examples:
        json_line([example.story, example.question, example.gold]).encode("utf-8")
        assert example.refusal is None or example.refusal.line


@settings(max_examples=100, deadline=None)
@given(st.one_of(st.text(max_size=30), st.integers().map(str), st.sampled_from(["²", "٣", "1_000", "0x10"])))
def test_a_limit_in_the_environment_is_taken_or_a_setting_error(value):
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("TOM_MAX_LINE_BYTES", value.replace("\0", ""))
        try:
            limits = InputLimits.from_environment()
        except SettingError as error:
            assert "TOM_MAX_LINE_BYTES" in error.message and str(LIMIT_RANGE[1]) in error.message
        else:
            assert LIMIT_RANGE[0] <= limits.line_bytes <= LIMIT_RANGE[1]


@settings(max_examples=100, deadline=None)
@given(st.one_of(st.floats(), st.none()))
def test_a_timeout_is_finite_and_in_range_or_a_usage_error(value):
    check = finite_between(*TIMEOUT_RANGE, "seconds")
    try:
        taken = check(value)
    except typer.BadParameter as error:
        assert "seconds from 0.001 to 86400" in str(error)
    else:
        assert taken is None or (math.isfinite(taken) and TIMEOUT_RANGE[0] <= taken <= TIMEOUT_RANGE[1])


@settings(max_examples=100, deadline=None)
@given(
    st.recursive(st.text(), lambda inner: st.lists(inner) | st.dictionaries(st.text(), inner), max_leaves=8)
)
def test_json_lines_output_is_one_line_of_utf8_reading_back_the_same(value):
    line = json_line(value)
    assert line.splitlines() == [line] or line == ""
    assert json.loads(line.encode("utf-8")) == value
