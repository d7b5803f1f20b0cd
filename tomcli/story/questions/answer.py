"""What a question's answer is: the query asked, what it found, and the sentence to say."""

from __future__ import annotations

from dataclasses import dataclass

from tomcli.logic.formulas import Formula
from tomcli.story.explain.explanation import Because

Value = bool | tuple[str, ...] | tuple[tuple[str, ...], ...]
Expectation = bool | tuple[str, ...] | tuple[tuple[str, ...], ...] | str  # (a str: the English expected)


@dataclass(frozen=True)
class Answer:
    """A question answered: the query asked, what it found, and the sentence to say.

    `formula` is the model query (Definition 4) with names as the story spells them.
    `value` is its answer `formula^s`: yes or no for a formula with no variable, the sorted
    names found for one variable, or sorted tuples of names for several (a group's question: its
    agents' rows in the group's order).  `say` is the English sentence the robot says.
    `tomcli.story.render` shows a value as words or JSON.  `parts`: a group's question, each
    agent's own answer (what `Why?` explains).

    `expected` and `passed`: a question told with an expectation (`=> box`, `=> "The …"`), what it
    expected (as `value` is written, or the English) and whether the answer met it; None without one.
    `because`: an answer explained (`--explain`), its decisive events, oldest first; None if not.
    `knows`: an answer from an agent's own point of view (`tomcli.story.mind`), whether the agent
    knows it (true in every world it considers) rather than only believes it; None from the narrator's.
    """

    formula: Formula
    value: Value
    say: str
    parts: tuple[Answer, ...] = ()
    expected: Expectation | None = None
    passed: bool | None = None
    because: tuple[Because, ...] | None = None
    knows: bool | None = None

    @property
    def query(self) -> str:
        """The query as one line would ask it: for a group's question, each agent's own query, with
        `;` between them (sentences of one line), since its `B_x …` would ask every agent."""
        return "; ".join(part.query for part in self.parts) if self.parts else str(self.formula)
