"""The voice: every reply to every sink, failures reported once, unheard answers on the console."""

from __future__ import annotations

import json

from tomcli.interfaces.speech.protocol import SinkFailure
from tomcli.interfaces.speech.sinks.console import ConsoleSink
from tomcli.interfaces.speech.sinks.jsonl import JsonlSink
from tomcli.interfaces.speech.voice import UNHEARD_EXIT, Voice
from tomcli.story.session import Session


class Flaky:
    """A sink that fails while `broken` is set, recording what it did say."""

    name = "flaky"

    def __init__(self) -> None:
        self.broken = True
        self.said: list[str] = []

    def speak(self, reply) -> None:
        if self.broken:
            raise SinkFailure("unplugged")
        self.said.append(reply.say)

    def close(self) -> None:
        self.closed = True


def test_a_failing_sink_warns_once_the_others_go_on_and_it_recovers(replies, capsys):
    warnings: list[str] = []
    flaky = Flaky()
    voice = Voice([flaky, JsonlSink()], warnings.append)
    voice.speak(replies)
    voice.speak(replies)
    assert warnings == ["flaky: unplugged; answers still go to jsonl (will retry)"]
    assert len(capsys.readouterr().out.splitlines()) == 4  # nothing lost from the record
    flaky.broken = False
    voice.speak(replies[:1])
    assert warnings[-1] == "flaky: working again" and flaky.said == ["The cube is in box 1."]
    with voice:
        pass
    assert flaky.closed


def test_a_reply_no_sink_takes_goes_to_the_console_and_is_counted(replies, capsys):
    warnings: list[str] = []
    voice = Voice([Flaky()], warnings.append)
    assert voice.exit_code() == 0
    voice.speak(replies)
    assert warnings == ["flaky: unplugged; answers go to the console (will retry)"]
    assert capsys.readouterr().out.splitlines()[1] == "  The cube is in box 1."
    assert voice.unheard == 2 and voice.exit_code() == UNHEARD_EXIT and voice.exit_code(failed=True) == 1


def test_a_voice_without_sinks_is_silent_on_purpose(replies, capsys):
    voice = Voice([])
    voice.speak(replies)
    assert capsys.readouterr().out == "" and voice.exit_code() == 0


def test_an_announcement_not_made_is_logged_with_its_reason_and_never_said(capsys):
    session = Session("<test>", log_silence=True)
    session.feed("Sally and Anne are in the room. Sally puts the cube in box 1.")
    (quiet,) = session.feed("Sally: I have come to pick up the cube.")
    (reach,) = session.feed("Anne reaches for box 1.")
    assert quiet.kind == reach.kind == "silent" and quiet.say == ""
    voice = Voice([ConsoleSink(), JsonlSink(), Flaky()])
    voice.speak([quiet, reach])
    out = capsys.readouterr().out
    records = [json.loads(line) for line in out.splitlines()]  # the console says nothing
    assert records[0] == {
        "file": "<test>",
        "line": 2,
        "question": "Sally: I have come to pick up the cube",
        "formula": "In(cube, x) ∧ ¬B_Sally In(cube, x)",
        "answer": [],
        "say": "",
        "kind": "silent",
        "reason": "Sally knows where the cube is.",
    }
    assert records[1]["reason"] == "Anne holds no false belief about what is in box 1."
    assert voice.unheard == 0 and voice.down == set()  # nobody was meant to hear it
    unlogged = Session("<test>")
    unlogged.feed("A enters. A puts the cube in box 1.")
    assert unlogged.feed("A: I have come to pick up the cube.") == []  # off by default
