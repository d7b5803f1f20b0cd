"""Cleaning an event stream of tracker noise.

A real tracker repeats events, delivers them out of order and loses sight of people for
a moment.  `EventCleaner` holds every event back for a short window, so that these can be
put right before the story hears of them, and says what it did each time.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections import deque

from tomcli.perception.events import MAX_JUMP, Event, Notice, Warn, jumps
from tomcli.story.names import name_key

MAX_HELD = 4096  # events waiting in the reordering window at once
MAX_REMEMBERED = 4096  # recent events a repeat is recognised among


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
