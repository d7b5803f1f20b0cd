"""The registry of sinks: `--say`'s names checked, `--json` in place of the console."""

from __future__ import annotations

import pytest

from tomcli.interfaces.speech.registry import (
    SinkSettingError,
    json_instead_of_console,
    say_help,
    sink_kinds,
    sink_names,
    sink_options,
)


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


def test_every_sink_module_registers_its_sink_with_its_options():
    kinds = sink_kinds()
    assert list(kinds) == ["console", "jsonl", "espeak", "pepper"]
    assert [option.flag for option in sink_options()] == ["--robot", "--animated"]
    assert [name for name, kind in kinds.items() if kind.records_silence] == ["jsonl"]
    assert say_help() == "Where answers go, comma-separated: console, jsonl, espeak, pepper."
