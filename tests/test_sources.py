"""Reading input text: each refusal is a `TomError` at FILE:LINE:COL with a hint for what was read."""

from __future__ import annotations

import io
import json
import sys
import types

import pytest

from tomcli.errors import TomError
from tomcli.sources import (
    ENDLESS,
    EVENTS,
    OVERLONG,
    SHELL_INPUT,
    InputLimits,
    SettingError,
    bounded_lines,
    decode_line,
    decode_lines,
    holds_lone_surrogate,
    json_prefix,
    json_value,
    line_too_long,
    open_binary,
    read_lines,
    read_text,
    source_name,
    split_lines,
    standard_input,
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


BAD_LIMITS = [
    "many",
    "0",
    "-5",
    "²",
    "1e6",
    "99999999999999999999999",
    "1099511627776",
    "9223372036854775806",
]


@pytest.mark.parametrize("name", ["TOM_MAX_LINE_BYTES", "TOM_MAX_INPUT_BYTES"])
@pytest.mark.parametrize("value", BAD_LIMITS)
def test_a_limit_that_is_not_a_number_of_bytes_in_range_is_a_setting_error(monkeypatch, name, value):
    monkeypatch.setenv(name, value)
    with pytest.raises(SettingError) as refused:
        InputLimits.from_environment()
    assert refused.value.message == f"{name}={value!r} is not a number of bytes from 1 to 1073741824"
    assert refused.value.render().startswith("error: ") and "default" in refused.value.hint


def test_a_limit_in_range_is_taken_and_an_empty_one_is_the_default(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", " 1073741824 ")
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", "")
    assert InputLimits.from_environment() == InputLimits(line_bytes=1 << 30)


def test_a_story_is_read_in_chunks_so_a_large_limit_allocates_nothing_up_front(monkeypatch):
    asked: list[int] = []

    class Empty(io.RawIOBase):
        def readinto(self, buffer) -> int:
            asked.append(len(buffer))
            return 0

    monkeypatch.setattr(sys, "stdin", types.SimpleNamespace(buffer=Empty()))
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", str(1 << 30))
    assert story_lines("-") == [] and max(asked) <= 1 << 20


def test_a_closed_standard_input_is_a_setting_error(monkeypatch):
    monkeypatch.setattr(sys, "stdin", None)
    for read in (standard_input, lambda: story_lines("-")):
        with pytest.raises(SettingError, match="standard input is closed"):
            read()


def test_a_stream_is_read_line_by_line_and_an_overlong_line_is_skipped(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "8")
    stream = io.BytesIO(b"short\r\n" + b"y" * 100_000 + b"\n12345678\r\nlast")
    assert list(bounded_lines(stream)) == [b"short\r\n", OVERLONG, b"12345678\r\n", b"last"]


def test_a_line_that_never_ends_stops_the_stream_past_the_input_limit(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "8")
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", "1000")
    zeros = io.BufferedReader(Zeros())
    assert list(bounded_lines(zeros)) == [ENDLESS]
    error = line_too_long("<stdin>", 1, 8, ENDLESS)
    assert error.message == "the line is longer than 8 bytes and has no line break: reading stopped"


class Zeros(io.RawIOBase):
    """`/dev/zero`: as many NUL bytes as asked for, for ever."""

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:
        buffer[:] = bytes(len(buffer))
        return len(buffer)


def test_json_nested_too_deeply_is_bad_json_not_a_recursion_error():
    deep = "[" * 100_000 + "]" * 100_000
    for decode in (json_value, json_prefix):
        with pytest.raises(json.JSONDecodeError, match="nested too deeply"):
            decode(deep)
    assert json_value(' {"a": [1]} ') == {"a": [1]} and json_prefix('{"a": 1} {') == ({"a": 1}, 8)


def test_an_integer_past_pythons_digit_limit_is_bad_json_with_its_column():
    for decode in (json_value, json_prefix):
        with pytest.raises(json.JSONDecodeError) as refused:
            decode('{"n": ' + "7" * 5000 + "}")
        assert (refused.value.msg, refused.value.colno) == ("a number longer than 4300 digits", 7)


@pytest.mark.parametrize("text", ['"\\ud800"', '{"a": ["x\\udc00"]}', '{"\\udbff": 1}'])
def test_a_lone_surrogate_is_not_valid_unicode(text):
    for decode in (json_value, json_prefix):
        with pytest.raises(json.JSONDecodeError, match="not valid Unicode: a lone surrogate"):
            decode(text)


def test_a_surrogate_pair_and_an_escaped_backslash_are_valid():
    assert json_value('["\\ud83d\\ude00", "\\\\ud800"]') == ["\U0001f600", "\\ud800"]
    assert not holds_lone_surrogate({"a": ("x", {"\U0001f600"})}) and holds_lone_surrogate(["\ud800"])


def test_a_document_is_bounded_by_the_input_limit_not_the_line_limit(tmp_path, monkeypatch):
    document = tmp_path / "hitom.json"
    document.write_text(json.dumps({"data": ["x" * 200_000]}), encoding="utf-8")
    assert json_value(read_text(str(document))) == {"data": ["x" * 200_000]}
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", "1000")
    assert refusal(read_text, str(document)).message == "the input is larger than 1000 bytes"
