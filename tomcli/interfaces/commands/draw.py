"""`tom draw`: a story's epistemic state (or its whole evolution) as SVG, PNG, PDF, DOT or JSON."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Annotated

import typer

from tomcli.errors import TomError
from tomcli.interfaces.commands.options import DpiOption, MaxWorldsOption, TimeoutOption
from tomcli.logic.engines import MAX_WORLDS

Story = Annotated[str, typer.Argument(help="The story file (.tom); '-' reads standard input.")]
AtLine = Annotated[int | None, typer.Option("--at", min=1, help="The state after line AT (default: the end)")]
Output = Annotated[
    str | None, typer.Option("--output", "-o", help="out.svg, .png, .pdf, .dot or .json [STORY.svg]")
]
HideSight = Annotated[bool, typer.Option("--no-observability", help="Hide who sees whom in the worlds.")]
Steps = Annotated[bool, typer.Option("--steps", help="s0, s1, … side by side with the actions between them.")]
Why = Annotated[
    str | None,
    typer.Option(
        "--why",
        metavar="QUESTION",
        help="Highlight the worlds and edges the question follows, and its answer.",
    ),
]

OUT_OF_MEMORY = TomError(
    "not enough memory to draw this story (the story file is untouched)",
    hint="draw an earlier state with --at LINE, leave out --steps, or bound the model with --max-worlds N",
)


def draw(
    file: Story,
    at: AtLine = None,
    output: Output = None,
    dpi: DpiOption = None,
    no_observability: HideSight = False,
    steps: Steps = False,
    why: Why = None,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
) -> None:
    """Draw the epistemic state as the paper's figures do, bisimilar worlds merged."""
    from tomcli.errors import TomError, printable, printable_lines
    from tomcli.interfaces.draw import files as draw_files
    from tomcli.interfaces.draw.graphs import Replay
    from tomcli.interfaces.draw.why import highlight
    from tomcli.interfaces.outputs import names_an_input, refuse_inputs_as_outputs
    from tomcli.interfaces.stories import report
    from tomcli.logic.engines import DEFAULT_ENGINES
    from tomcli.sources import STDIN, source_name, story_lines
    from tomcli.story.session import Limits

    target = Path(output) if output else Path(("story" if file == STDIN else Path(file).stem) + ".svg")
    if target.suffix.lower() not in draw_files.FORMATS:
        raise typer.BadParameter(f"'{target.suffix}': use {draw_files.SUFFIXES}", param_hint="'--output'")
    if why is not None and steps:
        raise typer.BadParameter(
            "--why highlights one state: leave out --steps (--at LINE picks the state)", param_hint="'--why'"
        )
    refuse_inputs_as_outputs({"--output" if output else "the picture (name it with -o)": target}, [file])
    fallback = target.with_suffix(".dot")  # the DOT text, written there without Graphviz, unless it is read
    if names_an_input(fallback, [file]):
        fallback = target.with_suffix(".fallback.dot")
    try:
        lines = story_lines(file)
        if at is not None and at > len(lines):
            raise typer.BadParameter(f"the story has {len(lines)} lines", param_hint="'--at'")
        numbered = enumerate(lines[:at], start=1)
        replay = Replay.of_lines(source_name(file), numbered, Limits(max_worlds, timeout))
        snapshots = replay.steps() if steps else [replay.final()]
        if why is not None:
            path = highlight(snapshots[-1].state, replay.session, why, engines=DEFAULT_ENGINES)
            snapshots[-1] = replace(snapshots[-1], why=path)
        written = draw_files.write_drawing(
            snapshots, target, steps=steps, hide_observability=no_observability, dpi=dpi, fallback=fallback
        )
    except MemoryError:  # a picture's states, and `dot`'s input, are held at once
        report(OUT_OF_MEMORY.at(source_name(file)))
        raise typer.Exit(1) from None
    except TomError as error:
        report(error if error.source else error.at(source_name(file)))  # (the picture's own refusals)
        raise typer.Exit(1) from None
    except draw_files.DotMissing as missing:
        typer.echo(
            printable_lines(f"error: {missing}")
            + f"\nwrote the DOT text to {printable(str(missing.written))} instead",
            err=True,
        )
        raise typer.Exit(1) from None
    typer.echo(f"wrote {printable(str(written))}")
    for snapshot in snapshots:
        typer.echo(f"  {printable(snapshot.summary())}")
        if snapshot.why is not None:
            typer.echo(f"  {printable(f'{snapshot.why.question} {snapshot.why.say}')}")
