"""Event streams: each line checked with a placed error, and the cleaner's repairs of noise."""

from __future__ import annotations

import json
import os
import sys
import types

import pytest

from tomcli.errors import TomError
from tomcli.perception.events import (
    MAX_HELD,
    MAX_REMEMBERED,
    Event,
    EventCleaner,
    Notice,
    event_from,
    json_record,
    stream_lines,
)


def parse(text: str) -> Event:
    return event_from(json_record(text, "s.jsonl", 3), text, "s.jsonl", 3)  # type: ignore[arg-type]


def refusal(text: str) -> TomError:
    with pytest.raises(TomError) as caught:
        parse(text)
    return caught.value


def test_an_event_line_becomes_an_event():
    event = parse(
        '{"t": 2.5, "event": "put", "agent": " sally ", "object": "red cube", "container": "box 1",'
        ' "confidence": 0.9}'
    )
    assert (event.t, event.kind, event.line) == (2.5, "put", 3)
    assert event.data == {"agent": "sally", "object": "red cube", "container": "box 1"}
    assert event.describe() == "put(sally, red cube, box 1) at t=2.50"


def test_questions_declarations_and_kinds():
    assert parse('{"t": 1, "event": "ask", "text": "Where is it?", "expect": ["box 1"]}').data == {
        "text": "Where is it?",
        "expect": ["box 1"],
    }
    declared = parse('{"event": "entities", "agents": ["sally"], "containers": ["box 1"]}')
    assert declared.t == 0.0 and declared.data == {"agents": ["sally"], "containers": ["box 1"]}
    seen = parse('{"t": 1, "event": "appear", "entity": "box 1", "kind": "container"}')
    assert seen.data["kind"] == "container"


def test_fields_are_read_as_text_and_declarations_as_lists_of_names():
    put = parse('{"t": 1, "event": "put", "agent": "sally", "object": "red cube", "container": "box 1"}')
    assert (put["agent"], put["object"], put["container"]) == ("sally", "red cube", "box 1")
    declared = parse('{"event": "entities", "agents": ["sally", "anne"], "containers": ["box 1"]}')
    assert declared.names("agents") == ["sally", "anne"] and declared.names("containers") == ["box 1"]
    assert declared.names("objects") == [] and put.names("agents") == []
    asked = parse('{"t": 1, "event": "ask", "text": "Where is it?", "expect": ["box 1"]}')
    with pytest.raises(TypeError, match="not text"):
        asked["expect"]
    with pytest.raises(KeyError):
        put["entity"]


@pytest.mark.parametrize(
    ("text", "message", "column"),
    [
        ('{"t": 1, "event": "appear", "entity": "sally"', "not JSON", 46),
        ("[1, 2]", "one JSON object", 1),
        ('{"t": 1, "entity": "sally"}', "names no event", 1),
        ('{"t": 1, "event": "appear"}', "needs 'entity'", 10),
        (
            '{"t": 1, "event": "put", "agent": "sally", "object": "cube", "container": ""}',
            "needs 'container'",
            62,
        ),
        ('{"event": "appear", "entity": "sally"}', "no time stamp", 2),
        ('{"t": true, "event": "appear", "entity": "sally"}', "'t' must be a number", 2),
        ('{"t": 1, "event": "appear", "entity": "sally", "kind": "robot"}', "unknown kind", 48),
        ('{"t": 1, "event": "ask", "text": "Where?", "expect": 3}', "'expect' must be", 44),
        ('{"event": "entities"}', "declares nothing", 2),
        ('{"event": "entities", "agents": "sally"}', "must be a list", 23),
    ],
)
def test_bad_lines_are_refused_with_their_column(text, message, column):
    error = refusal(text)
    assert message in error.message
    assert (error.source, error.line, error.column) == ("s.jsonl", 3, column)
    assert "s.jsonl:3:" in error.render() and "^" in error.render()


def test_an_unknown_event_suggests_the_closest():
    error = refusal('{"t": 1, "event": "pickpu", "agent": "sally"}')
    assert error.message == "unknown event 'pickpu'" and error.hint == "did you mean 'pickup'?"
    assert "'appear'" in error.expected


def test_a_warning_renders_like_an_error_but_says_warning():
    rendered = Notice("x", error=refusal('{"t": 1}')).render()
    assert rendered.startswith("s.jsonl:3:1: warning: the line names no event")
    assert "error" not in rendered.split("\n")[0]
    assert Notice("lost", "s.jsonl", 7, "a hint").render() == "s.jsonl:7: warning: lost\n  hint: a hint"


def test_lines_arrive_one_by_one_and_a_bad_byte_spoils_only_its_line(tmp_path):
    path = tmp_path / "s.jsonl"
    path.write_bytes(b'{"a": 1}\n\xff\xfe\n{"b": \x00}\n\n{"c": 3}\r\n')
    lines = list(stream_lines(str(path)))
    assert [n for n, _ in lines] == [1, 2, 3, 4, 5]
    assert lines[0][1] == '{"a": 1}' and lines[4][1] == '{"c": 3}' and lines[3][1] == ""
    assert isinstance(lines[1][1], TomError) and "UTF-8" in lines[1][1].message
    assert isinstance(lines[2][1], TomError) and lines[2][1].column == 7
    assert json_record("   ", "s", 1) is None


def test_a_missing_file_is_an_error():
    with pytest.raises(TomError, match="no such file"):
        list(stream_lines("/nonexistent/stream.jsonl"))


# ---------------------------------------------------------------- the cleaner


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


def test_a_quiet_live_stream_says_so_and_goes_on(monkeypatch):
    read, write = os.pipe()
    pipe = types.SimpleNamespace(fileno=lambda: read)
    monkeypatch.setattr(sys, "stdin", types.SimpleNamespace(buffer=pipe))
    lines = stream_lines("-", idle=0.05)
    os.write(write, b'{"a": 1}\n{"b"')
    assert next(lines) == (1, '{"a": 1}')
    assert next(lines) == (1, None)  # half a line, then silence
    os.write(write, b": 2}\n")
    assert next(lines) == (2, '{"b": 2}')
    os.close(write)
    assert list(lines) == []
    os.close(read)


def test_release_by_an_estimated_clock_leaves_the_stamped_time():
    stream = Stream().push(event(1.0))
    assert [e.t for e in stream.cleaner.release(1.5)] == [1.0]
    assert stream.cleaner.now == 1.0


# ---------------------------------------------------------------- hostile input, bounded memory


def test_json_nested_too_deeply_is_one_bad_line():
    error = refusal("[" * 100_000 + "]" * 100_000)
    assert error.message == "not JSON: nested too deeply" and error.line == 3


def test_a_raw_line_separator_inside_a_json_string_is_part_of_the_line(tmp_path):
    path = tmp_path / "s.jsonl"
    line = '{"t": 1, "event": "ask", "text": "Where\u2028is\u0085it?"}'
    path.write_text(line + '\n{"t": 2}\n', encoding="utf-8")
    lines = list(stream_lines(str(path)))
    assert [n for n, _ in lines] == [1, 2]
    assert parse(str(lines[0][1])).data["text"] == "Where\u2028is\u0085it?"


def test_a_line_past_the_limit_is_an_error_for_that_line_only(tmp_path, monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "64")
    path = tmp_path / "s.jsonl"
    path.write_bytes(b'{"a": 1}\n' + b"x" * 100_000 + b'\n{"b": 2}\n')
    lines = list(stream_lines(str(path)))
    assert [n for n, _ in lines] == [1, 2, 3] and lines[2][1] == '{"b": 2}'
    assert isinstance(lines[1][1], TomError) and lines[1][1].message == "the line is longer than 64 bytes"
    assert "TOM_MAX_LINE_BYTES" in (lines[1][1].hint or "")


def test_a_live_line_past_the_limit_is_dropped_as_it_comes(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "64")
    read, write = os.pipe()
    monkeypatch.setattr(
        sys, "stdin", types.SimpleNamespace(buffer=types.SimpleNamespace(fileno=lambda: read))
    )
    lines = stream_lines("-", idle=0.05)
    os.write(write, b"y" * 50)
    assert next(lines) == (0, None)
    os.write(write, b"y" * 50)  # past the limit, and still no line break: not held
    overlong = next(lines)
    assert overlong[0] == 1 and isinstance(overlong[1], TomError)
    os.write(write, b"y" * 1000 + b'\n{"a": 1}\n')
    assert next(lines) == (2, '{"a": 1}')
    os.close(write)
    assert list(lines) == []
    os.close(read)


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


def test_an_event_reads_back_from_its_json():
    line = '{"t": 2.5, "event": "appear", "entity": "red cube", "kind": "object", "expect": ["x"]}'
    event = parse(line)
    assert parse(json.dumps(event.to_json())) == event
