"""Scoring outcomes: the counts per question type, and the summary `tom eval` prints or writes."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import TextIO

from tomcli.interfaces.evaluate.evaluator import Outcome
from tomcli.interfaces.terminal import red

SHOWN_SHAPES = 20  # shapes of refused sentences listed in the summary


@dataclass(frozen=True)
class Score:
    """One question type's (or the total's) counts."""

    passed: int = 0
    refused: int = 0
    total: int = 0

    @property
    def failed(self) -> int:
        return self.total - self.passed - self.refused

    def plus(self, outcome: Outcome) -> Score:
        return Score(
            self.passed + outcome.passed, self.refused + (outcome.refusal is not None), self.total + 1
        )

    def to_json(self) -> dict:
        return {"passed": self.passed, "failed": self.failed, "refused": self.refused, "total": self.total}


def scores(outcomes: list[Outcome]) -> tuple[dict[str, Score], Score]:
    """The counts per question type, in sorted order, and in all."""
    by_type: dict[str, Score] = {}
    total = Score()
    for o in outcomes:
        kind = o.example.question_type
        by_type[kind] = by_type.get(kind, Score()).plus(o)
        total = total.plus(o)
    return dict(sorted(by_type.items())), total


def summary(
    outcomes: list[Outcome], shapes: Counter[str] | None = None, stream: TextIO | None = None
) -> list[str]:
    """Accuracy per question type, the total, the refused sentences by shape (if any), and the
    closing `N passed, N failed` (`, N refused` if any); `stream` is where it goes, for colour."""
    by_type, total = scores(outcomes)
    refusals = total.refused > 0
    width = max([len("question type"), *map(len, by_type)])
    refused_column = f"  {'refused':>7}" if refusals else ""
    lines = [f"{'question type':<{width}}  {'passed':>7}{refused_column}  {'total':>7}  accuracy"]
    for kind, score in [*by_type.items(), ("total", total)]:
        accuracy = f"{100 * score.passed / score.total:.1f}%" if score.total else "-"
        refused = f"  {score.refused:>7}" if refusals else ""
        lines.append(f"{kind:<{width}}  {score.passed:>7}{refused}  {score.total:>7}  {accuracy:>8}")
    if shapes:
        lines.append("refused sentences, by shape:")
        lines.extend(f'{count:>7} × "{shape}"' for shape, count in shapes.most_common(SHOWN_SHAPES))
        if len(shapes) > SHOWN_SHAPES:
            lines.append(f"  … and {len(shapes) - SHOWN_SHAPES} more shapes (--json lists every refusal)")
    failed = red(f"{total.failed} failed", stream) if total.failed else "0 failed"
    closing = f"{total.passed} passed, {failed}"
    if refusals:
        closing += f", {red(f'{total.refused} refused', stream)}"
    return [*lines, closing]


def summary_json(outcomes: list[Outcome], shapes: Counter[str], unreadable: list[str]) -> dict:
    """`--summary-json`: the counts per question type and in all, the refused shapes, unreadable files."""
    by_type, total = scores(outcomes)
    return {
        "types": {kind: score.to_json() for kind, score in by_type.items()},
        "total": total.to_json(),
        "refused_shapes": dict(shapes.most_common()),
        "unreadable_files": unreadable,
    }
