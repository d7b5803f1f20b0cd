"""Answering benchmark examples: each distinct story read once, its refusals counted by shape.

A story or question the language cannot read is *refused*: counted apart from wrong answers,
and the refused sentence counted by its shape (`tomcli.interfaces.shapes`).
"""

from __future__ import annotations

from collections import Counter, OrderedDict
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Generic, TypeVar

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example
from tomcli.language.vocabulary import answer
from tomcli.story.render import as_json

if TYPE_CHECKING:
    from tomcli.story.session import Limits, Session

Value = bool | tuple  # an answer's value: yes/no, or names
STORIES_KEPT = 64  # stories an evaluator keeps read; a file's questions of a story stand close together

Key = TypeVar("Key")
Kept = TypeVar("Kept")


class Bounded(OrderedDict[Key, Kept], Generic[Key, Kept]):
    """A dict that forgets its oldest entries past `size`, so that a long file's stories do not all stay."""

    def __init__(self, size: int) -> None:
        super().__init__()
        self.size = size

    def __setitem__(self, key: Key, value: Kept) -> None:
        super().__setitem__(key, value)
        if len(self) > self.size:
            self.popitem(last=False)


@dataclass(frozen=True)
class Outcome:
    """A benchmark question answered, or the reason it could not be (it was refused)."""

    example: Example
    answer: Value | None  # None when the story or question could not be read
    say: str
    passed: bool
    refusal: TomError | None = None
    because: str = ""  # a wrong answer's explanation (`Why?`), for `--disagreements`

    @property
    def error(self) -> str | None:
        return None if self.refusal is None else self.refusal.render()

    def to_json(self) -> dict:
        e = self.example
        record = {
            "file": e.source,
            "line": e.line,
            "index": e.index,
            "type": e.question_type,
            "question": e.question,
            "gold": e.gold,
            "answer": None if self.answer is None else as_json(self.answer),
            "say": self.say,
            "passed": self.passed,
        }
        if self.refusal is not None:
            record["error"] = self.error
            record["error_line"] = self.refusal.line
            record["error_column"] = self.refusal.column
        return record


def gold_expected(gold: str) -> bool | tuple[tuple[str, ...], ...]:
    """A gold label read as an expectation (`=> …`): yes/no, nowhere, or names."""
    meaning = answer(gold.strip())
    if meaning is not None:
        return meaning
    return tuple((name.strip(),) for name in gold.split(",") if name.strip())


@dataclass
class Evaluator:
    """Answers examples, reading each distinct story once; counts the refused sentences by shape.

    A story's answers do not depend on the numbers of its lines, so a story told again on other
    lines (ToMi repeats each story for its six questions) is not read again for an answer that
    passes.  An answer that fails or is refused is given from the story read on its own lines,
    since its explanation and its error cite them."""

    open_containers: bool
    limits: Limits | None = None  # what one line may cost (`--max-worlds`, `--timeout`; None: the defaults)
    shapes: Counter[str] = field(default_factory=Counter)  # one count per refused story or question
    _stories: Bounded[tuple, Session | TomError] = field(default_factory=lambda: Bounded(STORIES_KEPT))
    _told: Bounded[tuple, Session] = field(default_factory=lambda: Bounded(STORIES_KEPT))  # by sentences

    def outcome(self, example: Example) -> Outcome:
        if example.refusal is None and (example.source, example.story) not in self._stories:
            told = self._told.get(story_text(example))
            if told is not None:
                outcome = _answer(example, told, Counter())
                if outcome.passed:
                    return outcome
        session = example.refusal or self._session(example)
        outcome = _answer(example, session, self.shapes)
        if outcome.passed or isinstance(session, TomError) or outcome.refusal is not None:
            return outcome
        return replace(outcome, because=_because(session, example))

    def _session(self, example: Example) -> Session | TomError:
        from tomcli.story.session import NO_LIMITS, Session

        key = (example.source, example.story)
        if key not in self._stories:
            session = Session(
                example.source, open_containers=self.open_containers, limits=self.limits or NO_LIMITS
            )
            try:
                for number, text in example.story:
                    session.feed(text, number)
                self._stories[key] = session
                self._told.setdefault(story_text(example), session)
            except TomError as error:
                self.shapes[_shape(error, session)] += 1
                self._stories[key] = error
        return self._stories[key]


def _answer(example: Example, session: Session | TomError, shapes: Counter[str]) -> Outcome:
    """The answer from that session, unexplained; a refused question's shape is counted in `shapes`."""
    from tomcli.story.session import matches

    if isinstance(session, TomError):
        return Outcome(example, None, "", False, session)
    try:
        replies = session.feed(example.question, example.line)
    except TomError as error:
        shapes[_shape(error, session)] += 1
        return Outcome(example, None, "", False, error)
    if len(replies) != 1:
        several = TomError(
            "not one question",
            source=example.source,
            line=example.line,
            text=example.question,
            hint="a benchmark question is one question",
        )
        return Outcome(example, None, "", False, several)
    answer = replies[0].answer
    return Outcome(example, answer.value, answer.say, matches(answer.value, gold_expected(example.gold)))


def _shape(error: TomError, session: Session) -> str:
    """The shape of the sentence refused with `error`, counted in the summary."""
    from tomcli.interfaces.shapes import refused_sentence, sentence_shape

    return sentence_shape(refused_sentence(error), session.story.world)


def story_text(example: Example) -> tuple:
    """The example's story as its file and sentences, whatever lines they are on."""
    return (example.source, tuple(text for _, text in example.story))


def _because(session: Session, example: Example) -> str:
    """Why the question just answered got its answer (empty if it cannot be explained)."""
    try:
        (why,) = session.feed("Why?", example.line)
    except TomError:  # the answer rests on no belief about where something is (a yes/no about sight)
        return ""
    return why.say if why.because is not None and why.because.available else ""
