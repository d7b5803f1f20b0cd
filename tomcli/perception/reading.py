"""Reading an event stream: each line of a file or of standard input as it arrives, and the JSON
object on it; a line that cannot be read is an error for that line only, so a live stream goes on.
"""

from __future__ import annotations

import json
import os
import select
import sys
from collections.abc import Iterator

from tomcli.errors import TomError
from tomcli.perception.events import EXAMPLE
from tomcli.sources import (
    EVENTS,
    OVERLONG,
    InputLimits,
    Overlong,
    bounded_lines,
    decode_line,
    json_value,
    line_too_long,
    open_binary,
    too_long,
)


def stream_lines(path: str, idle: float | None = None) -> Iterator[tuple[int, str | TomError | None]]:
    """Each line of a file (`-`: standard input) as it arrives; a line that is not UTF-8
    text, or too long (`sources.InputLimits`), comes as a `TomError` for that line only, so a
    live stream goes on.

    With `idle`, standard input that stays silent that many seconds yields `(n, None)`, so
    that events held back for reordering still come out while a live tracker is quiet.
    """
    source = "<stdin>" if path == "-" else path
    opened = None if path == "-" else open_binary(path, EVENTS)
    raws: Iterator[bytes | Overlong | None]
    if opened is not None:
        raws = bounded_lines(opened)
    else:
        raws = _live(sys.stdin.buffer.fileno(), idle) if idle else bounded_lines(sys.stdin.buffer)
    number = 0
    try:
        for raw in raws:
            if raw is None:
                yield number, None
                continue
            number += 1
            if isinstance(raw, Overlong):
                yield number, line_too_long(source, number, InputLimits.from_environment().line_bytes)
            else:
                yield number, _decode(raw, source, number)
    finally:
        if opened is not None:
            opened.close()


def _live(fd: int, idle: float) -> Iterator[bytes | Overlong | None]:
    """Lines from a file descriptor as they come (`OVERLONG` for one past the limit, whose bytes
    are dropped as they come), and `None` for each `idle` seconds of silence."""
    limit = InputLimits.from_environment().line_bytes
    pending, skipping = b"", False
    while True:
        ready, _, _ = select.select([fd], [], [], idle)
        if not ready:
            yield None
            continue
        chunk = os.read(fd, 1 << 16)
        if not chunk:
            if pending and not skipping:
                yield OVERLONG if too_long(pending, limit) else pending
            return
        *lines, pending = (pending + chunk).split(b"\n")
        for line in lines:
            if skipping:  # the end of a line already reported
                skipping = False
                continue
            yield OVERLONG if too_long(line, limit) else line + b"\n"
        if too_long(pending, limit):
            if not skipping:
                yield OVERLONG
            pending, skipping = b"", True


def _decode(raw: bytes, source: str, line: int) -> str | TomError:
    """The line as text, or (for a NUL byte or bad UTF-8) the error, so that the stream goes on."""
    try:
        return decode_line(raw, source, line, EVENTS)
    except TomError as error:
        return error


def json_record(text: str, source: str, line: int) -> dict | None:
    """The JSON object on a line (None for a blank line), or a placed `TomError`."""
    if not text.strip():
        return None
    try:
        record = json_value(text)
    except json.JSONDecodeError as error:
        raise TomError(
            f"not JSON: {error.msg.lower()}",
            column=error.colno,
            source=source,
            line=line,
            text=text,
            expected="one JSON object per line",
            hint=f"for example {EXAMPLE}",
        ) from None
    if not isinstance(record, dict):
        raise TomError(
            "a line must hold one JSON object",
            column=1,
            source=source,
            line=line,
            text=text,
            expected="'{'",
            hint=f"for example {EXAMPLE}",
        )
    return record
