"""`tom draw`: a story's epistemic state (or its whole evolution) as SVG, PNG or DOT."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

Story = Annotated[str, typer.Argument(help="The story file (.tom); '-' reads standard input.")]
AtLine = Annotated[int | None, typer.Option("--at", min=1, help="The state after line AT (default: the end)")]
Output = Annotated[str | None, typer.Option("--output", "-o", help="out.svg, out.png or out.dot [STORY.svg]")]
HideSight = Annotated[bool, typer.Option("--no-observability", help="Hide who sees whom in the worlds.")]
Steps = Annotated[bool, typer.Option("--steps", help="s0, s1, … side by side with the actions between them.")]


def draw(
    file: Story,
    at: AtLine = None,
    output: Output = None,
    no_observability: HideSight = False,
    steps: Steps = False,
) -> None:
    """Draw the epistemic state as the paper's figures do, bisimilar worlds merged."""
    from tomcli.errors import TomError
    from tomcli.interfaces import draw as pictures
    from tomcli.interfaces.stories import report
    from tomcli.sources import STDIN, source_name, story_lines

    target = Path(output) if output else Path(("story" if file == STDIN else Path(file).stem) + ".svg")
    if target.suffix.lower() not in pictures.FORMATS:
        raise typer.BadParameter(f"'{target}': name it out.svg, out.png or out.dot", param_hint="'--output'")
    try:
        lines = story_lines(file)
        if at is not None and at > len(lines):
            raise typer.BadParameter(f"the story has {len(lines)} lines", param_hint="'--at'")
        replay = pictures.Replay.of_lines(source_name(file), enumerate(lines[:at], start=1))
        snapshots = replay.steps() if steps else [replay.final()]
        if steps:
            graph = pictures.evolution_graph(snapshots, no_observability)
        else:
            graph = pictures.state_graph(snapshots[0], no_observability)
        written = pictures.write_picture(graph, target)
    except TomError as error:
        report(error)
        raise typer.Exit(1) from None
    except pictures.DotMissing as missing:
        typer.echo(f"error: {missing}\nwrote the DOT text to {missing.written} instead", err=True)
        raise typer.Exit(1) from None
    typer.echo(f"wrote {written}")
    for snapshot in snapshots:
        typer.echo(f"  {snapshot.summary()}")
