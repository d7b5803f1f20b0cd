"""The voice options made from the registry of sinks, and a sink's refusal as a usage error."""

from __future__ import annotations

import pytest
import typer

from tomcli.interfaces.commands.voice import VoiceOptions, usage_error
from tomcli.interfaces.speech.registry import SinkSettingError, VoiceSettings


def test_a_sink_refusal_becomes_a_bad_parameter_of_its_option():
    error = usage_error(SinkSettingError("no address", "--robot"))
    assert isinstance(error, typer.BadParameter)
    assert error.format_message() == "Invalid value for '--robot': no address"


def test_voice_settings_are_checked_together():
    given = VoiceOptions("console,pepper", {"robot": "pepper.local", "animated": True})
    assert given.settings() == VoiceSettings(
        ("console", "pepper"), {"robot": "pepper.local", "animated": True}
    )
    with pytest.raises(typer.BadParameter, match="--say pepper needs the robot's address") as refused:
        VoiceOptions("pepper", {"robot": None, "animated": False}).settings()
    assert refused.value.param_hint == "'--robot'"
