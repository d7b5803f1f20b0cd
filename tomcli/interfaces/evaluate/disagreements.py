"""`tom eval --disagreements`: each wrong or refused answer written as a story `tom check` replays."""

from __future__ import annotations

from typing import TextIO

from tomcli.interfaces.evaluate.evaluator import Outcome
from tomcli.interfaces.stories import STORY_BREAK
from tomcli.language.vocabulary import POLICY_SENTENCES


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
        e = self.out.write
        example = o.example
        if self.written:
            e(f"{STORY_BREAK}\n")
        e(f"# {example.source}:{example.line}  question {example.index}  {example.question_type}\n")
        for text in [*self.settings, *(text for _, text in example.story)]:
            e(f"{text}\n")
        got = o.error.splitlines()[0] if o.error else o.say
        e(f"{example.question} => {example.gold}   # tom: {got}\n")
        if o.because:
            e(f"# why: {o.because}\n")
        self.written += 1
