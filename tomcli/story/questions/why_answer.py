"""What `Why?` answers: the English, the decisive events it names, and the answer it explains."""

from __future__ import annotations

from dataclasses import dataclass

from tomcli.logic.formulas import Formula
from tomcli.story.explain.explanation import Because
from tomcli.story.questions.answer import Answer, Expectation


@dataclass(frozen=True)
class WhyAnswer:
    """A `Why …?` answered: not an `Answer` (it finds no value), but the events behind one.

    `text` says them in English; `because` are the records `tom run --json --explain` gives (line,
    sentence, seen, reason), oldest first.  `about` is the answer explained (`Why?` after a
    question), None for `Why does Sally believe …?`, whose premise is `formula` and `holds` whether
    it is true (if not, `text` says what the view does believe, and why).  `expected` and `passed`
    as on `Answer` (`=> "…"`).
    """

    text: str
    because: tuple[Because, ...]
    about: Answer | None
    formula: Formula
    holds: bool
    expected: Expectation | None = None
    passed: bool | None = None

    @property
    def say(self) -> str:
        """The English, as an `Answer` says it (so that a list of answers reads alike)."""
        return self.text
