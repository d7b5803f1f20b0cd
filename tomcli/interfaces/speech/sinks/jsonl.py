"""The JSON Lines sink: one JSON object per answer (the schema of `tom run --json`)."""

from __future__ import annotations

from tomcli.interfaces.speech.protocol import Spoken
from tomcli.interfaces.speech.registry import VoiceSettings, sink
from tomcli.json_lines import json_line


class JsonlSink:
    """One JSON object per answer on standard output, announcements not made among them."""

    name = "jsonl"

    def speak(self, reply: Spoken) -> None:
        print(json_line(reply.to_json()), flush=True)

    def close(self) -> None:
        """Nothing to release."""


@sink("jsonl", order=1, records_silence=True)
def jsonl_sink(settings: VoiceSettings) -> JsonlSink:
    return JsonlSink()
