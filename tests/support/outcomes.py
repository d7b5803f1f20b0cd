"""Benchmark outcomes made from one short story: one that passes, one that fails, one refused."""

from __future__ import annotations

from tomcli.interfaces.evaluate.evaluator import Evaluator, Outcome
from tomcli.interfaces.formats import Example

STORY = (
    (1, "Mila and Amelia entered the den."),
    (2, "The apple is in the box."),
    (3, "Amelia exited the den."),
)
STORY += ((4, "Mila moved the apple to the basket."),)
QUESTION = "Where does Amelia think the apple is?"


def example(gold: str, question: str = QUESTION, kind: str = "first_order", index: int = 1) -> Example:
    """The story's question with `gold` as its answer, on line 5 of `bench.txt`."""
    return Example(STORY, question, gold, kind, "bench.txt", 5, index)


def outcome(
    gold: str = "box", question: str = QUESTION, kind: str = "first_order", index: int = 1
) -> Outcome:
    return Evaluator(open_containers=True).outcome(example(gold, question, kind, index))


def mixed() -> list[Outcome]:
    """A pass and a failure of one type, and a refusal of another."""
    return [
        outcome("box"),
        outcome("basket", index=2),
        outcome("box", "Where does Amelia glorp the apple?", kind="reality", index=3),
    ]
