"""Event streams from a tracker: JSON Lines read, checked, and cleaned of tracker noise.

A real tracker repeats events, delivers them out of order and loses sight of people for
a moment.  `EventCleaner` holds every event back for a short window, so that these can be
put right before the story hears of them, and says what it did each time.  Nothing a
tracker sends stops the stream: a bad line is a warning, and the next line is read.
"""

from __future__ import annotations

import heapq
import itertools
import json
import math
import os
import select
import sys
from collections import deque
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import TypeGuard

from tomcli.errors import TomError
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
from tomcli.story.names import NameTable, name_key

FIELDS: dict[str, tuple[str, ...]] = {
    "appear": ("entity",),
    "disappear": ("entity",),
    "pickup": ("agent", "object"),
    "put": ("agent", "object", "container"),
    "reach": ("agent", "container"),
    "ask": ("text",),
    "say": ("speaker", "text"),
    "entities": (),
}
DECLARED = {"agents": "agent", "objects": "object", "containers": "container"}
EXAMPLE = '{"t": 1.2, "event": "appear", "entity": "sally"}'
Value = str | bool | list[str]  # a text field, an `expect` answer, or a declared list of names


@dataclass(frozen=True)
class Event:
    """One event of Section 4 (or a question), as the tracker stamped it."""

    t: float
    kind: str
    data: Mapping[str, Value] = field(default_factory=dict)
    source: str = "<stdin>"
    line: int | None = None

    def __getitem__(self, key: str) -> str:
        """A text field: one `FIELDS` names for the event's kind, or an appearance's `kind`."""
        value = self.data[key]
        if not isinstance(value, str):
            raise TypeError(f"'{key}' of a {self.kind} event is not text")
        return value

    def names(self, key: str) -> list[str]:
        """The names an `entities` line declares under `key` (see `DECLARED`); none if it declares none."""
        value = self.data.get(key, [])
        return value if isinstance(value, list) else []

    @property
    def key(self) -> str:
        """Equal for an event the tracker sent twice."""
        return json.dumps([self.t, self.kind, self.data], sort_keys=True, ensure_ascii=False)

    def to_json(self) -> dict:
        """The event as a line of an events file: `event_from` reads it back as the same event."""
        return {"t": self.t, "event": self.kind, **self.data}

    def describe(self) -> str:
        """`put(sally, red cube, box 1) at t=2.40`."""
        args = ", ".join(str(self.data.get(f, "?")) for f in FIELDS[self.kind] if f != "text")
        if "text" in self.data:
            args = ", ".join(filter(None, [args, json.dumps(self.data["text"], ensure_ascii=False)]))
        return f"{self.kind}({args}) at t={self.t:.2f}"


@dataclass(frozen=True)
class Notice:
    """A warning: what the input got wrong and what was done about it."""

    message: str
    source: str = "<stdin>"
    line: int | None = None
    hint: str | None = None
    error: TomError | None = None

    def render(self) -> str:
        if self.error is not None:
            return self.error.render().replace(": error: ", ": warning: ", 1)
        place = ":".join(str(p) for p in (self.source, self.line) if p is not None)
        return f"{place}: warning: {self.message}" + (f"\n  hint: {self.hint}" if self.hint else "")

    @classmethod
    def about(cls, event: Event, message: str, hint: str | None = None) -> Notice:
        return cls(message, event.source, event.line, hint)


Warn = Callable[[Notice], None]
MAX_HELD = 4096  # events waiting in the reordering window at once
MAX_REMEMBERED = 4096  # recent events a repeat is recognised among
MAX_JUMP = 86400.0  # seconds a time stamp may run ahead of the stream's clock (a day)
MAX_TIME = 1e10  # seconds: epoch time stamps are below it (for three centuries)
WITHIN = f"(at most {MAX_TIME:g} from 0)"


# ---------------------------------------------------------------- reading lines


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


# ---------------------------------------------------------------- checking events


def event_from(record: dict, text: str, source: str = "<stdin>", line: int | None = None) -> Event:
    """Check one record against the event vocabulary; raise a placed `TomError` if it is off."""

    def fail(message: str, key: str | None = None, **extra) -> TomError:
        column = text.find(f'"{key}"') + 1 if key else 0
        return TomError(message, column=column or 1, source=source, line=line, text=text, **extra)

    kind = record.get("event")
    if not isinstance(kind, str):
        raise fail(
            "the line names no event" if kind is None else "'event' must be a string",
            "event",
            expected=_choices(FIELDS),
            hint=f"for example {EXAMPLE}",
        )
    if kind not in FIELDS:
        close = _closest(kind, FIELDS)
        raise fail(
            f"unknown event '{kind}'",
            "event",
            expected=_choices(FIELDS),
            hint=f"did you mean '{close}'?" if close else None,
        )
    t = record.get("t", 0.0 if kind == "entities" else None)
    if not is_time_stamp(t):
        raise fail(
            f"the {kind} event has no time stamp"
            if t is None
            else f"'t' must be a number of seconds {WITHIN}",
            "t" if t is not None else "event",
            expected='"t": seconds',
            hint=f"for example {EXAMPLE}",
        )
    data: dict[str, Value] = {}
    for key in FIELDS[kind]:
        value = record.get(key)
        if not isinstance(value, str) or not value.strip():
            raise fail(
                f"the {kind} event needs '{key}' (a non-empty string)",
                key if key in record else "event",
                expected=", ".join(f'"{k}"' for k in FIELDS[kind]),
            )
        data[key] = value.strip()
    if kind == "entities":
        data.update(_declaration(record, fail))
    if kind in ("appear", "disappear") and "kind" in record:
        if record["kind"] not in DECLARED.values():
            raise fail(
                f"unknown kind {json.dumps(record['kind'])}", "kind", expected=_choices(DECLARED.values())
            )
        data["kind"] = record["kind"]
    if "expect" in record:
        data["expect"] = _expectation(record["expect"], fail)
    return Event(float(t), kind, data, source, line)


def is_seconds_or_metres(value: object) -> TypeGuard[int | float]:
    """A finite JSON number (not `true`, which Python counts as 1)."""
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def is_time_stamp(value: object) -> TypeGuard[int | float]:
    """Seconds, within `MAX_TIME` of 0 (a clock's epoch seconds are; `1e308` is no time)."""
    return is_seconds_or_metres(value) and abs(value) <= MAX_TIME


def jumps(clock: float, t: float) -> bool:
    """Is `t` too far past a stream's `clock` (the latest time stamp seen) to be a real time?"""
    return clock > -math.inf and t > clock + MAX_JUMP


def _declaration(record: dict, fail: Callable[..., TomError]) -> dict[str, list[str]]:
    lists = {key: record[key] for key in DECLARED if key in record}
    if not lists:
        raise fail("the entities line declares nothing", "event", expected=_choices(DECLARED))
    for key, names in lists.items():
        if not isinstance(names, list) or not all(isinstance(n, str) and n.strip() for n in names):
            raise fail(f"'{key}' must be a list of names", key, expected='["sally", "anne"]')
    return {key: [n.strip() for n in names] for key, names in lists.items()}


def _expectation(value: object, fail: Callable[..., TomError]) -> Value:
    """`"box 1"`, `["box 1", "box 2"]`, `true`, `"nowhere"` or, for announcements, a sentence."""
    if isinstance(value, bool | str) or (isinstance(value, list) and all(isinstance(v, str) for v in value)):
        return value
    raise fail(
        "'expect' must be a name, a list of names, or true/false",
        "expect",
        expected='"box 1", ["box 1", "box 2"], true',
    )


def _choices(names) -> str:
    return ", ".join(f"'{n}'" for n in names)


def _closest(word: str, names) -> str | None:
    table = NameTable()
    for name in names:
        table.add(name)
    return table.closest(word)


# ---------------------------------------------------------------- cleaning the stream


class EventCleaner:
    """Puts a noisy stream right: drops repeats, restores time order, ignores flicker.

    Every event waits `window` seconds of stream time (the latest time stamp seen) before it
    is released, so that events arriving a little out of order can be sorted back; a
    `disappear` waits `debounce` seconds, and if the same entity appears again meanwhile,
    neither event happened.  Events wait behind a held `disappear`, so the order is kept.

    Its memory is bounded on an endless stream: at most `MAX_HELD` events wait (beyond, the
    oldest go early), repeats are recognised among the last `MAX_REMEMBERED` events, and a
    time stamp `MAX_JUMP` seconds past the stream's clock is taken for a broken one.
    """

    def __init__(self, warn: Warn, window: float = 0.3, debounce: float = 0.5) -> None:
        self.warn = warn
        self.window = window
        self.debounce = debounce
        self._heap: list[tuple[float, int, Event]] = []
        self._order = itertools.count()
        self._cancelled: set[int] = set()
        self._now = -math.inf
        self._released = -math.inf
        self._seen: set[str] = set()
        self._seen_order: deque[tuple[float, str]] = deque()  # (time stamp, key), oldest first
        self._crowded = False  # more than MAX_HELD events waited: said once until they fit again

    def push(self, event: Event) -> list[Event]:
        """Take one event; return the events now due, in time order."""
        key = event.key
        if key in self._seen:
            self.warn(Notice.about(event, f"{event.describe()} was sent twice: the repeat is dropped"))
            return []
        if jumps(self._now, event.t):
            self.warn(
                Notice.about(
                    event,
                    f"{event.describe()} is {event.t - self._now:.3g} s after the stream's clock "
                    f"(t={self._now:.2f}): taken for a broken time stamp and dropped",
                    hint=f"time stamps may jump ahead by at most {MAX_JUMP:g} s",
                )
            )
            return []
        self._seen.add(key)
        self._seen_order.append((event.t, key))
        due: list[Event] = []
        if event.t < self._released:
            self.warn(
                Notice.about(
                    event,
                    f"{event.describe()} came {self._now - event.t:.2f} s late, after events up to "
                    f"t={self._released:.2f} were handled: applied now, out of order",
                    hint=f"a reordering window above {self._now - event.t:.2f} s (--window) "
                    "would sort it back",
                )
            )
            due.append(event)
        else:
            if event.t < self._now:
                self.warn(
                    Notice.about(event, f"{event.describe()} came after t={self._now:.2f}: put back in order")
                )
            heapq.heappush(self._heap, (event.t, next(self._order), event))
        return due + self._overflow() + self.advance(event.t)

    def advance(self, now: float) -> list[Event]:
        """Stream time has reached `now` (a frame, or an event): release what is due."""
        self._now = max(self._now, now)
        return self.release(self._now)

    @property
    def now(self) -> float:
        """The latest time stamp seen."""
        return self._now

    def release(self, clock: float) -> list[Event]:
        """Release what is due by `clock`; alone, for a quiet live stream whose clock is
        estimated, it leaves the stream time as stamped (late lines are not misjudged)."""
        due: list[Event] = []
        while self._heap:
            t, order, event = self._heap[0]
            if order in self._cancelled:
                heapq.heappop(self._heap)
                self._cancelled.discard(order)
                continue
            hold = self.debounce if event.kind == "disappear" else self.window
            if clock < t + hold:
                break
            heapq.heappop(self._heap)
            self._released = t
            if event.kind == "disappear" and self._came_back(event):
                continue
            due.append(event)
        self._forget(self._now - 4 * max(self.window, self.debounce))
        return due

    def finish(self) -> list[Event]:
        """The stream has ended: everything still held is due."""
        return self.advance(math.inf)

    def _came_back(self, gone: Event) -> bool:
        entity = name_key(gone["entity"])
        returns = [
            (t, order, e)
            for t, order, e in self._heap
            if e.kind == "appear"
            and name_key(e["entity"]) == entity
            and t - gone.t <= self.debounce
            and order not in self._cancelled
        ]
        if not returns:
            return False
        t, order, _ = min(returns)
        self._cancelled.add(order)
        self.warn(
            Notice.about(
                gone,
                f"{gone['entity']} disappeared at t={gone.t:.2f} and appeared again at "
                f"t={t:.2f}: tracking flicker, not leaving",
                hint=f"a gap longer than --debounce {self.debounce:g} s counts as leaving",
            )
        )
        return True

    def _overflow(self) -> list[Event]:
        """Release the oldest events early while more than `MAX_HELD` wait (said once a time)."""
        if len(self._heap) <= MAX_HELD:
            self._crowded = False
            return []
        if not self._crowded:
            self._crowded = True
            _, _, event = self._heap[0]
            self.warn(
                Notice.about(
                    event,
                    f"more than {MAX_HELD} events within the reordering window: the oldest are "
                    "applied early, without waiting for late ones",
                )
            )
        due: list[Event] = []
        while len(self._heap) > MAX_HELD:
            _, order, event = heapq.heappop(self._heap)
            if order in self._cancelled:
                self._cancelled.discard(order)
                continue
            self._released = max(self._released, event.t)
            due.append(event)
        return due

    def _forget(self, before: float) -> None:
        """Forget the events older than `before` (and beyond the last MAX_REMEMBERED): no repeat
        comes that late."""
        order = self._seen_order
        while order and (order[0][0] < before or len(order) > MAX_REMEMBERED):
            self._seen.discard(order.popleft()[1])
