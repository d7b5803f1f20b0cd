"""Reading an event stream: each line of a file or of standard input as it arrives, and the JSON
object on it; a line that cannot be read is an error for that line only, so a live stream goes on.
"""

from __future__ import annotations

import json
import os
import select
from collections.abc import Iterator

from tomcli.errors import TomError
from tomcli.perception.events import EXAMPLE
from tomcli.sources import (
    ENDLESS,
    EVENTS,
    OVERLONG,
    InputLimits,
    Overlong,
    bounded_lines,
    decode_line,
    json_value,
    line_too_long,
    open_binary,
    standard_input,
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
        stdin = standard_input()
        raws = _live(stdin.fileno(), idle) if idle else bounded_lines(stdin)
    number, previous = 0, None
    try:
        for raw in raws:
            if raw is None:
                yield number, None
                continue
            number += 0 if raw is ENDLESS and previous is OVERLONG else 1  # (a live line said twice)
            previous = raw
            if isinstance(raw, Overlong):
                yield number, line_too_long(source, number, InputLimits.from_environment().line_bytes, raw)
            else:
                yield number, _decode(raw, source, number)
    finally:
        if opened is not None:
            opened.close()


def _live(fd: int, idle: float) -> Iterator[bytes | Overlong | None]:
    """Lines from a file descriptor as they come (`OVERLONG` for one past the limit, whose bytes
    are dropped as they come, then `ENDLESS` if no line break comes within the input limit),
    and `None` for each `idle` seconds of silence."""
    limits = InputLimits.from_environment()
    limit = limits.line_bytes
    pending, skipping, skipped = b"", False, 0  # skipped: bytes of a skipped line so far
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
                skipped = 0
            skipped += len(pending)
            pending, skipping = b"", True
            if skipped > limits.input_bytes:  # no line break is coming (`/dev/zero`)
                yield ENDLESS
                return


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
            f"not JSON: {error.msg[:1].lower()}{error.msg[1:]}",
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
