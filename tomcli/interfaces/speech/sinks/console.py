"""The console sink: the question and the robot's answer, as plain text."""

from __future__ import annotations

from tomcli.errors import printable
from tomcli.interfaces.speech.protocol import Spoken
from tomcli.interfaces.speech.registry import VoiceSettings, sink


class ConsoleSink:
    """The question and the robot's answer, as plain text on standard output."""

    name = "console"

    def speak(self, reply: Spoken) -> None:
        print(f"{printable(reply.question)}\n  {printable(reply.say)}", flush=True)

    def close(self) -> None:
        """Nothing to release."""


@sink("console", order=0)
def console_sink(settings: VoiceSettings) -> ConsoleSink:
    return ConsoleSink()
