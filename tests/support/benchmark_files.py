"""Benchmark files for the reader tests: a numbered story, its question, and what each example scored."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from tomcli.interfaces.evaluate.evaluator import Evaluator
from tomcli.interfaces.formats import Fields, formats

NUMBERED = "1 Mila entered the den.\n2 Amelia entered the den.\n3 The apple is in the box now.\n"
NUMBERED += "4 Amelia exited the den.\n5 Mila moved the apple to the basket."
QUESTION = "Where does Amelia think the apple is?"


def passed(name: str, path: Path, fields: Fields | None = None) -> list[bool]:
    chosen = formats()[name]
    if fields is not None:
        chosen = replace(chosen, fields=fields)
    evaluator = Evaluator(open_containers=True)
    return [evaluator.outcome(example).passed for example in chosen.read(str(path))]
