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
import re
import sys
from collections.abc import Iterator
from dataclasses import dataclass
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
DOCUMENT = SourceKind(
    encoding_hint="save the file as UTF-8 text",
    binary_hint="is this a binary file? benchmark files are UTF-8 text",
    noun="file",
    directory_hint="give a file",
)
# Lines piped into `tom shell`: only their encoding is checked here (the parser reports a NUL
# byte or a byte-order mark as an unexpected character).
SHELL_INPUT = SourceKind(encoding_hint="send the story as UTF-8 text", binary_hint=None, strip_bom=False)


LINE_ENV = "TOM_MAX_LINE_BYTES"
INPUT_ENV = "TOM_MAX_INPUT_BYTES"


LIMIT_RANGE = (1, 1 << 30)  # what either setting may be: a byte to a gibibyte


@dataclass(frozen=True)
class InputLimits:
    """How much is read before input is refused: a line is meant for a person or a tracker to
    write, not to be a megabyte (the parser's cost grows with it); a whole story is read into
    memory, so its size is bounded too.  A stream read line by line has no size bound."""

    line_bytes: int = 1 << 16
    input_bytes: int = 1 << 26

    @classmethod
    def from_environment(cls) -> InputLimits:
        """The defaults, raised (or lowered) by `TOM_MAX_LINE_BYTES` and `TOM_MAX_INPUT_BYTES`;
        a setting that is not a number of bytes in `LIMIT_RANGE` is a `SettingError`."""
        default = cls()
        return cls(
            _bytes_setting(LINE_ENV, default.line_bytes), _bytes_setting(INPUT_ENV, default.input_bytes)
        )


class SettingError(Exception):
    """How `tom` was started (an environment variable, a closed standard input) is wrong, not
    the input: not a `TomError`, so no command takes it for one bad line; `tom` exits 2."""

    def __init__(self, message: str, hint: str) -> None:
        super().__init__(message)
        self.message, self.hint = message, hint

    def render(self) -> str:
        return f"error: {self.message}\n  hint: {self.hint}"


_ASCII_DIGITS = re.compile(r"[0-9]+")


def _bytes_setting(name: str, default: int) -> int:
    """A limit from the environment: ASCII digits only (`isdigit` also takes `²`), within
    `LIMIT_RANGE` (a limit of a terabyte is a `MemoryError`, not a limit)."""
    text = os.environ.get(name, "").strip()
    if not text:
        return default
    low, high = LIMIT_RANGE
    if _ASCII_DIGITS.fullmatch(text) and low <= int(text) <= high:
        return int(text)
    raise SettingError(
        f"{name}={text[:40]!r} is not a number of bytes from {low} to {high}",
        hint=f"unset it to read with the default, {default} bytes",
    )


def source_name(path: str) -> str:
    """How errors and answers name a path: standard input is `<stdin>`."""
    return STDIN_NAME if path == STDIN else path


def story_lines(path: str) -> list[str]:
    """A story's lines: `-` is standard input, anything else a file."""
    if path == STDIN:
        return decode_lines(_read_whole(standard_input(), STDIN_NAME), STDIN_NAME)
    return read_lines(path)


def standard_input() -> BinaryIO:
    """Standard input's bytes; started with `<&-` there are none, which is a usage error."""
    if sys.stdin is None:
        raise SettingError("standard input is closed", hint="give a file, or pipe the input in")
    return sys.stdin.buffer


def read_lines(path: str) -> list[str]:
    """A story file's lines, refusing a missing file, a directory, NUL bytes, non-UTF-8 and
    lines or files past the `InputLimits`, with a position."""
    return decode_lines(_file_bytes(path, STORY), path)


def read_text(path: str) -> str:
    """A whole document (a JSON file, a CSV table) as text, bounded by the input limit only: a
    document written on one line is not a line, and the reader places its own records."""
    return _decode(_file_bytes(path, DOCUMENT), path, DOCUMENT, "file")


def _file_bytes(path: str, kind: SourceKind) -> bytes:
    try:
        with Path(path).open("rb") as opened:
            return _read_whole(opened, path)
    except OSError as error:
        raise _unreadable(path, error, kind) from None


def _read_whole(stream: BinaryIO, source: str) -> bytes:
    """All of a story, or a `TomError` as soon as it passes the size limit (`/dev/zero` never ends);
    read a mebibyte at a time, so that memory grows with the input, not with the limit."""
    limit = InputLimits.from_environment().input_bytes
    chunks: list[bytes] = []
    size = 0
    while size <= limit and (chunk := stream.read(min(READ_CHUNK, limit + 1 - size))):
        chunks.append(chunk)
        size += len(chunk)
    if size > limit:
        raise TomError(
            f"the input is larger than {limit} bytes",
            source=source,
            hint=f"is this a story? to read bigger ones, set {INPUT_ENV} to more bytes",
        )
    return b"".join(chunks)


READ_CHUNK = 1 << 20


def files_under(folder: str, suffix: str) -> tuple[list[str], list[str]]:
    """Every regular file named `*suffix` under a folder, in sorted order, and what was skipped,
    said for a person: a FIFO or device so named (reading it would wait for ever), a subfolder
    that cannot be read."""
    found: list[Path] = []
    skipped: list[str] = []

    def unreadable(error: OSError) -> None:
        skipped.append(f"cannot read the folder '{error.filename}' ({error.strerror}): skipped")

    for root, _, names in os.walk(folder, onerror=unreadable):
        for path in (Path(root, name) for name in names if name.endswith(suffix)):
            if path.is_file():
                found.append(path)
            else:
                skipped.append(f"'{path}' is not a regular file (a pipe or a device): skipped")
    return [str(path) for path in sorted(found)], sorted(skipped)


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


@dataclass(frozen=True)
class Overlong:
    """Where a line past the `InputLimits` was: its bytes are skipped, not held.  `endless`: no line
    break came within the input limit either (`/dev/zero`), so reading stopped there."""

    endless: bool = False


OVERLONG = Overlong()
ENDLESS = Overlong(endless=True)


def bounded_lines(stream: BinaryIO) -> Iterator[bytes | Overlong]:
    """Each line of a binary stream, with its line break, as it arrives; `OVERLONG` for a line
    longer than the `InputLimits` (its rest skipped to the next line break), and `ENDLESS`, the
    last, for one whose line break does not come within the input limit."""
    limits = InputLimits.from_environment()
    while line := stream.readline(limits.line_bytes + 2):  # the limit, and "\r\n"
        if not too_long(line, limits.line_bytes):
            yield line
            continue
        skipped = len(line)
        while line and not line.endswith(b"\n") and skipped <= limits.input_bytes:
            line = stream.readline(READ_CHUNK)
            skipped += len(line)
        if skipped > limits.input_bytes:
            yield ENDLESS
            return
        yield OVERLONG


def too_long(line: bytes, limit: int) -> bool:
    """Is a line (with or without its line break) longer than `limit` bytes?"""
    return len(line.removesuffix(b"\n").removesuffix(b"\r")) > limit


def line_too_long(source: str, line: int, limit: int, overlong: Overlong = OVERLONG) -> TomError:
    """The refusal of a line past `InputLimits.line_bytes`, placed where it passes the limit."""
    endless = " and has no line break: reading stopped" if overlong.endless else ""
    return TomError(
        f"the line is longer than {limit} bytes{endless}",
        column=limit + 1,
        source=source,
        line=line,
        hint=f"to read longer lines, set {LINE_ENV} to more bytes",
    )


def text_too_long(line: str, limit: int) -> bool:
    """Is a line of text longer than `limit` bytes in UTF-8 (encoded only when it may be)?"""
    return len(line) > limit or (len(line) * 4 > limit and len(line.encode("utf-8", "surrogatepass")) > limit)


def json_value(text: str) -> object:
    """`json.loads`, but JSON that cannot be held is a `json.JSONDecodeError` like any other bad
    line, not an exception that ends the stream: nesting too deep to decode, an integer longer than
    Python converts (4,300 digits), a string with a lone surrogate (`"\\ud800"`, not Unicode)."""
    return json_prefix(text, whole=True)[0]


def json_prefix(text: str, *, whole: bool = False) -> tuple[object, int]:
    """The JSON value at the start of `text` and where it ends (`JSONDecoder.raw_decode`; `whole`:
    the value is all of `text`, as `json.loads` reads it), refused as `json_value` says."""
    try:
        value, end = (json.loads(text), len(text)) if whole else _DECODER.raw_decode(text)
    except RecursionError:
        raise json.JSONDecodeError("nested too deeply", text, 0) from None
    except json.JSONDecodeError:
        raise
    except ValueError:  # Python's bound on converting digits to an int
        long_number = LONG_NUMBER.search(text)
        raise json.JSONDecodeError(
            f"a number longer than {sys.get_int_max_str_digits()} digits",
            text,
            long_number.start() if long_number else 0,
        ) from None
    _refuse_lone_surrogates(value, text)
    return value, end


_DECODER = json.JSONDecoder()
LONG_NUMBER = re.compile(rf"\d{{{sys.get_int_max_str_digits() + 1},}}")
SURROGATE_ESCAPE = re.compile(r"\\u[dD][89a-fA-F][0-9a-fA-F]{2}")
SURROGATE = re.compile("[\ud800-\udfff]")


def _refuse_lone_surrogates(value: object, text: str) -> None:
    """A `json.JSONDecodeError` at the first surrogate escape if a string of `value` holds a lone
    surrogate (one that would fail to be written out as UTF-8)."""
    if SURROGATE_ESCAPE.search(text) and holds_lone_surrogate(value):  # only an escape makes one
        found = SURROGATE_ESCAPE.search(text)
        where = found.start() if found else 0
        escape = text[where : where + 6]
        raise json.JSONDecodeError(f"not valid Unicode: a lone surrogate {escape}", text, where)


def holds_lone_surrogate(value: object) -> bool:
    """Does a string in `value` (lists, dicts, tuples and sets of them) hold a lone surrogate, which
    no UTF-8 output can write?  (Python and JSON escapes make them; UTF-8 input cannot.)"""
    pending = [value]
    while pending:
        item = pending.pop()
        if isinstance(item, dict):
            pending.extend(item.keys())
            pending.extend(item.values())
        elif isinstance(item, list | tuple | set | frozenset):
            pending.extend(item)
        elif isinstance(item, str) and SURROGATE.search(item):
            return True
    return False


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
