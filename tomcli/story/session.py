"""A story told line by line: what `tom run`, `tom check`, the shell and `tom listen` share.

A line is taken whole or not at all: if any item of it is refused, the story is rebuilt
from the lines accepted before it, so bad input never loses the story so far.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.engines import ViewEngine
from tomcli.story.announcements import announce
from tomcli.story.names import name_key
from tomcli.story.questions import Answer, ask
from tomcli.story.render import as_json
from tomcli.story.story import EngineFactory, Story


@dataclass(frozen=True)
class Reply:
    """One question answered, where it was asked, and what the story expected."""

    source: str
    line: int
    question: str
    answer: Answer
    expected: ast.Expected | None = None
    kind: str = "answer"  # or "announcement" (Section 6.3), which the robot says unasked

    @property
    def say(self) -> str:
        return self.answer.say

    @property
    def passed(self) -> bool | None:
        return None if self.expected is None else matches(self.answer.value, self.expected)

    def to_json(self) -> dict:
        record = {
            "file": self.source,
            "line": self.line,
            "question": self.question,
            "formula": str(self.answer.formula),
            "answer": as_json(self.answer.value),
            "say": self.answer.say,
        }
        if self.expected is not None:
            record["expected"] = as_json(
                sorted(self.expected) if isinstance(self.expected, tuple) else self.expected
            )
            record["passed"] = self.passed
        if self.kind != "answer":
            record["kind"] = self.kind
        return record


def matches(value: object, expected: ast.Expected) -> bool:
    """Compare an answer with an expectation, names compared however they are spelled."""
    if isinstance(expected, bool) or isinstance(value, bool):
        return value == expected
    got = {tuple(map(name_key, v)) if isinstance(v, tuple) else (name_key(v),) for v in value}  # type: ignore[union-attr]
    want = {tuple(map(name_key, e)) for e in expected}
    return got == want


@dataclass
class Session:
    """The story so far and the lines that built it."""

    source: str = "<stdin>"
    engine: EngineFactory = ViewEngine
    story: Story = field(init=False)
    accepted: list[tuple[int, str]] = field(default_factory=list)
    speaker: str | None = None  # who says an intent that names nobody ("I have come to pick up …")
    open_containers: bool = False  # `--containers open`; the story's own setting sentence wins
    trust: ast.TrustPolicy = ast.TrustPolicy.everyone  # `--trust`; the story's `Agents trust …` wins

    def __post_init__(self) -> None:
        self.story = self._new_story()

    def _new_story(self) -> Story:
        story = Story(self.engine, self.open_containers)
        story.conversation.policy = self.trust
        return story

    def feed(self, text: str, line: int | None = None) -> list[Reply]:
        """Tell or ask everything on one line; raise `TomError` (placed) and change nothing."""
        line = line if line is not None else len(self.accepted) + 1
        try:
            items = parse_line(text)
        except TomError as error:
            raise error.at(self.source, line, text) from None
        replies: list[Reply] = []
        told = False
        try:
            for item in items:
                if isinstance(item, ast.Asked):
                    question = _question_text(text, item.span)
                    replies.append(
                        Reply(self.source, line, question, ask(self.story, item.question), item.expected)
                    )
                elif isinstance(item, ast.Announcing):
                    trigger = _question_text(text, item.span)
                    replies.extend(
                        Reply(self.source, line, trigger, said, kind="announcement")
                        for said in announce(self.story, item, self.speaker)
                    )
                else:
                    told = True
                    self.story.tell(item)
        except TomError as error:
            if told:
                self.rebuild()
            raise error.at(self.source, line, text) from None
        except RecursionError:
            if told:
                self.rebuild()
            raise TomError(
                "this question nests too deeply to answer",
                column=1,
                source=self.source,
                line=line,
                text=text,
                hint="ask it in smaller steps",
            ) from None
        if told:
            self.accepted.append((line, text))
        return replies

    def rebuild(self, lines: list[tuple[int, str]] | None = None) -> None:
        """Replay accepted story lines (questions are not asked again)."""
        self.accepted = list(self.accepted if lines is None else lines)
        self.story = self._new_story()
        for _, text in self.accepted:
            for item in parse_line(text):
                if isinstance(item, ast.Statement):
                    self.story.tell(item)


def _question_text(text: str, span: ast.Span) -> str:
    """The question as written, with closing parentheses and its "?" (which the grammar drops)."""
    end = span[1] - 1
    while end < len(text) and text[end] in ") \t":
        end += 1
    question = text[span[0] - 1 : end].strip()
    return question + "?" if text[end : end + 1] == "?" else question


def read_lines(path: str) -> list[str]:
    """A story file's lines; refuses missing files, non-UTF-8 and NUL bytes with a position."""
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise TomError(
            f"cannot open '{path}': no such file",
            source=path,
            hint="check the path; '-' reads the story from standard input",
        ) from None
    except IsADirectoryError:
        raise TomError(
            f"'{path}' is a directory with no .tom files under it"
            if not any(Path(path).rglob("*.tom"))
            else f"'{path}' is a directory",
            source=path,
            hint="'tom check DIR' checks every .tom file under a directory; give 'tom run' files",
        ) from None
    except OSError as error:
        raise TomError(f"cannot read '{path}': {error.strerror}", source=path) from None
    return decode_lines(data, path)


def decode_lines(data: bytes, source: str) -> list[str]:
    nul = data.find(b"\0")
    if nul >= 0:
        line, column = _position(data, nul)
        raise TomError(
            "the file contains a NUL byte",
            column=column,
            source=source,
            line=line,
            hint="is this a binary file? stories are plain UTF-8 text",
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line, column = _position(data, error.start)
        raise TomError(
            f"the file is not valid UTF-8 (byte 0x{data[error.start]:02x})",
            column=column,
            source=source,
            line=line,
            hint="save the story as UTF-8 text",
        ) from None
    return text.removeprefix("\ufeff").splitlines()


def _position(data: bytes, offset: int) -> tuple[int, int]:
    before = data[:offset]
    line = before.count(b"\n") + 1
    column = len(before) - (before.rfind(b"\n") + 1) + 1
    return line, column
