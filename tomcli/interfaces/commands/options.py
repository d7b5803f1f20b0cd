"""The options several `tom` commands share, defined once (the voice options are `voice`'s)."""

from __future__ import annotations

from enum import StrEnum
from typing import Annotated

import typer

from tomcli.language.ast import TrustPolicy


class Containers(StrEnum):
    """The paper's boxes have lids (closed); ToMi, ToM-bAbI and Hi-ToM assume open containers."""

    open = "open"
    closed = "closed"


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
