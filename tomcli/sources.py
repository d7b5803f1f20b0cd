"""Reading input text: a story file, standard input, or a stream's lines, as checked UTF-8.

Every front end reads through here, so a missing file, a directory, a NUL byte or bytes
that are not UTF-8 are refused the same way: a `TomError` at FILE:LINE:COL with a hint
that suits what was being read (a story, an event stream, lines piped into the shell).
"""

from __future__ import annotations

import sys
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
# Lines piped into `tom shell`: only their encoding is checked here (the parser reports a NUL
# byte or a byte-order mark as an unexpected character).
SHELL_INPUT = SourceKind(encoding_hint="send the story as UTF-8 text", binary_hint=None, strip_bom=False)


def source_name(path: str) -> str:
    """How errors and answers name a path: standard input is `<stdin>`."""
    return STDIN_NAME if path == STDIN else path


def story_lines(path: str) -> list[str]:
    """A story's lines: `-` is standard input, anything else a file."""
    if path == STDIN:
        return decode_lines(sys.stdin.buffer.read(), STDIN_NAME)
    return read_lines(path)


def read_lines(path: str) -> list[str]:
    """A story file's lines, refusing a missing file, a directory, NUL bytes and non-UTF-8 with a position."""
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise _unreadable(path, error, STORY) from None
    return decode_lines(data, path)


def open_binary(path: str, kind: SourceKind) -> BinaryIO:
    """A file opened to be read line by line as it grows (an event stream)."""
    try:
        return Path(path).open("rb")
    except OSError as error:
        raise _unreadable(path, error, kind) from None


def decode_lines(data: bytes, source: str) -> list[str]:
    """A whole story's bytes as lines of text (a leading byte-order mark dropped)."""
    return _decode(data, source, STORY, "file").splitlines()


def decode_line(raw: bytes, source: str, line: int, kind: SourceKind) -> str:
    """One line of a stream as text, without its line break; the error is placed on that line."""
    return _decode(raw, source, kind, "line", line).rstrip("\r\n")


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
