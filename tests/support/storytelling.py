"""Test helpers: tell a story as text and ask it questions."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.engines import preferring
from tomcli.story.session import Session

# `Sally saw Sally put …`: an explanation says `Sally put …` where the one who saw it is the actor.
SAW_ONESELF = re.compile(r"\b(\w+) saw \1\b")
ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
SHARED = ROOT.parent / "shared"


# A file of two stories, as `tom eval --disagreements` writes them: the second knows nothing of the first.
TWO_STORIES = """\
Sally and Anne are in the room.
Sally puts the marble in the basket.
Where is the marble? => basket
---
Bob and Ann are in the room.
Bob puts the cube in the box.
Where is the cube? => box
"""


def tell(text: str, engine: str | None = None) -> Session:
    """A session that has been told every line of `text` (preferring the engine of that name)."""
    session = Session("<test>") if engine is None else Session("<test>", preferring(engine))
    for number, line in enumerate(text.strip().splitlines(), start=1):
        session.feed(line, number)
    return session


def told(text: str, open_containers: bool = False, explain: bool = False) -> Session:
    """A session told every line of `text`, each line stripped (stories indented in a test's source)."""
    session = Session("<test>", open_containers=open_containers, explain=explain)
    for number, line in enumerate(text.strip().splitlines(), start=1):
        session.feed(line.strip(), number)
    return session


def say(session: Session, question: str) -> str:
    """What the session says to one question (or `Why?`)."""
    (reply,) = session.feed(question)
    return reply.say


def answer(session: Session, question: str):
    """The answer value of one question."""
    (reply,) = session.feed(question)
    return reply.answer.value


@pytest.fixture
def sally_anne() -> Session:
    return tell((SCENARIOS / "sally_anne.tom").read_text())


def one(text: str):
    """The one item a line parses to."""
    (item,) = parse_line(text)
    return item


def question(text: str) -> ast.Question:
    """The question a line asks."""
    item = one(text)
    assert isinstance(item, ast.Asked)
    return item.question
