"""Reading an event stream: lines as they arrive, a bad line an error for that line only."""

from __future__ import annotations

import os
import sys
import types

import pytest

from tests.perception.test_events import parse, refusal
from tomcli.errors import TomError
from tomcli.perception.reading import json_record, stream_lines


def test_lines_arrive_one_by_one_and_a_bad_byte_spoils_only_its_line(tmp_path):
    path = tmp_path / "s.jsonl"
    path.write_bytes(b'{"a": 1}\n\xff\xfe\n{"b": \x00}\n\n{"c": 3}\r\n')
    lines = list(stream_lines(str(path)))
    assert [n for n, _ in lines] == [1, 2, 3, 4, 5]
    assert lines[0][1] == '{"a": 1}' and lines[4][1] == '{"c": 3}' and lines[3][1] == ""
    assert isinstance(lines[1][1], TomError) and "UTF-8" in lines[1][1].message
    assert isinstance(lines[2][1], TomError) and lines[2][1].column == 7
    assert json_record("   ", "s", 1) is None


def test_a_missing_file_is_an_error():
    with pytest.raises(TomError, match="no such file"):
        list(stream_lines("/nonexistent/stream.jsonl"))


def test_a_quiet_live_stream_says_so_and_goes_on(monkeypatch):
    read, write = os.pipe()
    pipe = types.SimpleNamespace(fileno=lambda: read)
    monkeypatch.setattr(sys, "stdin", types.SimpleNamespace(buffer=pipe))
    lines = stream_lines("-", idle=0.05)
    os.write(write, b'{"a": 1}\n{"b"')
    assert next(lines) == (1, '{"a": 1}')
    assert next(lines) == (1, None)  # half a line, then silence
    os.write(write, b": 2}\n")
    assert next(lines) == (2, '{"b": 2}')
    os.close(write)
    assert list(lines) == []
    os.close(read)


def test_json_nested_too_deeply_is_one_bad_line():
    error = refusal("[" * 100_000 + "]" * 100_000)
    assert error.message == "not JSON: nested too deeply" and error.line == 3


def test_a_raw_line_separator_inside_a_json_string_is_part_of_the_line(tmp_path):
    path = tmp_path / "s.jsonl"
    line = '{"t": 1, "event": "ask", "text": "Where\u2028is\u0085it?"}'
    path.write_text(line + '\n{"t": 2}\n', encoding="utf-8")
    lines = list(stream_lines(str(path)))
    assert [n for n, _ in lines] == [1, 2]
    assert parse(str(lines[0][1])).data["text"] == "Where\u2028is\u0085it?"


def test_a_line_past_the_limit_is_an_error_for_that_line_only(tmp_path, monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "64")
    path = tmp_path / "s.jsonl"
    path.write_bytes(b'{"a": 1}\n' + b"x" * 100_000 + b'\n{"b": 2}\n')
    lines = list(stream_lines(str(path)))
    assert [n for n, _ in lines] == [1, 2, 3] and lines[2][1] == '{"b": 2}'
    assert isinstance(lines[1][1], TomError) and lines[1][1].message == "the line is longer than 64 bytes"
    assert "TOM_MAX_LINE_BYTES" in (lines[1][1].hint or "")


def test_a_live_line_past_the_limit_is_dropped_as_it_comes(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "64")
    read, write = os.pipe()
    monkeypatch.setattr(
        sys, "stdin", types.SimpleNamespace(buffer=types.SimpleNamespace(fileno=lambda: read))
    )
    lines = stream_lines("-", idle=0.05)
    os.write(write, b"y" * 50)
    assert next(lines) == (0, None)
    os.write(write, b"y" * 50)  # past the limit, and still no line break: not held
    overlong = next(lines)
    assert overlong[0] == 1 and isinstance(overlong[1], TomError)
    os.write(write, b"y" * 1000 + b'\n{"a": 1}\n')
    assert next(lines) == (2, '{"a": 1}')
    os.close(write)
    assert list(lines) == []
    os.close(read)


def test_a_file_whose_line_never_ends_stops_with_one_error(monkeypatch):
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", "100000")
    lines = list(stream_lines("/dev/zero"))
    assert len(lines) == 1 and lines[0][0] == 1 and isinstance(lines[0][1], TomError)
    assert lines[0][1].message == "the line is longer than 65536 bytes and has no line break: reading stopped"


def test_a_live_line_that_never_ends_stops_the_stream_on_that_line(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "64")
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", "1000")
    read, write = os.pipe()
    monkeypatch.setattr(
        sys, "stdin", types.SimpleNamespace(buffer=types.SimpleNamespace(fileno=lambda: read))
    )
    os.write(write, b"y" * 3000)
    lines = stream_lines("-", idle=0.05)
    said = [(number, getattr(error, "message", error)) for number, error in lines if error is not None]
    assert said == [
        (1, "the line is longer than 64 bytes"),
        (1, "the line is longer than 64 bytes and has no line break: reading stopped"),
    ]
    os.close(write)
    os.close(read)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('{"n": ' + "1" * 5000 + "}", "not JSON: a number longer than 4300 digits"),
        ('{"text": "\\udfff"}', "not JSON: not valid Unicode: a lone surrogate \\udfff"),
    ],
)
def test_json_that_cannot_be_held_is_an_error_for_its_line(text, message):
    with pytest.raises(TomError) as refused:
        json_record(text, "s.jsonl", 7)
    error = refused.value
    assert (error.message, error.source, error.line) == (message, "s.jsonl", 7)
