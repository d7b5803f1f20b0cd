"""The Pepper sink's settings (its transport is `test_pepper_naoqi`'s)."""

from __future__ import annotations

import pytest

from tomcli.interfaces.speech.registry import (
    SinkSettingError,
    voice_settings,
)
from tomcli.interfaces.speech.sinks.pepper import robot_url
from tomcli.interfaces.speech.voice import open_voice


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
