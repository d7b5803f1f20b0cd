"""The console sink: the question and its answer as plain text."""

from __future__ import annotations

from tomcli.interfaces.speech.sinks.console import ConsoleSink
from tomcli.interfaces.speech.voice import Voice


def test_console_prints_question_and_answer(replies, capsys):
    Voice([ConsoleSink()]).speak(replies)
    assert capsys.readouterr().out == (
        "Where is the cube?\n  The cube is in box 1.\nIs the cube in box 1?\n  Yes.\n"
    )
