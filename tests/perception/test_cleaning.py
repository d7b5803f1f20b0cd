"""The cleaner's repairs of tracker noise: repeats, order, flicker, broken time stamps, bounded memory."""

from __future__ import annotations

from tests.perception.test_events import refusal
from tomcli.perception.cleaning import MAX_HELD, MAX_REMEMBERED, EventCleaner
from tomcli.perception.events import Event

TYPICAL = {
    "appear": {"entity": "sally"},
    "disappear": {"entity": "sally"},
    "pickup": {"agent": "sally", "object": "cube"},
    "put": {"agent": "sally", "object": "cube", "container": "box"},
}


def event(t: float, kind: str = "appear", **data: str) -> Event:
    return Event(t, kind, data or TYPICAL[kind], "s", int(t * 10))


class Stream:
    """A cleaner fed by hand, collecting what it releases and what it warns about."""

    def __init__(self, window: float = 0.3, debounce: float = 0.5) -> None:
        self.warnings: list[str] = []
        self.cleaner = EventCleaner(lambda n: self.warnings.append(n.message), window, debounce)
        self.out: list[Event] = []

    def push(self, *events: Event) -> Stream:
        for e in events:
            self.out += self.cleaner.push(e)
        return self

    def finish(self) -> list[tuple[float, str]]:
        self.out += self.cleaner.finish()
        return [(e.t, e.kind) for e in self.out]


def test_events_wait_for_the_window_then_come_in_time_order():
    stream = Stream().push(event(1.0), event(1.2, "pickup"))
    assert stream.out == []
    stream.push(event(1.35, "put"))
    assert [e.t for e in stream.out] == [1.0]
    assert stream.finish() == [(1.0, "appear"), (1.2, "pickup"), (1.35, "put")]
    assert stream.warnings == []


def test_a_repeated_event_is_dropped():
    stream = Stream().push(event(1.0), event(1.0), event(1.0, "pickup"))
    assert stream.finish() == [(1.0, "appear"), (1.0, "pickup")]
    assert stream.warnings == ["appear(sally) at t=1.00 was sent twice: the repeat is dropped"]


def test_events_out_of_order_within_the_window_are_put_back():
    stream = Stream().push(event(2.0, "put"), event(1.9, "pickup"))
    assert stream.finish() == [(1.9, "pickup"), (2.0, "put")]
    assert stream.warnings == ["pickup(sally, cube) at t=1.90 came after t=2.00: put back in order"]


def test_an_event_later_than_the_window_is_applied_when_it_comes_and_reported():
    stream = Stream().push(event(1.0), event(2.0, "pickup"), event(0.5, "put"))
    assert stream.finish() == [(1.0, "appear"), (0.5, "put"), (2.0, "pickup")]
    assert stream.warnings[0].startswith(
        "put(sally, cube, box) at t=0.50 came 1.50 s late, after events "
        "up to t=1.00 were handled: applied now, out of order"
    )


def test_flicker_within_the_debounce_is_neither_leaving_nor_entering():
    stream = Stream().push(event(1.0), event(3.0, "disappear"), event(3.3, "appear"), event(4.0, "pickup"))
    assert stream.finish() == [(1.0, "appear"), (4.0, "pickup")]
    assert stream.warnings == [
        "sally disappeared at t=3.00 and appeared again at t=3.30: tracking flicker, not leaving"
    ]


def test_a_longer_absence_is_leaving_and_entering():
    stream = Stream().push(event(3.0, "disappear"), event(3.6, "appear"))
    assert stream.finish() == [(3.0, "disappear"), (3.6, "appear")]
    assert stream.warnings == []


def test_events_after_a_held_disappearance_wait_behind_it():
    stream = Stream().push(event(3.0, "disappear"), event(3.1, "pickup", agent="anne", object="c"))
    stream.push(event(3.45, "put", agent="anne", object="c", container="b"))
    assert stream.out == []  # the pickup is due, but the disappearance before it is not
    stream.out += stream.cleaner.advance(3.5)
    assert [(e.t, e.kind) for e in stream.out] == [(3.0, "disappear"), (3.1, "pickup")]


def test_the_clock_alone_releases_events():
    stream = Stream().push(event(1.0))
    assert stream.cleaner.advance(1.29) == [] and [e.t for e in stream.cleaner.advance(1.3)] == [1.0]


def test_release_by_an_estimated_clock_leaves_the_stamped_time():
    stream = Stream().push(event(1.0))
    assert [e.t for e in stream.cleaner.release(1.5)] == [1.0]
    assert stream.cleaner.now == 1.0


def test_an_absurd_time_stamp_is_refused_and_a_jump_is_dropped():
    assert refusal('{"t": 1e308, "event": "appear", "entity": "a"}').message.startswith(
        "'t' must be a number of seconds (at most 1e+10"
    )
    stream = Stream().push(event(1.0), event(1e9), event(2.0, "pickup"))
    assert stream.finish() == [(1.0, "appear"), (2.0, "pickup")]  # nothing came late
    assert stream.warnings == [
        "appear(sally) at t=1000000000.00 is 1e+09 s after the stream's clock (t=1.00): "
        "taken for a broken time stamp and dropped"
    ]


def test_the_cleaner_holds_and_remembers_a_bounded_number_of_events():
    stream = Stream()
    crowd = [Event(5.0, "appear", {"entity": f"p{i}"}, "s", i) for i in range(MAX_HELD + 10)]
    stream.push(*crowd)
    assert [e.data["entity"] for e in stream.out] == [f"p{i}" for i in range(10)]  # the oldest, early
    assert len(stream.warnings) == 1 and "more than 4096 events" in stream.warnings[0]
    many = [Event(10.0 + i, "appear", {"entity": f"q{i}"}, "s", i) for i in range(3 * MAX_REMEMBERED)]
    stream.push(*many)
    assert len(stream.cleaner._seen) <= MAX_REMEMBERED + 1
    assert stream.finish()[-1] == (10.0 + 3 * MAX_REMEMBERED - 1, "appear")
