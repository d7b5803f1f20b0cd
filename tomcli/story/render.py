"""One renderer for answer values and expectations: as words (`yes`, `box 1, box 2`) and as JSON."""

from __future__ import annotations

from collections.abc import Iterable

# An answer's value or an expectation: yes/no, or names (one per answer, or tuples of names).
Shown = bool | Iterable[str | tuple[str, ...]]
JsonValue = bool | list[str | list[str]]


def show(value: Shown) -> str:
    """`yes`, `no`, `nowhere`, or `box 1, (Sally, Anne)`: what `tom check` prints."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    items = [_item(v) for v in value]
    return ", ".join(items) or "nowhere"


def as_json(value: Shown) -> JsonValue:
    """Names as strings, tuples of names as lists."""
    if isinstance(value, bool):
        return value
    return [v if isinstance(v, str) else (v[0] if len(v) == 1 else list(v)) for v in value]


def _item(value: str | tuple[str, ...]) -> str:
    if isinstance(value, str):
        return value
    return value[0] if len(value) == 1 else f"({', '.join(value)})"
