"""Output sinks: console and JSON text, espeak-ng as a real subprocess, failures and recovery."""

from __future__ import annotations

import json

import pytest

from tomcli.interfaces.sinks import (
    ConsoleSink,
    EspeakSink,
    JsonlSink,
    SinkFailure,
    SinkSettingError,
    Voice,
    json_instead_of_console,
    open_voice,
    robot_url,
    sink_names,
    voice_settings,
)
from tomcli.story.session import Session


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


def test_espeak_really_runs_espeak_ng(replies, tmp_path):
    wav = tmp_path / "said.wav"
    EspeakSink(f"espeak-ng -w {wav}").speak(replies[0])
    assert wav.read_bytes()[:4] == b"RIFF" and wav.stat().st_size > 1000


def test_espeak_missing_is_a_clear_failure(replies):
    with pytest.raises(SinkFailure, match="apt-get install espeak-ng"):
        EspeakSink("espeak-ng-that-is-not-installed").speak(replies[0])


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
