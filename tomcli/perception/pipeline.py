"""One tracked stream, line by line: frames through the triggers, events through the
cleaner, and the cleaned events into the story.  `tom track` and the benchmark share it.

In a frame recording, lines with an `event` field (an `entities` declaration, questions,
utterances) travel among the frames and join the triggers' events in time order.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from tomcli.errors import TomError
from tomcli.perception.bridge import Bridge, Respond
from tomcli.perception.cleaning import EventCleaner
from tomcli.perception.events import Event, Notice, event_from
from tomcli.perception.reading import json_record
from tomcli.perception.triggers import Geometry, Triggers, frame_from
from tomcli.sources import STDIN_NAME
from tomcli.story.session import NO_LIMITS, Limits


def frames_notice(source: str, line: int) -> str:
    """What is said when a stream read as events turns out to hold frames."""
    stream = "-" if source == STDIN_NAME else source
    return (
        f"notice: {source}:{line}: the stream holds frames of 3-D positions: reading it through the "
        f"triggers, as 'tom track {stream} --frames' does"
    )


@dataclass
class Tracker:
    """Everything one stream has told, and how many warnings it needed."""

    source: str
    respond: Respond
    on_warning: Callable[[Notice], None]
    frames: bool = False
    geometry: Geometry = field(default_factory=Geometry)
    window: float = 0.3
    debounce: float = 0.5
    warnings: int = 0
    on_event: Callable[[Event], None] | None = None  # sees each event as the story is told it
    first_frame: int | None = None  # the line of the first frame in a stream read as events, which
    # from then on is read as frames (events travel among frames, so nothing read before changes)
    limits: Limits = NO_LIMITS  # `--max-worlds` and `--timeout`, for each event
    log_silence: bool = False  # announcements not made come as SILENT replies too (see `Bridge`)
    as_agent: str | None = None  # `--as`: answers and announcements as this agent believes (`Bridge`)
    clock: Callable[[], float] = time.monotonic  # the wall clock a quiet live stream runs on (`idle`)

    def __post_init__(self) -> None:
        self._heard = self.clock()  # when the last line came
        self.bridge = Bridge(self._warn, self.respond, self.limits, self.log_silence, self.as_agent)
        self.cleaner = EventCleaner(self._warn, self.window, self.debounce)
        self.triggers = Triggers(self._warn, self.geometry, self.source)

    def feed(self, line: int, text: str | TomError) -> None:
        """One line of the stream; a bad line is a warning and changes nothing.  A frame in a
        stream read as events makes it a stream of frames, and `first_frame` says where it was."""
        self._heard = self.clock()
        try:
            if isinstance(text, TomError):
                raise text
            record = json_record(text, self.source, line)
            if record is None:
                return
            if not self.frames and "event" not in record and isinstance(record.get("entities"), dict):
                self.frames, self.first_frame = True, line
            if self.frames and "event" not in record:
                frame = frame_from(record, text, self.source, line)
                self._take(self.triggers.step(frame))
                self._apply(self.cleaner.advance(frame.t))
                return
            event = event_from(record, text, self.source, line)
        except TomError as error:
            self._warn(Notice(error.message, self.source, line, error.hint, error))
            return
        if event.kind == "entities":  # a declaration is about names, not time: it holds at once
            self.triggers.declare(event)
            self._apply([event])
        else:
            self._take([event])

    def idle(self) -> None:
        """A live stream has been quiet: its clock has run on since the last line, by the wall
        clock, so what was held back for reordering is due by now and comes out."""
        self._apply(self.cleaner.release(self.cleaner.now + self.clock() - self._heard))

    def finish(self) -> None:
        """The stream has ended: apply what the cleaner still holds."""
        self._apply(self.cleaner.finish())

    def _take(self, events: list[Event]) -> None:
        for event in events:
            self._apply(self.cleaner.push(event))

    def _apply(self, events: list[Event]) -> None:
        for event in events:
            if self.on_event is not None:
                self.on_event(event)
            self.bridge.handle(event)

    def _warn(self, notice: Notice) -> None:
        self.warnings += 1
        self.on_warning(notice)
