"""The espeak sink, espeak-ng as a real subprocess: what it says, and how it fails."""

from __future__ import annotations

import pytest

from tests.support.programs import requires
from tomcli.interfaces.speech.protocol import SinkFailure
from tomcli.interfaces.speech.registry import (
    SinkSettingError,
    voice_settings,
)
from tomcli.interfaces.speech.sinks.espeak import EspeakSink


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


@pytest.mark.parametrize(
    ("command", "says"), [('espeak-ng "x', "No closing quotation"), (" ", "names no program")]
)
def test_a_malformed_espeak_command_is_a_setting_error(monkeypatch, command, says):
    monkeypatch.setenv("TOM_ESPEAK", command)
    with pytest.raises(SinkSettingError, match=says) as refused:
        voice_settings("console,espeak")
    assert refused.value.option == "TOM_ESPEAK"
    assert voice_settings("console").sinks == ("console",)  # only a voice that speaks needs it
