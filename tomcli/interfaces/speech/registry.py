"""The registry of sinks: each sink module of `tomcli.interfaces.speech.sinks` registers its sink
with `@sink(...)`: its name, the command-line options it takes, and the check of its settings.

`--say`'s names, its help and its checks, and the voice options of every command that speaks, are
made from this registry, so that adding a sink is adding one module to that package.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache
from typing import TypeVar

from tomcli.interfaces.speech.protocol import Sink


class SinkSettingError(ValueError):
    """`--say` names no sink, or a sink lacks a setting it needs: a usage error of `option`."""

    def __init__(self, message: str, option: str) -> None:
        super().__init__(message)
        self.option = option


@dataclass(frozen=True)
class SinkOption:
    """A setting a sink takes on the command line (`--robot URL`), given to every command that speaks."""

    name: str  # the parameter's name, and the key of `VoiceSettings.options`
    flag: str
    help: str
    default: str | bool | None = None
    kind: type = str  # str (a value, or None) or bool (a flag)
    metavar: str | None = None
    envvar: str | None = None


@dataclass(frozen=True)
class VoiceSettings:
    """Where answers go, checked (`voice_settings`): the sinks' names and their options' values."""

    sinks: tuple[str, ...]
    options: Mapping[str, str | bool | None] = field(default_factory=dict)

    def option(self, name: str) -> str | bool | None:
        return self.options.get(name)


@dataclass(frozen=True)
class SinkKind:
    """A registered sink: how to make it from the settings, and what it needs of them."""

    name: str
    make: Callable[[VoiceSettings], Sink]
    order: int  # its place in `--say`'s list
    options: tuple[SinkOption, ...] = ()
    check: Callable[[VoiceSettings], None] | None = None  # raises `SinkSettingError`
    records_silence: bool = False  # it records an announcement not made (`SILENT`) and why


Made = TypeVar("Made", bound=Callable[[VoiceSettings], Sink])
_registered: dict[str, SinkKind] = {}


def sink(
    name: str,
    *,
    order: int,
    options: tuple[SinkOption, ...] = (),
    check: Callable[[VoiceSettings], None] | None = None,
    records_silence: bool = False,
) -> Callable[[Made], Made]:
    """Register what it decorates (a sink class, or a function of the settings) as sink `name`."""

    def register(make: Made) -> Made:
        _registered[name] = SinkKind(name, make, order, options, check, records_silence)
        return make

    return register


@cache
def sink_kinds() -> dict[str, SinkKind]:
    """Every registered sink, in `--say`'s order (importing each module of the sinks package once)."""
    from tomcli.interfaces.speech import sinks

    for module in pkgutil.iter_modules(sinks.__path__):
        importlib.import_module(f"{sinks.__name__}.{module.name}")
    return dict(sorted(_registered.items(), key=lambda item: item[1].order))


def sink_options() -> tuple[SinkOption, ...]:
    """The options of every sink, in `--say`'s order of the sinks."""
    return tuple(option for kind in sink_kinds().values() for option in kind.options)


def say_help() -> str:
    return f"Where answers go, comma-separated: {', '.join(sink_kinds())}."


def sink_names(text: str) -> list[str]:
    """`console,espeak` -> the names, checked; a refusal names the ones that exist."""
    known = sink_kinds()
    names = [part.strip().lower() for part in text.split(",") if part.strip()]
    unknown = [n for n in names if n not in known]
    if unknown or not names:
        raise SinkSettingError(
            f"unknown sink '{(unknown or [text])[0]}'; choose from {', '.join(known)}", "--say"
        )
    return list(dict.fromkeys(names))


def json_instead_of_console(say: str) -> str:
    """`--json`: the JSON record takes the place of the plain text, and is always there."""
    names = ["jsonl" if name == "console" else name for name in sink_names(say)]
    return ",".join(dict.fromkeys([*names, "jsonl"]))


def voice_settings(say: str, **options: str | bool | None) -> VoiceSettings:
    """`--say` and the sinks' options checked together; raises `SinkSettingError`."""
    settings = VoiceSettings(tuple(sink_names(say)), options)
    kinds = sink_kinds()
    for name in settings.sinks:
        check = kinds[name].check
        if check is not None:
            check(settings)
    return settings
