"""The voice options of every command that speaks, made from the registry of sinks: `--say` and
each sink's own options (`--robot`, `--animated`), given to the command as one `VoiceOptions`.

A command takes a parameter `voice: VoiceOptions` and is decorated with `@speaks`: typer then sees
`--say` and the sinks' options in that parameter's place, and the command gets them together.
"""

from __future__ import annotations

import functools
import inspect
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Annotated, Any, TypeVar

import typer
from click.core import ParameterSource

from tomcli.interfaces.speech.registry import (
    SinkOption,
    SinkSettingError,
    VoiceSettings,
    json_instead_of_console,
    say_help,
    sink_names,
    sink_options,
    voice_settings,
)

Command = TypeVar("Command", bound=Callable[..., Any])
SAY = "say"
VOICE = "voice"


def usage_error(error: SinkSettingError) -> typer.BadParameter:
    """A sink's refusal, reported as typer reports a bad value of the option it names."""
    return typer.BadParameter(str(error), param_hint=f"'{error.option}'")


@dataclass(frozen=True)
class VoiceOptions:
    """`--say` as given, and the sinks' options; `settings` checks them together."""

    say: str
    options: Mapping[str, str | bool | None]

    def settings(self, say: str | None = None) -> VoiceSettings:
        """The checked settings (of `say` in place of `--say`'s value, if given), for `open_voice`;
        a refusal is a usage error of the option it names."""
        try:
            return voice_settings(self.say if say is None else say, **self.options)
        except SinkSettingError as error:
            raise usage_error(error) from None

    def json_settings(self, json_out: bool, context: typer.Context) -> VoiceSettings:
        """The settings of a command with `--json`: the JSON records in place of the console's
        plain text (said on stderr if `--say` asked for the console too)."""
        if not json_out:
            return self.settings()
        if context.get_parameter_source(SAY) is not ParameterSource.DEFAULT and "console" in sink_names(
            self.say
        ):
            print("warning: --json prints JSON records in place of the console's answers", file=sys.stderr)
        return self.settings(json_instead_of_console(self.say))


def _check_say(value: str) -> str:
    try:
        sink_names(value)
    except SinkSettingError as error:
        raise usage_error(error) from None
    return value


def _parameter(option: SinkOption) -> inspect.Parameter:
    kind = bool if option.kind is bool else str | None
    info = typer.Option(option.flag, metavar=option.metavar, envvar=option.envvar, help=option.help)
    return inspect.Parameter(
        option.name, inspect.Parameter.KEYWORD_ONLY, default=option.default, annotation=Annotated[kind, info]
    )


def _voice_parameters() -> list[inspect.Parameter]:
    say = typer.Option("--say", callback=_check_say, metavar="SINKS", help=say_help())
    return [
        inspect.Parameter(
            SAY, inspect.Parameter.KEYWORD_ONLY, default="console", annotation=Annotated[str, say]
        ),
        *map(_parameter, sink_options()),
    ]


def speaks(command: Command) -> Command:
    """The command with its `voice` parameter shown to typer as `--say` and the sinks' options."""
    signature = inspect.signature(command, eval_str=True)
    voice_parameters = _voice_parameters()
    names = [parameter.name for parameter in voice_parameters]
    parameters: list[inspect.Parameter] = []
    for parameter in signature.parameters.values():
        if parameter.name == VOICE:
            parameters.extend(voice_parameters)
        else:
            parameters.append(parameter.replace(kind=inspect.Parameter.KEYWORD_ONLY))

    @functools.wraps(command)
    def with_voice(*args: Any, **given: Any) -> Any:
        chosen = {name: given.pop(name) for name in names}
        say = chosen.pop(SAY)
        return command(*args, **given, voice=VoiceOptions(say, chosen))

    with_voice.__signature__ = signature.replace(parameters=parameters)  # type: ignore[attr-defined]
    with_voice.__annotations__ = {p.name: p.annotation for p in parameters}
    return with_voice  # type: ignore[return-value]
