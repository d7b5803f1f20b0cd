"""English words shared by answers and error messages: articles and lists."""

from __future__ import annotations

from collections.abc import Iterable


def the(name: str) -> str:
    """`box 1` reads well bare; `basket` wants an article."""
    return name if name.split()[-1].isdigit() else f"the {name}"


def listing(items: Iterable[str]) -> str:
    """`a`, `a and b`, `a, b and c`."""
    shown = list(items)
    if len(shown) <= 1:
        return "".join(shown)
    return ", ".join(shown[:-1]) + " and " + shown[-1]


def capitalise(text: str) -> str:
    return text[:1].upper() + text[1:]
