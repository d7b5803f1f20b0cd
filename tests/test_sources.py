"""Reading input text: each refusal is a `TomError` at FILE:LINE:COL with a hint for what was read."""

from __future__ import annotations

import io
import sys
import types

import pytest

from tomcli.errors import TomError
from tomcli.sources import (
    EVENTS,
    SHELL_INPUT,
    decode_line,
    decode_lines,
    open_binary,
    read_lines,
    source_name,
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
