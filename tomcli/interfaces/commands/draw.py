"""`tom draw`: a story's epistemic state (or its whole evolution) as SVG, PNG, PDF, DOT or JSON."""

from __future__ import annotations

import sys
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
    str | None,
    typer.Option(
        "--output",
        "-o",
        help="out.svg, .png, .pdf, .dot or .json; '-': standard output, as --format says "
        "[STORY.svg, if no such file yet]",
    ),
]
Format = Annotated[
    str | None,
    typer.Option(
        "--format",
        metavar="FORMAT",
        help="With -o -: dot (the default), json or svg; PNG and PDF need a file.",
    ),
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
    output_format: Format = None,
    timeout: TimeoutOption = None,
) -> None:
    """Draw the epistemic state as the paper's figures do, bisimilar worlds merged."""
    import graphviz

    from tomcli.errors import TomError, printable, printable_lines
    from tomcli.interfaces.draw import files as draw_files
    from tomcli.interfaces.draw.graphs import Replay
    from tomcli.interfaces.draw.why import highlight
    from tomcli.interfaces.outputs import names_an_input, refuse_inputs_as_outputs, usage_error
    from tomcli.interfaces.stories import report
    from tomcli.logic.engines import DEFAULT_ENGINES
    from tomcli.sources import STDIN, source_name, story_lines
    from tomcli.story.session import Limits

    to_stdout = output == STDIN
    kind = _stdout_format(output_format) if to_stdout else None
    if output_format is not None and not to_stdout:
        raise typer.BadParameter("goes with -o -; a file's suffix names its format", param_hint="'--format'")
    target = Path(output) if output else Path(("story" if file == STDIN else Path(file).stem) + ".svg")
    if not to_stdout and target.suffix.lower() not in draw_files.FORMATS:
        raise typer.BadParameter(f"'{target.suffix}': use {draw_files.SUFFIXES}", param_hint="'--output'")
    if why is not None and steps:
        raise typer.BadParameter(
            "--why highlights one state: leave out --steps (--at LINE picks the state)", param_hint="'--why'"
        )
    if not to_stdout:
        refuse_inputs_as_outputs({"--output" if output else "the picture (name it with -o)": target}, [file])
    if output is None and target.exists():
        usage_error(
            f"'{target}' exists, and tom draw replaces only the file -o names: "
            f"'-o {target}' replaces it, '-o OTHER.svg' writes another"
        )
    fallback = target.with_suffix(".dot")  # the DOT text, written there without Graphviz, unless it is read
    if names_an_input(fallback, [file]):
        fallback = target.with_suffix(".fallback.dot")
    try:
        lines = story_lines(file)
        if at is not None and at > len(lines):
            raise typer.BadParameter(f"the story has {len(lines)} lines", param_hint="'--at'")
        start, end = _story_at(source_name(file), lines, at)
        numbered = enumerate(lines[start:end], start=start + 1)
        replay = Replay.of_lines(source_name(file), numbered, Limits(max_worlds, timeout))
        snapshots = replay.steps() if steps else [replay.final()]
        if why is not None:
            path = highlight(snapshots[-1].state, replay.session, why, engines=DEFAULT_ENGINES)
            snapshots[-1] = replace(snapshots[-1], why=path)
        if kind is None:
            written = str(
                draw_files.write_drawing(
                    snapshots,
                    target,
                    steps=steps,
                    hide_observability=no_observability,
                    dpi=dpi,
                    fallback=fallback,
                )
            )
        else:
            data = draw_files.drawing_data(
                snapshots, kind, steps=steps, hide_observability=no_observability, dpi=dpi
            )
            _to_standard_output(data)
            written = "standard output"
    except MemoryError:  # a picture's states, and `dot`'s input, are held at once
        report(OUT_OF_MEMORY.at(source_name(file)))
        raise typer.Exit(1) from None
    except TomError as error:
        report(error if error.source else error.at(source_name(file)))  # (the picture's own refusals)
        raise typer.Exit(1) from None
    except graphviz.ExecutableNotFound:  # (only for SVG to standard output: a file gets the DOT text)
        report(
            TomError(f"cannot draw SVG: {draw_files.INSTALL_DOT}", hint="--format dot writes the DOT text")
        )
        raise typer.Exit(1) from None
    except draw_files.DotMissing as missing:
        typer.echo(
            printable_lines(f"error: {missing}")
            + f"\nwrote the DOT text to {printable(str(missing.written))} instead",
            err=True,
        )
        raise typer.Exit(1) from None
    typer.echo(f"wrote {printable(written)}", err=to_stdout)  # (stdout is the picture's, if it is `-`)
    for snapshot in snapshots:
        typer.echo(f"  {printable(snapshot.summary())}", err=to_stdout)
        if snapshot.why is not None:
            typer.echo(f"  {printable(f'{snapshot.why.question} {snapshot.why.say}')}", err=to_stdout)


def _stdout_format(chosen: str | None) -> str:
    """The format `-o -` writes: text only (DOT by default), since a terminal or pipe takes text."""
    from tomcli.interfaces.draw.files import FORMATS, TEXT_FORMATS

    kind = "dot" if chosen is None else chosen.lower().lstrip(".")
    if kind in TEXT_FORMATS:
        return kind
    if kind in FORMATS.values():
        raise typer.BadParameter(
            f"{kind.upper()} is binary: write it to a file (-o FILE.{kind}); standard output takes "
            f"{', '.join(TEXT_FORMATS)}",
            param_hint="'--format'",
        )
    raise typer.BadParameter(
        f"unknown format '{chosen}'; choose from {', '.join(TEXT_FORMATS)}", param_hint="'--format'"
    )


def _to_standard_output(data: bytes) -> None:
    sys.stdout.buffer.write(data)
    sys.stdout.flush()


def _story_at(source: str, lines: list[str], at: int | None) -> tuple[int, int]:
    """The lines (a range of indices) to draw up to line `at`: in a file of several stories (`---`
    between them, as `tom run` reads it), those of the story that line is in (at a `---`, the
    story it ends), by default the last one, said on stderr."""
    from tomcli.errors import printable
    from tomcli.interfaces.stories import story_ranges

    stories = story_ranges(lines)
    upto = len(lines) if at is None else at
    number, (start, end) = next((n, r) for n, r in enumerate(stories, start=1) if upto <= r[1] + 1)
    if len(stories) > 1:
        typer.echo(
            printable(
                f"{source}: the file holds {len(stories)} stories ('---' between them); drawing story "
                f"{number}, lines {start + 1}-{end} (--at LINE draws the story that line is in)"
            ),
            err=True,
        )
    return start, min(end, upto)
