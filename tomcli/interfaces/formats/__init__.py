"""Readers of benchmark files for `tom eval`: each format turns a file into `Example`s.

Formats are pluggable.  A reader is a function `(path, fields) -> Iterator[Example]`, registered
under its format's name by the `reader` decorator, in a module of this package listed in
`MODULES` (imported only when `tom eval` runs).  To add a format, e.g. Hi-ToM:

    # tomcli/interfaces/formats/hitom.py
    from tomcli.interfaces.formats import Example, reader

    @reader("hitom", open_containers=True, description="Hi-ToM's JSON stories")
    def read_hitom(path: str, fields: Fields) -> Iterator[Example]:
        ...  # yield one Example per question, its story as (file line, sentence) pairs

and add "hitom" to `MODULES`.  `open_containers` is the format's default for
`--containers` (the benchmarks assume that entering a room shows what its containers hold).
A reader raises `TomError` (with file, line and a hint) for a file it cannot read at all; a
record it cannot read (a bad JSON line, a bad CSV row) it yields as `unreadable(error, index)`
and reads on, so that `tom eval` counts that record as refused and scores the rest.
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field

from tomcli.errors import TomError
from tomcli.sources import split_lines

MODULES = ("tomi", "jsonl", "hitom", "csv")
LINE_NUMBER = re.compile(r"^\s*(\d+)\s+(?=\S)")  # bAbI's `1 Mila entered the den.`
UNREADABLE = "unreadable"  # the question type of a record a reader could not read


@dataclass(frozen=True)
class Example:
    """One benchmark question: its story, the gold answer, and where it stands in the file."""

    story: tuple[tuple[int, str], ...]  # (line in the file, sentence in the story language)
    question: str
    gold: str
    question_type: str
    source: str
    line: int  # the question's line in the file
    index: int  # the question's number in the file, from 1
    refusal: TomError | None = field(default=None, compare=False)  # why the record could not be read


def unreadable(error: TomError, index: int) -> Example:
    """A record the reader could not read, placed by `error`: `tom eval` counts it as refused."""
    return Example((), "", "", UNREADABLE, error.source or "", error.line or 0, index, error)


@dataclass(frozen=True)
class Fields:
    """Which field (JSON Lines) or column (CSV) holds each part of an example; other formats fix theirs."""

    story: str = "story"
    question: str = "question"
    answer: str = "answer"
    question_type: str = "question_type"


Reader = Callable[[str, Fields], Iterator[Example]]


@dataclass(frozen=True)
class Format:
    name: str
    reader: Reader
    open_containers: bool
    description: str
    fields: Fields = field(default_factory=Fields)

    def read(self, path: str) -> Iterator[Example]:
        return self.reader(path, self.fields)


def story_sentences(story: object) -> list[str]:
    """A story given as text (one sentence a line) or as a list, bAbI's line numbers left out."""
    lines: Iterable[object] = story if isinstance(story, list) else split_lines(str(story))
    sentences = (LINE_NUMBER.sub("", str(line)).strip() for line in lines)
    return [sentence for sentence in sentences if sentence]


FORMATS: dict[str, Format] = {}


def reader(name: str, *, open_containers: bool, description: str) -> Callable[[Reader], Reader]:
    """Register a reader for `tom eval NAME FILE...`."""

    def register(read: Reader) -> Reader:
        FORMATS[name] = Format(name, read, open_containers, description)
        return read

    return register


def formats() -> dict[str, Format]:
    """Every registered format, by name (imports the reader modules on first use)."""
    for module in MODULES:
        importlib.import_module(f"{__name__}.{module}")
    return FORMATS
