"""The parser: `grammar/tom.lark`, built once with its Transformer (`transformer.py`), and
`parse_line`, which reads a story's lines (each shape once, `shapes.py`)."""

from __future__ import annotations

from functools import cache, lru_cache
from typing import cast

from lark import Lark
from lark.exceptions import UnexpectedInput

from tomcli.errors import TomError
from tomcli.language import ast, vocabulary
from tomcli.language.grammar_cache import grammar_cache_path
from tomcli.language.shapes import ShapeCache
from tomcli.language.syntax_errors import syntax_error
from tomcli.language.transformer import StoryTransformer, referring
from tomcli.memo import CACHE_SIZE


class StoryParser:
    """The grammar, built once with a transformer of its own: `parse` gives a line's items.

    `start` is the rule a line must be: `start` (a story's line) or `goal` (`tom plan --goal`).
    """

    def __init__(self, start: str = "start") -> None:
        grammar = vocabulary.grammar_path().read_text(encoding="utf-8")
        self._lark = Lark(
            grammar,
            parser="lalr",
            lexer="contextual",
            start=start,
            transformer=StoryTransformer(),
            maybe_placeholders=False,
            cache=grammar_cache_path(grammar if start == "start" else f"{grammar}\n// start: {start}")
            or False,
        )

    def parse(self, text: str) -> tuple[ast.Item, ...]:
        """The items of one line; raises `TomError` with the column, what was expected and a hint."""
        # The transformer runs inside the parser, so this is what `start` built (Lark types it a tree).
        return referring(text, cast("tuple[ast.Item, ...]", self.read(text)))

    def read(self, text: str) -> object:
        """What the start rule built of the line; raises `TomError` as `parse` does."""
        try:
            return self._lark.parse(text)
        except UnexpectedInput as error:
            raise syntax_error(text, error, self.reads) from None
        except RecursionError:
            raise TomError(
                "this line nests too deeply to read", column=1, hint="split the question into smaller ones"
            ) from None

    def reads(self, text: str) -> bool:
        """Whether the grammar reads the line (a rewritten line a syntax error's hint may show)."""
        try:
            self._lark.parse(text)
        except (UnexpectedInput, TomError):
            return False
        return True


@cache
def _goal_parser() -> StoryParser:
    return StoryParser("goal")


def parse_goal(text: str) -> ast.Goal:
    """A goal in English (`Anne knows where the marble is.`) or formal syntax: the grammar's `goal`."""
    return cast(ast.Goal, _goal_parser().read(text))


@cache
def _story_parser() -> StoryParser:
    return StoryParser()


@cache
def _shapes() -> ShapeCache:
    return ShapeCache(_story_parser().parse)


@lru_cache(maxsize=CACHE_SIZE)
def parse_line(text: str) -> tuple[ast.Item, ...]:
    """The items of one line of a story (none for a blank or comment line).

    Raises `TomError` with the column, what was expected and a hint.  Results are
    cached: stories repeat their sentences, and a known line need not be parsed again;
    a new line of a known shape (`ShapeCache`) is read off the first line of that shape.
    """
    return _shapes().parse(text)
