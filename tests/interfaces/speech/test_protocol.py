"""What a voice says: an explanation short, where text says it whole."""

from __future__ import annotations

import json

from tests.support.programs import requires
from tests.support.speech import recording_espeak, said_lines
from tomcli.interfaces.speech.protocol import spoken
from tomcli.interfaces.speech.sinks.console import ConsoleSink
from tomcli.interfaces.speech.sinks.espeak import EspeakSink
from tomcli.interfaces.speech.sinks.jsonl import JsonlSink
from tomcli.interfaces.speech.voice import Voice
from tomcli.story.session import Session

SALLY_ANNE = [
    "Sally and Anne are in the room.",
    "Sally puts the cube in box 1.",
    "Sally leaves the room.",
    "Anne moves the cube to box 2.",
]
MISSED = "Sally did not see Anne move the cube to box 2 (line 4): Sally had left the room (line 3)."
MISSED_SHORT = "Sally did not see Anne move the cube to box 2: Sally had left the room."


def sally_anne(explain: bool = False) -> Session:
    session = Session("<test>", explain=explain)
    for number, line in enumerate(SALLY_ANNE, start=1):
        session.feed(line, number)
    return session


def test_a_voice_says_an_explanation_short_and_text_says_it_whole(tmp_path, capsys):
    session = sally_anne()
    session.feed("Where does Sally believe the cube is?")
    (why,) = session.feed("Why?")
    assert why.say == f"Sally put the cube in box 1 (line 2). {MISSED}"
    assert spoken(why) == MISSED_SHORT
    command, said = recording_espeak(tmp_path)
    Voice([ConsoleSink(), JsonlSink(), EspeakSink(command)]).speak([why])
    printed = capsys.readouterr().out.splitlines()
    assert printed[:2] == ["Why?", f"  {why.say}"]
    assert json.loads(printed[2])["say"] == why.say
    assert said_lines(said) == [MISSED_SHORT]


def test_a_false_premise_and_an_explained_answer_are_spoken_with_the_short_form(tmp_path):
    (no,) = sally_anne().feed("Why does Sally believe the cube is in box 2?")
    assert spoken(no) == f"No. Sally believes the cube is in box 1. {MISSED_SHORT}"
    (answer,) = sally_anne(explain=True).feed("Where does Sally believe the cube is?")
    assert answer.say.endswith(MISSED)
    assert spoken(answer) == f"Sally believes the cube is in box 1. {MISSED_SHORT}"
    (plain,) = sally_anne().feed("Where is the cube?")
    assert spoken(plain) == plain.say == "The cube is in box 2."
    command, said = recording_espeak(tmp_path)
    Voice([EspeakSink(command)]).speak([no, answer, plain])
    assert said_lines(said) == [spoken(no), spoken(answer), "The cube is in box 2."]


@requires("espeak-ng", "espeak-ng")
def test_espeak_ng_really_speaks_an_explanation(tmp_path):
    session = sally_anne()
    session.feed("Where does Sally believe the cube is?")
    (why,) = session.feed("Why?")
    wav = tmp_path / "why.wav"
    EspeakSink(f"espeak-ng -w {wav}").speak(why)
    assert wav.read_bytes()[:4] == b"RIFF" and wav.stat().st_size > 1000
