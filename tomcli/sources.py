"""Reading input text: a story file, standard input, or a stream's lines, as checked UTF-8.

Every front end reads through here, so a missing file, a directory, a NUL byte, bytes
that are not UTF-8, a line or an input too long to be meant are refused the same way: a
`TomError` at FILE:LINE:COL with a hint that suits what was being read (a story, an event
stream, lines piped into the shell).  Lines end at `\n` (or `\r\n`) only: a form feed or
U+2028 inside a line is part of it, as JSON Lines and the parser's columns expect.
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import BinaryIO

from tomcli.errors import TomError

STDIN = "-"  # the path that means standard input
STDIN_NAME = "<stdin>"  # how errors name it


@dataclass(frozen=True)
class SourceKind:
    """What a source holds, and the hints its errors give for putting it right."""

    encoding_hint: str  # for bytes that are not UTF-8
    binary_hint: str | None  # for a NUL byte; None lets NUL bytes through to the parser
    strip_bom: bool = True
    noun: str = "story"  # what '-' reads from standard input
    directory_hint: str | None = None
    suffix: str | None = None  # a directory without files of this suffix says so


STORY = SourceKind(
    encoding_hint="save the story as UTF-8 text",
    binary_hint="is this a binary file? stories are plain UTF-8 text",
    directory_hint="'tom check DIR' checks every .tom file under a directory; give 'tom run' files",
    suffix=".tom",
)
EVENTS = SourceKind(
    encoding_hint="events are UTF-8 JSON, one object per line",
    binary_hint="is the tracker writing binary data?",
    noun="stream",
    directory_hint="give one .jsonl file",
)
# Lines piped into `tom shell`: only their encoding is checked here (the parser reports a NUL
# byte or a byte-order mark as an unexpected character).
SHELL_INPUT = SourceKind(encoding_hint="send the story as UTF-8 text", binary_hint=None, strip_bom=False)


LINE_ENV = "TOM_MAX_LINE_BYTES"
INPUT_ENV = "TOM_MAX_INPUT_BYTES"


@dataclass(frozen=True)
class InputLimits:
    """How much is read before input is refused: a line is meant for a person or a tracker to
    write, not to be a megabyte (the parser's cost grows with it); a whole story is read into
    memory, so its size is bounded too.  A stream read line by line has no size bound."""

    line_bytes: int = 1 << 16
    input_bytes: int = 1 << 26

    @classmethod
    def from_environment(cls) -> InputLimits:
        """The defaults, raised (or lowered) by `TOM_MAX_LINE_BYTES` and `TOM_MAX_INPUT_BYTES`."""
        default = cls()
        return cls(
            _bytes_setting(LINE_ENV, default.line_bytes), _bytes_setting(INPUT_ENV, default.input_bytes)
        )


def _bytes_setting(name: str, default: int) -> int:
    """A limit from the environment; one that is not a number of bytes is said (once) and the
    default used, so that a typo in a setting never stops a reader half-way through a stream."""
    text = os.environ.get(name, "").strip()
    if not text:
        return default
    if not text.isdigit() or int(text) == 0:
        _warn_once(f"{name}={text!r} is not a number of bytes; reading with the default, {default}")
        return default
    return int(text)


@cache
def _warn_once(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr, flush=True)


def source_name(path: str) -> str:
    """How errors and answers name a path: standard input is `<stdin>`."""
    return STDIN_NAME if path == STDIN else path


def story_lines(path: str) -> list[str]:
    """A story's lines: `-` is standard input, anything else a file."""
    if path == STDIN:
        return decode_lines(_read_whole(sys.stdin.buffer, STDIN_NAME), STDIN_NAME)
    return read_lines(path)


def read_lines(path: str) -> list[str]:
    """A story file's lines, refusing a missing file, a directory, NUL bytes, non-UTF-8 and
    lines or files past the `InputLimits`, with a position."""
    try:
        with Path(path).open("rb") as opened:
            data = _read_whole(opened, path)
    except OSError as error:
        raise _unreadable(path, error, STORY) from None
    return decode_lines(data, path)


def _read_whole(stream: BinaryIO, source: str) -> bytes:
    """All of a story, or a `TomError` as soon as it passes the size limit (`/dev/zero` never ends)."""
    limit = InputLimits.from_environment().input_bytes
    data = stream.read(limit + 1)
    if len(data) > limit:
        raise TomError(
            f"the input is larger than {limit} bytes",
            source=source,
            hint=f"is this a story? to read bigger ones, set {INPUT_ENV} to more bytes",
        )
    return data


def open_binary(path: str, kind: SourceKind) -> BinaryIO:
    """A file opened to be read line by line as it grows (an event stream)."""
    try:
        return Path(path).open("rb")
    except OSError as error:
        raise _unreadable(path, error, kind) from None


def decode_lines(data: bytes, source: str) -> list[str]:
    """A whole story's bytes as lines of text (a leading byte-order mark dropped)."""
    limit = InputLimits.from_environment().line_bytes
    raws = data.split(b"\n")
    if max(map(len, raws)) > limit:  # only then can a line be too long (one pass in C, not a call a line)
        for number, raw in enumerate(raws, start=1):
            if too_long(raw, limit):
                raise line_too_long(source, number, limit)
    return split_lines(_decode(data, source, STORY, "file"))


def split_lines(text: str) -> list[str]:
    """Lines ended by `\n` or `\r\n` only (unlike `str.splitlines`, which also ends them at a form
    feed, U+2028 and others: characters that belong to the line)."""
    lines = text.split("\n")
    if lines[-1] == "":
        lines.pop()
    return [line.removesuffix("\r") for line in lines] if "\r" in text else lines


def decode_line(raw: bytes, source: str, line: int, kind: SourceKind) -> str:
    """One line of a stream as text, without its line break; the error is placed on that line."""
    return _decode(raw, source, kind, "line", line).removesuffix("\n").removesuffix("\r")


class Overlong:
    """Where a line past the `InputLimits` was: its bytes are skipped, not held."""


OVERLONG = Overlong()


def bounded_lines(stream: BinaryIO) -> Iterator[bytes | Overlong]:
    """Each line of a binary stream, with its line break, as it arrives; `OVERLONG` for a line
    longer than the `InputLimits`."""
    limit = InputLimits.from_environment().line_bytes
    while line := stream.readline(limit + 2):  # the limit, and "\r\n"
        if not too_long(line, limit):
            yield line
            continue
        while line and not line.endswith(b"\n"):
            line = stream.readline(1 << 16)
        yield OVERLONG


def too_long(line: bytes, limit: int) -> bool:
    """Is a line (with or without its line break) longer than `limit` bytes?"""
    return len(line.removesuffix(b"\n").removesuffix(b"\r")) > limit


def line_too_long(source: str, line: int, limit: int) -> TomError:
    """The refusal of a line past `InputLimits.line_bytes`, placed where it passes the limit."""
    return TomError(
        f"the line is longer than {limit} bytes",
        column=limit + 1,
        source=source,
        line=line,
        hint=f"to read longer lines, set {LINE_ENV} to more bytes",
    )


def json_value(text: str) -> object:
    """`json.loads`, but JSON nested too deeply to decode is a `json.JSONDecodeError` like any
    other bad line (not a RecursionError that ends the stream)."""
    try:
        return json.loads(text)
    except RecursionError:
        raise json.JSONDecodeError("nested too deeply", text, 0) from None


def json_prefix(text: str) -> tuple[object, int]:
    """The JSON value at the start of `text` and where it ends (`JSONDecoder.raw_decode`), too
    deep nesting being a `json.JSONDecodeError`."""
    try:
        return _DECODER.raw_decode(text)
    except RecursionError:
        raise json.JSONDecodeError("nested too deeply", text, 0) from None


_DECODER = json.JSONDecoder()


def _decode(data: bytes, source: str, kind: SourceKind, unit: str, line: int = 1) -> str:
    """`data` (a whole `unit`, starting at `line`) as text, or a `TomError` at its first bad byte."""
    nul = data.find(b"\0") if kind.binary_hint is not None else -1
    if nul >= 0:
        raise _at_byte(data, nul, f"the {unit} contains a NUL byte", source, line, kind.binary_hint)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        message = f"the {unit} is not valid UTF-8 (byte 0x{data[error.start]:02x})"
        raise _at_byte(data, error.start, message, source, line, kind.encoding_hint) from None
    return text.removeprefix("\ufeff") if kind.strip_bom else text


def _unreadable(path: str, error: OSError, kind: SourceKind) -> TomError:
    """Why a file cannot be read, said for a person: missing, a directory, or the system's reason."""
    if isinstance(error, FileNotFoundError):
        return TomError(
            f"cannot open '{path}': no such file",
            source=path,
            hint=f"check the path; '-' reads the {kind.noun} from standard input",
        )
    if isinstance(error, IsADirectoryError):
        empty = kind.suffix is not None and not any(Path(path).rglob(f"*{kind.suffix}"))
        detail = f" with no {kind.suffix} files under it" if empty else ""
        return TomError(f"'{path}' is a directory{detail}", source=path, hint=kind.directory_hint)
    return TomError(f"cannot read '{path}': {error.strerror}", source=path)


def _at_byte(data: bytes, offset: int, message: str, source: str, line: int, hint: str | None) -> TomError:
    before = data[:offset]
    column = len(before) - (before.rfind(b"\n") + 1) + 1
    return TomError(message, column=column, source=source, line=line + before.count(b"\n"), hint=hint)
