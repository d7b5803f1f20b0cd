"""What a question's answer is: the query asked, what it found, and the sentence to say."""

from __future__ import annotations

from dataclasses import dataclass

from tomcli.logic.formulas import Formula

Value = bool | tuple[str, ...] | tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Answer:
    """A question answered: the query asked, what it found, and the sentence to say.

    `formula` is the model query (Definition 4) with names as the story spells them.
    `value` is its answer `formula^s`: yes or no for a formula with no variable, the sorted
    names found for one variable, or sorted tuples of names for several (a group's question: its
    agents' rows in the group's order).  `say` is the English sentence the robot says.
    `tomcli.story.render` shows a value as words or JSON.  `parts`: a group's question, each
    agent's own answer (what `Why?` explains).
    """

    formula: Formula
    value: Value
    say: str
    parts: tuple[Answer, ...] = ()
