"""Every reply to every sink the settings name: the console, JSON Lines, espeak-ng, a Pepper robot.

`tom run`, `tom shell`, `tom listen` and `tom track` take `--say console,jsonl,espeak,pepper` (the
sinks of `registry`).  A sink that fails (robot unreachable, espeak missing, connection dropped) is
reported once; the other sinks go on, and the failed one is tried again on later answers, so it
comes back by itself when it can.  An answer no sink could take is printed on the console instead,
and the command ends with `UNHEARD_EXIT`.  Heavy or optional imports (`qi`) happen only when a sink
opens.  The voices (espeak, Pepper) say an explanation short (`spoken`); the text sinks print it
whole.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable

from tomcli.interfaces.speech.protocol import UNANSWERED, Sink, SinkFailure, Spoken
from tomcli.interfaces.speech.registry import VoiceSettings, sink_kinds
from tomcli.interfaces.speech.sinks.console import ConsoleSink
from tomcli.story.announcements import SILENT

UNHEARD_EXIT = 3  # the exit code of a command some of whose answers no sink could take


class Voice:
    """Every reply to every sink; a failing sink is reported once per outage, the others go on.

    A reply that no sink could take is not lost: it goes to the console, and `unheard`
    counts it, so that the command can end with `UNHEARD_EXIT` (see `exit_code`).
    """

    def __init__(self, sinks: Iterable[Sink], warn: Callable[[str], None] | None = None) -> None:
        self.sinks = list(sinks)
        self.warn = warn or _warn_on_stderr
        self.down: set[str] = set()
        self.unheard = 0

    def speak(self, replies: Iterable[Spoken]) -> None:
        for reply in replies:
            if reply.kind in (SILENT, UNANSWERED):  # for the records alone
                kinds = sink_kinds()
                for sink in (s for s in self.sinks if s.name in kinds and kinds[s.name].records_silence):
                    self._speak_one(sink, reply)
                continue
            taken = [self._speak_one(sink, reply) for sink in self.sinks]
            if taken and not any(taken):
                self.unheard += 1
                ConsoleSink().speak(reply)

    def exit_code(self, failed: bool = False) -> int:
        """1 for a command that `failed`, else `UNHEARD_EXIT` if an answer reached no sink, else 0."""
        return 1 if failed else UNHEARD_EXIT if self.unheard else 0

    def _speak_one(self, sink: Sink, reply: Spoken) -> bool:
        try:
            sink.speak(reply)
        except SinkFailure as failure:
            if sink.name not in self.down:
                self.down.add(sink.name)
                others = [s.name for s in self.sinks if s.name not in self.down]
                going_on = (
                    f"answers still go to {', '.join(others)}" if others else "answers go to the console"
                )
                self.warn(f"{sink.name}: {failure}; {going_on} (will retry)")
            return False
        if sink.name in self.down:
            self.down.discard(sink.name)
            self.warn(f"{sink.name}: working again")
        return True

    def close(self) -> None:
        for sink in self.sinks:
            sink.close()

    def __enter__(self) -> Voice:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _warn_on_stderr(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr, flush=True)


def open_voice(
    settings: VoiceSettings, console: Sink | None = None, warn: Callable[[str], None] | None = None
) -> Voice:
    """The sinks the settings name; `console` may be replaced (the shell draws its answers with rich)."""
    kinds = sink_kinds()
    made = (
        console if name == "console" and console is not None else kinds[name].make(settings)
        for name in settings.sinks
    )
    return Voice(made, warn)
