"""A story told line by line: what `tom run`, `tom check`, the shell and `tom listen` share.

A line is taken whole or not at all: if any item of it is refused, the story takes back
the sentences of the line told before it, so bad input never loses the story so far.
"""

from __future__ import annotations

import re
import signal
import threading
from array import array
from bisect import bisect_right
from collections.abc import Iterator
from contextlib import AbstractContextManager, contextmanager, nullcontext
from dataclasses import dataclass, field
from typing import cast

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.engines import DEFAULT_ENGINES, MAX_WORLDS, ModelTooLarge
from tomcli.story import pronouns
from tomcli.story.announcements import SILENT, Silence, announce, silence
from tomcli.story.explain.explanation import Explanation, Grounds, Placing, clock_from_history
from tomcli.story.explain.view import clock
from tomcli.story.mind import announce_as, ask_as, own_explanation
from tomcli.story.names import name_key
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.registry import ask, rests_on
from tomcli.story.questions.why import announced, explain_all, why
from tomcli.story.render import Shown, as_json
from tomcli.story.story import Story


@dataclass(frozen=True)
class Reply:
    """One question answered, where it was asked, and what the story expected."""

    source: str
    line: int
    question: str
    answer: Answer
    expected: ast.Expected | None = None
    kind: str = "answer"  # or "announcement" (Section 6.3), which the robot says unasked, or SILENT
    reason: str | None = None  # why a SILENT announcement was not made
    because: Explanation | None = None  # the events that decided it (`Why?`, `--explain`)
    say_because: bool = False  # `--explain`: the answer is said with its explanation after it

    @classmethod
    def silent(cls, source: str, line: int, trigger: str, quiet: Silence) -> Reply:
        """An announcement the robot chose not to make, with the reason (for logs)."""
        return cls(source, line, trigger, Answer(quiet.formula, (), ""), kind=SILENT, reason=quiet.reason)

    @property
    def say(self) -> str:
        if self.say_because and self.because is not None:
            return f"{self.answer.say} {self.because.say}"
        return self.answer.say

    @property
    def passed(self) -> bool | None:
        if isinstance(self.expected, ast.Said):
            return self.answer.say == self.expected.text
        return None if self.expected is None else matches(self.answer.value, self.expected)

    def to_json(self) -> dict:
        record = {
            "file": self.source,
            "line": self.line,
            "question": self.question,
            "formula": self.answer.query,
            "answer": as_json(self.answer.value),
            "say": self.answer.say,
        }
        if isinstance(self.expected, ast.Said):
            record["expected"], record["passed"] = self.expected.text, self.passed
        elif self.expected is not None:
            record["expected"] = as_json(
                sorted(self.expected) if isinstance(self.expected, tuple) else self.expected
            )
            record["passed"] = self.passed
        if self.because is not None:
            record["because"] = [event.to_json() for event in self.because.because]
        if self.answer.knows is not None:
            record["knows"] = self.answer.knows
        if self.kind != "answer":
            record["kind"] = self.kind
        if self.reason is not None:
            record["reason"] = self.reason
        return record


def matches(value: Shown, expected: bool | tuple[tuple[str, ...], ...]) -> bool:
    """Compare an answer with an expectation, names compared however they are spelled."""
    if isinstance(expected, bool) or isinstance(value, bool):
        return value == expected
    got = {tuple(map(name_key, v)) if isinstance(v, tuple) else (name_key(v),) for v in value}
    want = {tuple(map(name_key, e)) for e in expected}
    return got == want


@dataclass(frozen=True)
class Limits:
    """What one line may cost: a sentence or question past either is refused, the story kept."""

    max_worlds: int = MAX_WORLDS  # worlds the belief engine may hold (`--max-worlds`)
    timeout: float | None = None  # seconds a line may take (`--timeout`; None: no limit)


NO_LIMITS = Limits()  # the defaults: the bound on worlds, and no time limit
# The items that ask (`ast.Announcing` is the last two), as a set of types: `isinstance` against
# node classes, whose metaclass is `NodeType`, takes Python's slow path, and this runs every line.
QUESTIONS = frozenset({ast.Asked, ast.Intent, ast.Reach})


@dataclass
class Session:
    """The story so far and the lines that built it."""

    source: str = "<stdin>"
    engines: tuple[str, ...] = DEFAULT_ENGINES
    speaker: str | None = None  # who says an intent that names nobody ("I have come to pick up …")
    open_containers: bool = False  # `--containers open`; the story's own setting sentence wins
    trust: ast.TrustPolicy = ast.TrustPolicy.everyone  # `--trust`; the story's `Agents trust …` wins
    log_silence: bool = False  # also reply SILENT, with the reason, to an announcement not made (for logs)
    strict: bool = False  # `--strict`: a new name one slip from a known one is an error, not a warning
    limits: Limits = NO_LIMITS  # `--max-worlds`, `--timeout`
    explain: bool = False  # `--explain`: every answer that can be explained gets its explanation
    as_agent: str | None = None  # `--as`: answer as this agent believes (`tomcli.story.mind`)
    sees_everything: bool = False  # … an agent that observes every event, unseen: the narrator's answers
    story: Story = field(init=False)
    last: tuple[Grounds, ...] = field(init=False, default=())  # what the last answer or
    # announcement rests on, one target per object (`Why?`)
    warnings: tuple[TomError, ...] = field(init=False, default=())  # the last line's, placed (`as_warning`)
    _numbers: array = field(init=False, default_factory=lambda: array("l"))  # of the lines told (`accepted`)
    _texts: list[str] = field(init=False, default_factory=list)
    _marks: list[int] = field(init=False, default_factory=list)  # the story's mark before each
    _clock: list[int] = field(init=False, default_factory=list)  # per sentence told, `clock` after it

    def __post_init__(self) -> None:
        agent = frozenset({self.as_agent}) if self.as_agent else frozenset()
        self.story = Story(
            self.engines,
            self.open_containers,
            self.trust,
            strict=self.strict,
            doubters=agent,
            all_seeing=agent if self.sees_everything else frozenset(),
        )
        self.story.max_worlds = self.limits.max_worlds

    def feed(self, text: str, line: int | None = None) -> list[Reply]:
        """Tell or ask everything on one line; raise `TomError` (placed) and change nothing."""
        line = line if line is not None else len(self._texts) + 1
        try:
            items = parse_line(text)
        except TomError as error:
            raise error.at(self.source, line, text) from None
        replies: list[Reply] = []
        self.warnings = ()
        mark, clocks = self.story.mark(), len(self._clock)  # (`_clock` grows by each sentence told)
        try:
            if self.limits.timeout:
                with time_limit(self.limits.timeout):
                    slips = self._feed_items(line, text, mark, items, replies)
            else:  # (as `time_limit(None)` would, without its cost on every line)
                slips = self._feed_items(line, text, mark, items, replies)
        except TomError as error:
            self._rollback_story(mark)
            raise error.at(self.source, line, text) from None
        except (RecursionError, ModelTooLarge, LineTimeout, MemoryError) as error:
            self._rollback_story(mark)
            message, hint = _refusal(error, self.limits.timeout)
            raise TomError(message, column=1, source=self.source, line=line, text=text, hint=hint) from None
        if slips:
            self.warnings = tuple(warning.at(self.source, line, text) for warning in slips)
        if len(self._clock) > clocks:  # the line told something
            self._numbers.append(line)
            self._texts.append(text)
            self._marks.append(mark)
        return replies

    def _feed_items(
        self, line: int, text: str, mark: int, items: tuple[ast.Item, ...], replies: list[Reply]
    ) -> tuple[TomError, ...]:
        """Tell or ask the line's items in order, collecting the replies; return the slips of names."""
        slips: tuple[TomError, ...] = ()
        story, times = self.story, self._clock
        for item in items:
            if type(item) is ast.Referring:  # `She leaves.`: read with the agent the sentence before names
                item = pronouns.resolved(item, story)
            if type(item) not in QUESTIONS:  # a sentence of the story, as most items are
                retold = story.retold
                told = story.tell(cast("ast.Statement", item))
                if told:
                    slips += told
                if story.retold == retold:
                    times.append(clock(story))
                else:  # read again (a container's room, a room's name read as a container): anew
                    times[:] = clock_from_history(story)
            elif isinstance(item, ast.Asked):
                replies.append(self._ask(line, text, mark, item))
            else:
                announcing = cast("ast.Announcing", item)
                replies.extend(self._announce(line, _question_text(text, announcing.span), announcing))
        return slips

    @property
    def accepted(self) -> list[tuple[int, str]]:
        """(number, text) of each line told, in order (kept as a number and a text: a tuple a line
        would keep the garbage collector busy on long stories)."""
        return list(zip(self._numbers, self._texts, strict=True))

    def _ask(self, line: int, text: str, mark: int, item: ast.Asked) -> Reply:
        """Answer a question (a `Why …?` from the engine's records), with its explanation if asked for."""
        question = _question_text(text, item.span)
        placing = self._placing(line, text, mark)
        self.story.new_question()
        if isinstance(item.question, ast.Why):
            explained = why(self.story, item.question, self.last, placing, self._clock)
            said, because = explained.say, explained.explanation
            if self.as_agent is not None and because is not None:  # what the agent itself saw
                own = own_explanation(self.story, self.as_agent, because, placing)
                said, because = (said if own is because else own.say), own
            answer = Answer(explained.formula, explained.holds, said)
            return Reply(self.source, line, question, answer, item.expected, because=because)
        if self.as_agent is not None:
            answer, self.last = ask_as(self.story, self.as_agent, item.question)
        else:
            answer = ask(self.story, item.question)
            self.last = rests_on(self.story, item.question, answer)
        if not (self.explain and self.last):
            return Reply(self.source, line, question, answer, item.expected)
        because = explain_all(self.story, self.last, placing, self._clock)
        if self.as_agent is not None:
            because = own_explanation(self.story, self.as_agent, because, placing)
        return Reply(self.source, line, question, answer, item.expected, because=because, say_because=True)

    def _placing(self, line: int, text: str, mark: int) -> Placing:
        """Each sentence's line number and line text (those from `mark` on are on the line being fed)."""

        def place(statement: int) -> tuple[int, str]:
            if statement >= mark:
                return line, text
            told = bisect_right(self._marks, statement) - 1
            return self._numbers[told], self._texts[told]

        return place

    def _announce(self, line: int, trigger: str, item: ast.Announcing) -> list[Reply]:
        """What the robot announces to an intent or a reach, or a SILENT reply saying why not."""
        self.story.new_question()
        if self.as_agent is not None:
            said = announce_as(self.story, self.as_agent, item, self.speaker)
        else:
            said = announce(self.story, item, self.speaker)
        if said:
            targets = (announced(self.story, answer.formula, answer.value) for answer in said)
            self.last = tuple(target for target in targets if target)
        if said or not self.log_silence:
            return [Reply(self.source, line, trigger, answer, kind="announcement") for answer in said]
        return [Reply.silent(self.source, line, trigger, silence(self.story, item, self.speaker))]

    def mark(self) -> int:
        """A point to come back to with `rollback`: the number of lines accepted."""
        return len(self._texts)

    def rollback(self, mark: int) -> None:
        """Take back every line accepted since `mark` (`rollback(mark() - 1)` undoes the last)."""
        if mark < len(self._texts):
            self._rollback_story(self._marks[mark])
            del self._numbers[mark:], self._texts[mark:], self._marks[mark:]

    def _rollback_story(self, mark: int) -> None:
        self.story.rollback(mark)
        del self._clock[mark:]


class LineTimeout(Exception):
    """A line ran past the session's `timeout` (raised by the alarm, caught by `feed`)."""


def _refusal(error: Exception, timeout: float | None) -> tuple[str, str]:
    """What a line that ran out of room (stack, the regression bound, time, memory) is told, and a hint."""
    if isinstance(error, RecursionError):
        return "this question nests too deeply to answer", "ask it in smaller steps"
    if isinstance(error, ModelTooLarge):  # a question past the regression's bound (`GeneralEngine`)
        return (
            f"this question is too large to answer: {error}",
            "the story so far is intact; raise --max-worlds, so that the model is built further",
        )
    if isinstance(error, LineTimeout):
        return (
            f"this line took longer than {timeout:g} s: it was not taken",
            "the story so far is intact; raise --timeout",
        )
    return (
        "this line needs more memory than there is: it was not taken",
        "the story so far is intact; try --max-worlds lower",
    )


def time_limit(seconds: float | None) -> AbstractContextManager[None]:
    """Raise `LineTimeout` in the block after `seconds` (on the main thread, where signals
    arrive; elsewhere, or with no limit, the block runs unbounded)."""
    if not seconds or threading.current_thread() is not threading.main_thread():
        return _UNBOUNDED
    return _alarm(seconds)


_UNBOUNDED = nullcontext()  # reusable: it does nothing


@contextmanager
def refused_past(seconds: float | None, what: str, hint: str) -> Iterator[None]:
    """The block, refused (`TomError`: "`what` took longer than …") once it has run `seconds`
    (None: unbounded): for work a line's bound does not cover, such as merging a model's worlds
    for a picture.  Not for a block that feeds lines: their own alarms would cancel this one."""
    try:
        with time_limit(seconds):
            yield
    except LineTimeout:
        raise TomError(f"{what} took longer than {seconds:g} s", hint=hint) from None


@contextmanager
def _alarm(seconds: float) -> Iterator[None]:
    def expire(signum: int, frame: object) -> None:
        raise LineTimeout

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _question_text(text: str, span: ast.Span) -> str:
    """The question as written, with its parentheses and its "?" (which the grammar drops): the
    span is widened over parentheses on both sides, then trimmed to those that pair up."""
    start, end = span[0] - 1, span[1] - 1
    while start > 0 and text[start - 1] in "( \t":
        start -= 1
    while end < len(text) and text[end] in ") \t":
        end += 1
    question = text[start:end].strip()
    while question.startswith("(") and question.count("(") > question.count(")"):
        question = question[1:].lstrip()
    while question.endswith(")") and question.count(")") > question.count("("):
        question = question[:-1].rstrip()
    ignored = _TRAILING_WORDS.match(text, end)  # `… the potato now?`: words the grammar ignores
    if ignored:
        return f"{question} {ignored[1] or ''}".rstrip() + "?"
    return question


# Words the grammar reads and ignores after a question's last name (`now`, `still`), up to its "?".
_TRAILING_WORDS = re.compile(r"\s*([A-Za-z][A-Za-z ,]*?)?\s*\?")
