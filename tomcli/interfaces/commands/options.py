"""The options several `tom` commands share, defined once, and the one place where a refused
setting below the CLI (a sink's) becomes a typer usage error (exit status 2)."""

from __future__ import annotations

from enum import StrEnum
from typing import Annotated

import typer

from tomcli.interfaces.speech.sinks import SinkSettingError, VoiceSettings, sink_names, voice_settings
from tomcli.language.ast import TrustPolicy


class Containers(StrEnum):
    """The paper's boxes have lids (closed); ToMi, ToM-bAbI and Hi-ToM assume open containers."""

    open = "open"
    closed = "closed"


def usage_error(error: SinkSettingError) -> typer.BadParameter:
    """A sink's refusal, reported as typer reports a bad value of the option it names."""
    return typer.BadParameter(str(error), param_hint=f"'{error.option}'")


def checked_voice(say: str, robot: str | None, animated: bool) -> VoiceSettings:
    """`--say`, `--robot` and `--animated` checked together, for `sinks.open_voice`."""
    try:
        return voice_settings(say, robot, animated)
    except SinkSettingError as error:
        raise usage_error(error) from None


def _check_say(value: str) -> str:
    try:
        sink_names(value)
    except SinkSettingError as error:
        raise usage_error(error) from None
    return value


SayOption = Annotated[
    str,
    typer.Option(
        "--say",
        callback=_check_say,
        metavar="SINKS",
        help="Where answers go, comma-separated: console, jsonl, espeak, pepper.",
    ),
]
RobotOption = Annotated[
    str | None,
    typer.Option(
        "--robot",
        envvar="TOM_ROBOT_URL",
        metavar="URL",
        help="Pepper's NAOqi address for --say pepper, e.g. tcp://pepper.local:9559.",
    ),
]
AnimatedOption = Annotated[
    bool,
    typer.Option(
        "--animated", help="Pepper speaks with gestures (ALAnimatedSpeech) instead of ALTextToSpeech."
    ),
]
ContainersOption = Annotated[
    Containers,
    typer.Option(
        "--containers",
        help="Open: entering a room shows what its containers hold. A story's own "
        "'The containers are open.' / 'closed' wins.",
    ),
]
TrustOption = Annotated[
    TrustPolicy,
    typer.Option(
        "--trust",
        help="Whom listeners believe: everyone, nobody, or hitom (only a speaker who left the room "
        "later). A story's own 'Agents trust …' wins.",
    ),
]
StoryOption = Annotated[str | None, typer.Option("--story", metavar="FILE", help="Load a story file first.")]
MaxWorldsOption = Annotated[
    int,
    typer.Option(
        "--max-worlds",
        min=1,
        metavar="N",
        help=(
            "Build at most N worlds of the belief model: past them the general engine answers by "
            "regression (with a warning), the explicit engines refuse the sentence."
        ),
    ),
]
TimeoutOption = Annotated[
    float | None,
    typer.Option(
        "--timeout",
        min=0.001,
        metavar="SECONDS",
        help="Refuse a sentence or question that takes longer (the story so far is kept).",
    ),
]
StrictOption = Annotated[
    bool,
    typer.Option(
        "--strict",
        help="Refuse a new name one typo away from a known one ('teh ball' after 'the ball'); "
        "without it, such a name is warned of.",
    ),
]
