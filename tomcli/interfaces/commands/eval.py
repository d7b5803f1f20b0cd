"""`tom eval FORMAT FILE...`: answer every question of a benchmark file, score it against
the gold labels, per question type.

The formats (`tomi`, `jsonl`, …) are readers registered in `tomcli.interfaces.formats`;
that package's docstring says how to add one.  A story read once answers all of its
questions (ToMi repeats each story for six question types).  A story or question the
language cannot read is *refused*: counted apart from wrong answers, its first few errors
shown, and the refused sentences counted by shape at the end of the summary.
"""

from __future__ import annotations

import os
import sys
from contextlib import ExitStack
from dataclasses import replace
from pathlib import Path
from typing import Annotated

import typer

from tomcli.interfaces.commands.options import Containers, MaxWorldsOption, TimeoutOption
from tomcli.interfaces.evaluate.disagreements import Disagreements
from tomcli.interfaces.evaluate.evaluator import Evaluator
from tomcli.interfaces.evaluate.files import score_files
from tomcli.interfaces.evaluate.scoring import summary, summary_json
from tomcli.interfaces.formats import Fields
from tomcli.interfaces.outputs import atomic_output, refuse_inputs_as_outputs, usage_error
from tomcli.json_lines import json_text
from tomcli.logic.engines import MAX_WORLDS
from tomcli.sources import STDIN


def evaluate(
    format_name: Annotated[
        str, typer.Argument(metavar="FORMAT", help="tomi, jsonl (or a format added later).")
    ],
    files: Annotated[list[str], typer.Argument(help="Benchmark files in that format.")],
    json_out: Annotated[
        bool, typer.Option("--json", help="One JSON object per question on stdout (summary on stderr).")
    ] = False,
    disagreements: Annotated[
        Path | None,
        typer.Option(
            "--disagreements", metavar="FILE", help="Write each disagreement as a story `tom check` replays."
        ),
    ] = None,
    summary_file: Annotated[
        Path | None,
        typer.Option("--summary-json", metavar="FILE", help="Write the counts per question type as JSON."),
    ] = None,
    containers: Annotated[
        Containers | None,
        typer.Option("--containers", help="Override the format's default (the benchmarks assume open)."),
    ] = None,
    story_field: Annotated[
        str, typer.Option("--story-field", "--story-column", help="The story's JSON field or CSV column.")
    ] = Fields.story,
    question_field: Annotated[
        str, typer.Option("--question-field", "--question-column", help="The question's field or column.")
    ] = Fields.question,
    answer_field: Annotated[
        str, typer.Option("--answer-field", "--answer-column", help="The gold answer's field or column.")
    ] = Fields.answer,
    type_field: Annotated[
        str, typer.Option("--type-field", "--type-column", help="The question type's field or column.")
    ] = Fields.question_type,
    jobs: Annotated[
        int | None,
        typer.Option(
            "--jobs", "-j", min=1, help="Processes that answer at once (default, and at most: one per core)."
        ),
    ] = None,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
) -> None:
    """Answer every question of a benchmark file and score the answers against its gold labels."""
    from tomcli.interfaces.formats import formats
    from tomcli.story.session import Limits

    known = formats()
    if format_name not in known:
        usage_error(f"unknown format '{format_name}'; known: {', '.join(sorted(known))}")
    traces = [str(Path(path).with_suffix(".trace")) for path in files if path != STDIN]  # ToMi reads them
    refuse_inputs_as_outputs(
        {"--disagreements": disagreements, "--summary-json": summary_file}, [*files, *traces]
    )
    chosen = replace(known[format_name], fields=Fields(story_field, question_field, answer_field, type_field))
    open_containers = chosen.open_containers if containers is None else containers is Containers.open
    evaluator = Evaluator(open_containers, Limits(max_worlds, timeout))
    with ExitStack() as outputs:
        written = (
            Disagreements(
                outputs.enter_context(atomic_output(disagreements, "--disagreements")), open_containers
            )
            if disagreements
            else None
        )
        summary_out = (
            outputs.enter_context(atomic_output(summary_file, "--summary-json")) if summary_file else None
        )
        processes = jobs or os.cpu_count() or 1
        outcomes, unreadable = score_files(chosen, files, evaluator, processes, json_out, written)
        if summary_out is not None:
            summary_out.write(json_text(summary_json(outcomes, evaluator.shapes, unreadable)) + "\n")
    # After the files are written whole: a reader that stopped reading stdout costs none of them.
    stream = sys.stderr if json_out else sys.stdout
    print("\n".join(summary(outcomes, evaluator.shapes, stream)), file=stream)
    raise typer.Exit(0 if not unreadable and all(o.passed for o in outcomes) else 1)
