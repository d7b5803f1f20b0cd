"""Lines of one shape, parsed once: a story's lines differ mostly in the digits of their names,
and a line of a known shape is read off the first one instead of being parsed again."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from enum import Enum
from typing import Any, cast

from tomcli.language import ast
from tomcli.language.node import Node
from tomcli.memo import BoundedDict

# A line's shape: its digits all read as 0.  Every character class of the grammar's terminals
# holds all ten ASCII digits or none, and no pattern spells a digit (tests/language/test_shapes.py
# checks the grammar for it), so every regular expression, `\b` and lookahead included, matches
# the same way at the same place in two lines of one shape: the lexer gives the same tokens, but
# for the digits in their text, and the parser the same rules.  Two lines of one shape therefore
# parse to the same nodes, but for the digits of the names in them (flags and policies come from
# the rules and from keywords, which hold no digits).
_ZERO_DIGITS = str.maketrans("123456789", "000000000")

Slices = tuple[tuple[int, int], ...]  # a name's tokens, as slices of its line
Read = Callable[[str], Any]  # a line of one shape -> a value as that line spells it


def shape_of(text: str, items: tuple[ast.Item, ...]) -> Read | None:
    """How every line of the shape of `text` reads: its items, with the names as that line spells
    them; None if the items hold text that is not a name's (an expectation, a formula)."""
    return _reader(items, text)


def _reader(value: Any, text: str) -> Read | None:
    if isinstance(value, ast.Name):
        slices = _spelling(text, value)
        if slices is None:
            return None
        kind, span = type(value), value.span
        if len(slices) == 1:
            ((start, end),) = slices
            return lambda line: kind(line[start:end], span)
        return lambda line: kind(" ".join([line[start:end] for start, end in slices]), span)
    if isinstance(value, ast.Asked) and value.expected is not None:
        return None  # an expected yes or no is the answer word's meaning: not read by shape
    if isinstance(value, Node):
        parts = _every(  # the columns (`span`) are the same on every line of the shape
            _constant(getattr(value, field)) if field == "span" else _reader(getattr(value, field), text)
            for field in value.fields
        )
        if parts is None:
            return None
        node = type(value)
        return lambda line: node(*[part(line) for part in parts])
    if isinstance(value, tuple):
        members = _every(_reader(part, text) for part in value)
        if members is None:
            return None
        return lambda line: tuple([member(line) for member in members])
    if value is None or isinstance(value, (bool, Enum)):
        return _constant(value)
    return None  # text outside a name: not read by shape


def _every(readers: Iterable[Read | None]) -> list[Read] | None:
    """The readers, unless one of them is None (something of the line not read by shape)."""
    known = list(readers)
    return None if any(reader is None for reader in known) else cast("list[Read]", known)


def _constant(value: Any) -> Read:
    return lambda line: value


def _spelling(text: str, name: ast.Name) -> Slices | None:
    """The slices of `text` whose tokens, joined by spaces, are the name (as the grammar's `name`
    rule joins them); None if the name is not spelled so within its columns."""
    start, end = name.span
    if start < 1:
        return None
    position, slices = start - 1, []
    for token in name.text.split(" "):
        while position < end - 1 and text[position].isspace():
            position += 1
        if not token or text[position : position + len(token)] != token:
            return None
        slices.append((position, position + len(token)))
        position += len(token)
    return tuple(slices) if position == end - 1 else None


class ShapeCache:
    """Parses lines, each shape once: a line of a known shape is read off the first one."""

    def __init__(self, parse: Callable[[str], tuple[ast.Item, ...]]) -> None:
        self._parse = parse
        self._shapes: BoundedDict[str, Read | None] = BoundedDict()

    def parse(self, text: str) -> tuple[ast.Item, ...]:
        key = text.translate(_ZERO_DIGITS)
        read = self._shapes.get(key)
        if read is not None:
            return cast("tuple[ast.Item, ...]", read(text))
        items = self._parse(text)
        if key not in self._shapes and key != text:  # a line without digits is its shape's only line
            self._shapes[key] = shape_of(text, items)
        return items
