"""Small copies of the shared benchmark files, for the docs examples that evaluate whole splits.

A run of the suite evaluates the first stories of each ToMi split and a few Hi-ToM rows of every
question type, and checks the printed table by its shape (the same rows and columns, any counts);
the `thorough` profile runs the pages' commands on the whole files and checks every number.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.support.examples import PROFILE
from tomcli.interfaces.formats.hitom import question_type

WHOLE_BENCHMARKS = PROFILE == "thorough"  # else the tests that read a benchmark read a sample
whole_benchmark = pytest.mark.skipif(
    not WHOLE_BENCHMARKS, reason="reads a whole benchmark split: HYPOTHESIS_PROFILE=thorough runs it"
)

TOMI_STORIES = 100  # questions (each its own story) of ~6,000 a split: every question type is among them
HITOM_ROWS_A_TYPE = 2  # of 60 a type


def tomi_sample(text: str, trace: str | None) -> tuple[str, str | None]:
    """The first `TOMI_STORIES` stories (numbering restarts at 1 for each), and their trace lines
    (one per question)."""
    lines = text.splitlines(keepends=True)
    starts = [n for n, line in enumerate(lines) if line.startswith("1 ")]
    kept = lines[: starts[TOMI_STORIES]] if len(starts) > TOMI_STORIES else lines
    questions = sum("\t" in line for line in kept)
    return "".join(kept), None if trace is None else "".join(trace.splitlines(keepends=True)[:questions])


def hitom_sample(text: str) -> str:
    """The first `HITOM_ROWS_A_TYPE` rows of every question type, in the file's order."""
    rows = json.loads(text)["data"]
    seen: dict[str, int] = {}
    kept = []
    for row in rows:
        kind = question_type(row)
        seen[kind] = seen.get(kind, 0) + 1
        if seen[kind] <= HITOM_ROWS_A_TYPE:
            kept.append(row)
    return json.dumps({"data": kept})


def sample_of(path: Path, folder: Path) -> Path:
    """The sample of a ToMi split (with its trace) or a Hi-ToM file, written into `folder`."""
    target = folder / path.name
    folder.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".json":
        target.write_text(hitom_sample(path.read_text(encoding="utf-8")), encoding="utf-8")
        return target
    trace = path.with_suffix(".trace")
    whole_trace = trace.read_text(encoding="utf-8") if trace.is_file() else None
    text, kept_trace = tomi_sample(path.read_text(encoding="utf-8"), whole_trace)
    target.write_text(text, encoding="utf-8")
    if kept_trace is not None:
        target.with_suffix(".trace").write_text(kept_trace, encoding="utf-8")
    return target


def sampled_copy(shared: Path, into: Path) -> None:
    """`shared/data`'s ToMi and Hi-ToM files as samples in `into/data`; every other file linked."""
    for path in sorted(p for p in shared.rglob("*") if p.is_file()):
        target = into / path.relative_to(shared)
        benchmark = path.parent.name in ("tomi", "hitom") and path.suffix in (".txt", ".json", ".trace")
        if not benchmark:
            target.parent.mkdir(parents=True, exist_ok=True)
            target.symlink_to(path)
        elif path.suffix != ".trace":  # a trace is written with its split
            sample_of(path, target.parent)
