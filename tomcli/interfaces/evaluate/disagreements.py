"""`tom eval --disagreements`: each wrong or refused answer written as a story `tom check` replays.

The benchmark's data is not trusted to be story text: a field that would replay as something
else than eval scored (a line break adding a line, `---` splitting the story, `=>` or `#` moving
the expectation, an empty gold label) is not written as story; the disagreement is kept as
comments that say why, and every comment is `printable`, so no field starts a line of its own.
"""

from __future__ import annotations

from typing import TextIO

from tomcli.errors import printable
from tomcli.interfaces.evaluate.evaluator import Outcome
from tomcli.interfaces.formats import Example
from tomcli.interfaces.stories import STORY_BREAK
from tomcli.language.vocabulary import POLICY_SENTENCES

EXPECTS = "=>"
COMMENT = "#"


class Disagreements:
    """`--disagreements FILE`: each disagreement as a story of its own, with the settings it was
    scored under, ending `question => gold   # tom: answer`; `tom check FILE` replays them all."""

    def __init__(self, out: TextIO, open_containers: bool) -> None:
        self.out = out
        self.settings = (
            f"The containers are {'open' if open_containers else 'closed'}.",
            POLICY_SENTENCES["everyone"],  # what the evaluator assumes; the story's own sentence wins
        )
        self.written = 0

    def write(self, o: Outcome) -> None:
        example = o.example
        if self.written:
            self.out.write(f"{STORY_BREAK}\n")
        self._comment(f"{example.source}:{example.line}  question {example.index}  {example.question_type}")
        got = o.error.splitlines()[0] if o.error else o.say
        unsafe = not_replayable(example)
        if unsafe is None:
            for text in [*self.settings, *(text for _, text in example.story)]:
                self.out.write(f"{text}\n")
            self.out.write(f"{example.question} {EXPECTS} {example.gold}   {COMMENT} tom: {printable(got)}\n")
        else:
            self._comment(f"not replayed: {unsafe}, so its story would not replay as eval scored it")
            self._comment(f"question: {example.question}  gold: {example.gold!r}  tom: {got}")
        if o.because:
            self._comment(f"why: {o.because}")
        self.written += 1

    def _comment(self, text: str) -> None:
        self.out.write(f"{COMMENT} {printable(text)}\n")


def not_replayable(example: Example) -> str | None:
    """Why the example, written as story text, would replay differently; None if it would not."""
    for line, text in example.story:
        if _breaks_line(text) or text.strip() == STORY_BREAK or EXPECTS in text:
            return f"story line {line} has a line break, '{STORY_BREAK}' or '{EXPECTS}'"
    if _breaks_line(example.question) or EXPECTS in example.question or COMMENT in example.question:
        return f"the question has a line break, '{EXPECTS}' or '{COMMENT}'"
    gold = example.gold
    if not gold.strip() or _breaks_line(gold) or EXPECTS in gold or COMMENT in gold:
        return f"the gold label is empty or has a line break, '{EXPECTS}' or '{COMMENT}'"
    return None


def _breaks_line(text: str) -> bool:
    """Whether `text` would be read back as more than one line (`\\n`, `\\r`, U+2028, …)."""
    return bool(text) and text.splitlines() != [text]
