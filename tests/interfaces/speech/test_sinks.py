"""Output sinks: console and JSON text, espeak-ng as a real subprocess, failures and recovery."""

from __future__ import annotations

import json

import pytest

from tests.support.programs import requires
from tests.support.speech import recording_espeak, said_lines
from tomcli.interfaces.speech.protocol import SinkFailure, spoken
from tomcli.interfaces.speech.registry import (
    SinkSettingError,
    json_instead_of_console,
    sink_names,
    voice_settings,
)
from tomcli.interfaces.speech.sinks.console import ConsoleSink
from tomcli.interfaces.speech.sinks.espeak import EspeakSink
from tomcli.interfaces.speech.sinks.jsonl import JsonlSink
from tomcli.interfaces.speech.sinks.pepper import robot_url
from tomcli.interfaces.speech.voice import UNHEARD_EXIT, Voice, open_voice
from tomcli.story.session import Session

SALLY_ANNE = [
    "Sally and Anne are in the room.",
    "Sally puts the cube in box 1.",
    "Sally leaves the room.",
    "Anne moves the cube to box 2.",
]
MISSED = "Sally did not see Anne move the cube to box 2 (line 4): Sally had left the room (line 3)."
MISSED_SHORT = "Sally did not see Anne move the cube to box 2: Sally had left the room."


@pytest.fixture
def replies():
    session = Session("<test>")
    session.feed("A enters. A puts the cube in box 1.")
    return session.feed("Where is the cube? Is the cube in box 1?")


def test_console_prints_question_and_answer(replies, capsys):
    Voice([ConsoleSink()]).speak(replies)
    assert capsys.readouterr().out == (
        "Where is the cube?\n  The cube is in box 1.\nIs the cube in box 1?\n  Yes.\n"
    )


def test_jsonl_prints_the_run_json_schema(replies, capsys):
    Voice([JsonlSink()]).speak(replies)
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["answer"] for r in records] == [["box 1"], True]
    assert set(records[0]) == {"file", "line", "question", "formula", "answer", "say"}


@requires("espeak-ng", "espeak-ng")
def test_espeak_really_runs_espeak_ng(replies, tmp_path):
    wav = tmp_path / "said.wav"
    EspeakSink(f"espeak-ng -w {wav}").speak(replies[0])
    assert wav.read_bytes()[:4] == b"RIFF" and wav.stat().st_size > 1000


def test_a_test_needing_a_missing_program_skips_naming_its_package():
    mark = requires("espeak-ng-that-is-not-installed", "espeak-ng")
    assert mark.args == (True,)
    assert mark.kwargs["reason"] == (
        "needs espeak-ng-that-is-not-installed: "
        "install the Debian package espeak-ng (apt-get install espeak-ng)"
    )
    assert requires("sh", "dash").args == (False,)


def test_espeak_missing_is_a_clear_failure(replies):
    with pytest.raises(SinkFailure, match="apt-get install espeak-ng"):
        EspeakSink("espeak-ng-that-is-not-installed").speak(replies[0])


def sally_anne(explain: bool = False) -> Session:
    session = Session("<test>", explain=explain)
    for number, line in enumerate(SALLY_ANNE, start=1):
        session.feed(line, number)
    return session


def test_a_voice_says_an_explanation_short_and_text_says_it_whole(tmp_path, capsys):
    session = sally_anne()
    session.feed("Where does Sally believe the cube is?")
    (why,) = session.feed("Why?")
    assert why.say == f"Sally saw Sally put the cube in box 1 (line 2). {MISSED}"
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


def test_run_json_logs_the_silences(tom_app, tmp_path):
    from typer.testing import CliRunner

    story = tmp_path / "quiet.tom"
    story.write_text("Sally enters.\nSally puts the cube in box 1.\nSally reaches for box 1.\n")
    plain = CliRunner().invoke(tom_app, ["run", str(story)])
    assert plain.exit_code == 0 and plain.stdout == ""
    logged = CliRunner().invoke(tom_app, ["run", "--json", str(story)])
    (record,) = [json.loads(line) for line in logged.stdout.splitlines()]
    assert (
        record["kind"] == "silent"
        and record["reason"] == "Sally holds no false belief about what is in box 1."
    )


@pytest.mark.parametrize(
    ("command", "says"), [('espeak-ng "x', "No closing quotation"), (" ", "names no program")]
)
def test_a_malformed_espeak_command_is_a_setting_error(monkeypatch, command, says):
    monkeypatch.setenv("TOM_ESPEAK", command)
    with pytest.raises(SinkSettingError, match=says) as refused:
        voice_settings("console,espeak")
    assert refused.value.option == "TOM_ESPEAK"
    assert voice_settings("console").sinks == ("console",)  # only a voice that speaks needs it


def test_sink_names_are_checked():
    assert sink_names("console, ESPEAK,console") == ["console", "espeak"]
    with pytest.raises(SinkSettingError, match="choose from console, jsonl, espeak, pepper") as refused:
        sink_names("console,speaker")
    assert refused.value.option == "--say"
    with pytest.raises(SinkSettingError, match="unknown sink ','"):
        sink_names(",")


def test_json_flag_replaces_console():
    assert json_instead_of_console("console") == "jsonl"
    assert json_instead_of_console("espeak") == "espeak,jsonl"
    assert json_instead_of_console("console,jsonl,pepper") == "jsonl,pepper"


def test_pepper_needs_a_robot_address():
    with pytest.raises(SinkSettingError, match="--robot tcp://HOST:9559") as refused:
        voice_settings("console,pepper")
    assert refused.value.option == "--robot"
    settings = voice_settings("jsonl,pepper", robot="pepper.local", animated=True)
    assert [s.name for s in open_voice(settings).sinks] == ["jsonl", "pepper"]
    assert open_voice(settings).sinks[1].service_name == "ALAnimatedSpeech"  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    ("given", "url"),
    [
        ("pepper.local", "tcp://pepper.local:9559"),
        ("tcp://10.0.0.7", "tcp://10.0.0.7:9559"),
        ("tcp://127.0.0.1:4242/", "tcp://127.0.0.1:4242"),
        ("tcps://[::1]", "tcps://[::1]:9559"),
    ],
)
def test_robot_url_defaults_to_the_naoqi_port(given, url):
    assert robot_url(given) == url
