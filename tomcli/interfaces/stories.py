"""Telling story files: the loops the commands and the shell share.

A file `tom run` and `tom check` read may hold several stories, each ended by a line `---`
(as `tom eval --disagreements` writes them): each is told from the start, on its own, and a
refused sentence ends only its own story.  A refused question ends nothing: asking changes no
belief, so the lines after it are told as if it had been answered.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from tomcli.errors import TomError
from tomcli.interfaces.speech.protocol import UNANSWERED
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.sources import STDIN, files_under, source_name, story_lines
from tomcli.story.lookalikes import as_warning
from tomcli.story.session import NO_LIMITS, Limits, Reply, Session

REFUSED = "refused"  # the kind of a record for a refused sentence, or a file that cannot be read
STORY_BREAK = "---"  # a line of its own between two stories of one file
# A line that reads as one question even where it does not parse: a question's first word, no
# sentence break, a question mark at the end (an expectation or a comment may follow).
QUESTION_LINE = re.compile(
    r"\s*(where|who|whom|whose|what|which|in which|is|are|does|do|did|will|would|why|has|have|can|how)"
    r"\b[^.?!#]*\?\s*(=>.*|#.*)?",
    re.IGNORECASE,
)
SENTENCE_BREAK = re.compile(r"(?<=[.!;])\s+")


@dataclass(frozen=True)
class Unanswered:
    """A line that got no answer: here a question refused, or not read after a refused sentence, a
    record for the sinks that keep records (`tom run --json`), never spoken (the error goes to
    stderr); `tom listen`'s apology is one it says aloud."""

    source: str
    line: int
    question: str
    error: str
    kind: str = UNANSWERED
    say: str = ""
    because: None = None

    def to_json(self) -> dict:
        return {
            "file": self.source,
            "line": self.line,
            "question": self.question,
            "say": self.say,
            "kind": self.kind,
            "error": self.error,
        }


@dataclass(frozen=True)
class Refusal:
    """A refused line: a sentence, which stops its story (`unread` lines of it, blank ones aside, not
    read), or a question, after which the story goes on; `unanswered`, the question lines it leaves
    without an answer."""

    error: TomError
    unread: int
    unanswered: tuple[Unanswered, ...] = ()
    sentence: bool = True  # a line that tells (not one that only asks)

    def records(self) -> tuple[Unanswered, ...]:
        """What `--json` says of it: the refused sentence (kind `refused`; a refused question is
        one of `unanswered`), then the question lines it leaves without an answer."""
        error = self.error
        if not self.sentence:
            return self.unanswered
        refused = _unanswered(error.source or "", (error.line or 1) - 1, error.text or "", error, REFUSED)
        return (refused, *self.unanswered)

    def render(self) -> str:
        if not self.unread:
            return self.error.render()
        lines = "line" if self.unread == 1 else "lines"
        return f"{self.error.render()}\n  {self.unread} more {lines} of this story not read"


def only_asks(text: str) -> bool:
    """Does the line only ask (so that refusing it leaves nothing for the lines after it to miss)?
    Its items are all questions, or, where it does not parse, it reads as one question."""
    try:
        items = parse_line(text)
    except TomError:
        return QUESTION_LINE.fullmatch(text) is not None
    return bool(items) and all(type(item) is ast.Asked for item in items)


def asks(text: str) -> bool:
    """Does the line ask something (alone or among sentences), so that `--json` owes it a record
    if it is not answered?  Where it does not parse: one of its sentences reads as a question."""
    try:
        items = parse_line(text)
    except TomError:
        return any(QUESTION_LINE.fullmatch(part) for part in SENTENCE_BREAK.split(text))
    return any(type(item) is ast.Asked for item in items)


def tell_lines(session: Session, source: str, lines: Iterable[str], first: int = 1) -> Iterator[Reply]:
    """Feed a file's lines (numbered from `first`) to a session, yielding its replies as they come;
    the first refused line stops it with a `TomError` placed in `source` at that line."""
    for number, text in enumerate(lines, start=first):
        try:
            replies = session.feed(text, number)
        except TomError as error:
            raise error.at(source, number, text) from None
        print_warnings(session, source)
        yield from replies


def tell_stories(session: Session, source: str, lines: Sequence[str]) -> Iterator[Reply]:
    """A file's lines told as `tom run` tells them, for what goes on with one story (`:load`,
    `--story`, `tomcli.load`): each story before the last to a session of its own with the same
    settings, the last one to `session`; the first refused line raises, as `tell_lines` does."""
    *earlier, (start, end) = story_ranges(lines)
    for before, stop in earlier:
        yield from tell_lines(replace(session), source, lines[before:stop], before + 1)
    yield from tell_lines(session, source, lines[start:end], start + 1)


def replay(
    path: str,
    open_containers: bool = False,
    trust: ast.TrustPolicy = ast.TrustPolicy.everyone,
    log_silence: bool = False,
    strict: bool = False,
    limits: Limits = NO_LIMITS,
    explain: bool = False,
    as_agent: str | None = None,
) -> Iterator[Reply | Refusal]:
    """Every answer of a story file (`-`: standard input), in order, each story of it told on its
    own; a refused line ends its story with a `Refusal`.  A file that cannot be read raises `TomError`.
    `log_silence`: announcements not made come as SILENT replies too (see `Session`); `strict`: a new
    name one typo away from a known one is refused (without it, warned of on stderr); `limits`: the
    bounds on a line's worlds and time (`--max-worlds`, `--timeout`); `explain`: each answer comes
    with its explanation (`--explain`); `as_agent`: answers as that agent believes them (`--as`)."""
    source = source_name(path)
    lines = story_lines(path)
    for start, end in story_ranges(lines):
        session = Session(
            source,
            open_containers=open_containers,
            trust=trust,
            log_silence=log_silence,
            strict=strict,
            limits=limits,
            explain=explain,
            as_agent=as_agent,
        )
        yield from _replies_of(session, lines, start, end)


def _replies_of(session: Session, lines: Sequence[str], start: int, end: int) -> Iterator[Reply | Refusal]:
    """The replies to the lines `start`…`end-1` of a file, told to `session`; a refused sentence
    ends them, a refused question does not."""
    for number in range(start, end):
        try:
            replies = session.feed(lines[number], number + 1)
            if session.warnings:
                print_warnings(session)
            if replies:
                yield from replies
        except TomError as error:
            placed = error.at(session.source, number + 1, lines[number])
            own = (_unanswered(session.source, number, lines[number], placed),)
            if only_asks(lines[number]):
                yield Refusal(placed, 0, own, sentence=False)
                continue
            rest = [
                (n, text) for n, text in enumerate(lines[number + 1 : end], start=number + 1) if text.strip()
            ]
            stopped = f"not read: the story stopped at its line {number + 1}, which was refused"
            unanswered = tuple(
                Unanswered(session.source, n + 1, text.strip(), stopped) for n, text in rest if asks(text)
            )
            yield Refusal(placed, len(rest), (*own, *unanswered) if asks(lines[number]) else unanswered)
            return


def _unanswered(source: str, index: int, text: str, error: TomError, kind: str = UNANSWERED) -> Unanswered:
    column = f", column {error.column}" if error.column else ""
    return Unanswered(source, index + 1, text.strip(), f"line {index + 1}{column}: {error.message}", kind)


def story_ranges(lines: Sequence[str]) -> list[tuple[int, int]]:
    """Each story's lines, as a range of indices, between the `---` lines (one story at least)."""
    ranges, start = [], 0
    for index, text in enumerate(lines):
        if text.strip() == STORY_BREAK:
            ranges.append((start, index))
            start = index + 1
    return [*ranges, (start, len(lines))]


def story_files(paths: list[str]) -> Iterator[str]:
    """Files as given, and every `.tom` file under a directory, in sorted order (a directory with
    none is passed on as it is, so that reading it reports the problem); what a directory's walk
    skipped (a pipe named `x.tom`, a folder that cannot be read) is warned of."""
    for path in paths:
        stories, skipped = files_under(path, ".tom") if path != STDIN and Path(path).is_dir() else ([], [])
        for note in skipped:
            print(f"warning: {note}", file=sys.stderr)
        if stories:
            yield from stories
        else:
            yield path


def report(error: TomError | Refusal) -> None:
    print(error.render(), file=sys.stderr)


def print_warnings(session: Session, source: str | None = None) -> None:
    """The warnings of the line told last, on stderr: new names that look like typos of known ones,
    the belief model passing `--max-worlds`."""
    for slip in session.warnings:
        print(as_warning(slip.at(source) if source else slip), file=sys.stderr)
