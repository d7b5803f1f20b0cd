"""Reading input text: each refusal is a `TomError` at FILE:LINE:COL with a hint for what was read."""

from __future__ import annotations

import io
import json
import sys
import types

import pytest

from tomcli.errors import TomError
from tomcli.sources import (
    EVENTS,
    OVERLONG,
    SHELL_INPUT,
    InputLimits,
    bounded_lines,
    decode_line,
    decode_lines,
    json_prefix,
    json_value,
    open_binary,
    read_lines,
    source_name,
    split_lines,
    story_lines,
)


def refusal(read, *args) -> TomError:
    with pytest.raises(TomError) as refused:
        read(*args)
    return refused.value


def test_a_story_file_is_its_lines_without_a_byte_order_mark(tmp_path):
    story = tmp_path / "story.tom"
    story.write_bytes("\ufeffA enters.\r\nWhere is A?\n".encode())
    assert read_lines(str(story)) == ["A enters.", "Where is A?"]


def test_a_missing_file(tmp_path):
    path = str(tmp_path / "missing.tom")
    error = refusal(read_lines, path)
    assert error.render() == (
        f"{path}: error: cannot open '{path}': no such file\n"
        "  hint: check the path; '-' reads the story from standard input"
    )


def test_a_directory_says_whether_it_holds_stories(tmp_path):
    assert (
        refusal(read_lines, str(tmp_path)).message
        == f"'{tmp_path}' is a directory with no .tom files under it"
    )
    (tmp_path / "one.tom").write_text("A enters.\n")
    error = refusal(read_lines, str(tmp_path))
    assert error.message == f"'{tmp_path}' is a directory"
    assert error.hint == "'tom check DIR' checks every .tom file under a directory; give 'tom run' files"


def test_a_nul_byte_is_placed_at_its_line_and_column(tmp_path):
    story = tmp_path / "binary.tom"
    story.write_bytes(b"A enters.\nB e\0nters.\n")
    error = refusal(read_lines, str(story))
    assert (error.source, error.line, error.column) == (str(story), 2, 4)
    assert error.message == "the file contains a NUL byte"
    assert error.hint == "is this a binary file? stories are plain UTF-8 text"


def test_bad_utf8_is_placed_at_its_first_bad_byte():
    error = refusal(decode_lines, b"A enters.\nB \xff enters.\n", "story.tom")
    assert error.render() == (
        "story.tom:2:3: error: the file is not valid UTF-8 (byte 0xff)\n  hint: save the story as UTF-8 text"
    )


def test_standard_input_is_named_stdin(monkeypatch):
    monkeypatch.setattr(sys, "stdin", types.SimpleNamespace(buffer=io.BytesIO(b"A enters.\n\xc3(\n")))
    error = refusal(story_lines, "-")
    assert (error.source, error.line, error.column) == ("<stdin>", 2, 1)
    assert source_name("-") == "<stdin>" and source_name("a.tom") == "a.tom"


def test_a_stream_line_is_decoded_alone_and_placed_on_its_own_line():
    assert decode_line("\ufeff{}\r\n".encode(), "events.jsonl", 7, EVENTS) == "{}"
    error = refusal(decode_line, b'{"t": 1\0}\n', "events.jsonl", 7, EVENTS)
    assert (error.line, error.column, error.message) == (7, 8, "the line contains a NUL byte")
    assert error.hint == "is the tracker writing binary data?"
    error = refusal(decode_line, b'{"t": \xfe}\n', "events.jsonl", 7, EVENTS)
    assert (error.line, error.column) == (7, 7)
    assert error.message == "the line is not valid UTF-8 (byte 0xfe)"


def test_lines_piped_into_the_shell_leave_nul_bytes_and_byte_order_marks_to_the_parser():
    assert decode_line(b"\xef\xbb\xbfA\0 enters.\n", "<stdin>", 1, SHELL_INPUT) == "\ufeffA\0 enters."
    error = refusal(decode_line, b"A \xff\n", "<stdin>", 3, SHELL_INPUT)
    assert error.render() == (
        "<stdin>:3:3: error: the line is not valid UTF-8 (byte 0xff)\n  hint: send the story as UTF-8 text"
    )


def test_a_stream_file_that_cannot_be_opened(tmp_path):
    missing = refusal(open_binary, str(tmp_path / "none.jsonl"), EVENTS)
    assert missing.hint == "check the path; '-' reads the stream from standard input"
    directory = refusal(open_binary, str(tmp_path), EVENTS)
    assert (directory.message, directory.hint) == (f"'{tmp_path}' is a directory", "give one .jsonl file")


def test_lines_end_at_a_line_feed_only():
    text = "A enters.\u2028B\fC\x1cD\u0085.\r\nWhere is A?\n\nB enters."
    assert decode_lines(text.encode(), "s.tom") == [
        "A enters.\u2028B\fC\x1cD\u0085.",
        "Where is A?",
        "",
        "B enters.",
    ]
    assert split_lines("") == [] and split_lines("\n") == [""] and split_lines("a\r\rb\n") == ["a\r\rb"]


def test_a_line_past_the_limit_is_refused_where_it_passes_it(tmp_path, monkeypatch):
    story = tmp_path / "long.tom"
    story.write_bytes(b"A enters.\n" + b"x" * 70_000 + b"\n")
    error = refusal(read_lines, str(story))
    assert (error.line, error.column, error.message) == (2, 65_537, "the line is longer than 65536 bytes")
    assert error.text is None and error.hint == "to read longer lines, set TOM_MAX_LINE_BYTES to more bytes"
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "100000")
    assert len(read_lines(str(story))) == 2


def test_an_input_past_the_limit_is_refused_without_reading_it_all(monkeypatch):
    class Endless(io.RawIOBase):
        """`/dev/zero`: as many bytes as asked for, for ever."""

        asked = 0

        def readinto(self, buffer) -> int:
            self.asked += len(buffer)
            buffer[:] = b"\n" * len(buffer)
            return len(buffer)

    endless = Endless()
    monkeypatch.setattr(sys, "stdin", types.SimpleNamespace(buffer=endless))
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", "1000")
    error = refusal(story_lines, "-")
    assert error.message == "the input is larger than 1000 bytes" and "TOM_MAX_INPUT_BYTES" in (
        error.hint or ""
    )
    assert endless.asked <= 1001


@pytest.mark.parametrize("value", ["many", "0", "-5"])
def test_a_limit_that_is_not_a_number_of_bytes_says_so_and_the_default_holds(monkeypatch, capsys, value):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", value)
    assert InputLimits.from_environment() == InputLimits() == InputLimits.from_environment()
    assert capsys.readouterr().err == (
        f"warning: TOM_MAX_LINE_BYTES={value!r} is not a number of bytes; reading with the default, 65536\n"
    )


def test_a_stream_is_read_line_by_line_and_an_overlong_line_is_skipped(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "8")
    stream = io.BytesIO(b"short\r\n" + b"y" * 100_000 + b"\n12345678\r\nlast")
    assert list(bounded_lines(stream)) == [b"short\r\n", OVERLONG, b"12345678\r\n", b"last"]


def test_json_nested_too_deeply_is_bad_json_not_a_recursion_error():
    deep = "[" * 100_000 + "]" * 100_000
    for decode in (json_value, json_prefix):
        with pytest.raises(json.JSONDecodeError, match="nested too deeply"):
            decode(deep)
    assert json_value(' {"a": [1]} ') == {"a": [1]} and json_prefix('{"a": 1} {') == ({"a": 1}, 8)
