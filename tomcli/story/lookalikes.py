"""New names that look like slips of known ones: `teh ball` for `the ball`, `Sallly` for `Sally`;
and new names first met where a sentence supposes them known (`Anne moves the marbel to the box.`).

A story creates a name the first time it is written, so a typo silently becomes a second
object.  `Lookalikes` indexes the names a story knows by their one-letter deletions, so that
finding the known names one edit away (a letter wrong, missing, extra, or two swapped) costs
time in the length of the new name, not in the number of known names.  Names differing in
their numbers (`box 1`, `box 2`) are distinct by design, and short names (`box`, `fox`) are
too close to each other to tell a slip from a choice.
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from tomcli.errors import TomError, pointing_at
from tomcli.language import ast

SHORTEST = 4  # letters a name needs before a one-letter difference reads as a slip
ARTICLES = ("the", "a", "an")
_NUMBERS = re.compile(r"\d+")


def one_edit_apart(a: str, b: str) -> bool:
    """Do `a` and `b` differ by exactly one letter changed, added, dropped, or two swapped?"""
    if a == b or abs(len(a) - len(b)) > 1:
        return False
    start = next((i for i, (x, y) in enumerate(zip(a, b, strict=False)) if x != y), min(len(a), len(b)))
    if len(a) != len(b):
        return a[start + (len(a) > len(b)) :] == b[start + (len(b) > len(a)) :]
    swapped = a[start + 1 : start + 2] + a[start : start + 1] == b[start : start + 2]
    return a[start + 1 :] == b[start + 1 :] or (swapped and a[start + 2 :] == b[start + 2 :])


def _deletions(key: str) -> Iterator[str]:
    yield key
    for i in range(len(key)):
        yield key[:i] + key[i + 1 :]


class Lookalikes:
    """The names of one namespace, found again by a slip of one letter."""

    def __init__(self) -> None:
        self._by_deletion: dict[str, list[str]] = {}
        self._display: dict[str, str] = {}

    def add(self, key: str, display: str) -> None:
        """Index a name (`key` as `names.name_key` gives it) shown as `display`."""
        if key in self._display:
            return
        self._display[key] = display
        for variant in set(_deletions(key)):
            self._by_deletion.setdefault(variant, []).append(key)

    def near(self, key: str) -> str | None:
        """The known name (as displayed) a new name is one slip from, if there is one.

        `teh ball` is a slip of `the ball` when `ball` is known: a misspelt article.
        """
        first, _, rest = key.partition(" ")
        if rest in self._display and any(one_edit_apart(first, article) for article in ARTICLES):
            return f"the {self._display[rest]}"
        if len(key) < SHORTEST:
            return None
        numbers = _NUMBERS.findall(key)
        for variant in _deletions(key):
            for known in self._by_deletion.get(variant, ()):
                if (
                    len(known) >= SHORTEST
                    and _NUMBERS.findall(known) == numbers
                    and one_edit_apart(key, known)
                ):
                    return self._display[known]
        return None


def slip(name: ast.Name, known: str, warning: bool = False) -> TomError:
    """The error (with `--strict`) or, if `warning`, the warning for a new name one slip from a known one."""
    return pointing_at(
        f"'{name.text}' is a new name, one typo away from '{known}'",
        name,
        hint=f"did you mean '{known}'?" + (" (--strict refuses such a name)" if warning else ""),
    )


# How a name of each kind is introduced, for the hint of one a sentence took as known.
INTRODUCED_BY = {
    "object": "place it first ('The {name} is in the box.' or 'Sally puts the {name} in the box.')",
    "container": "name it first ('The marble is in the {name}.')",
}


def unintroduced(name: ast.Name, kind: str, warning: bool = False) -> TomError:
    """The warning (or, with `--strict`, the error) for a new name first met in a sentence that
    supposes the story already knows it (`Anne moves the marbel …`): a typo, or a name never introduced."""
    how = INTRODUCED_BY[kind].format(name=name.text)
    return pointing_at(
        f"'{name.text}' is a new {kind}: no earlier sentence introduced it",
        name,
        hint=f"{how}, or check the spelling" + (" (--strict refuses such a name)" if warning else ""),
    )


def as_warning(warning: TomError) -> str:
    """A warning (a name's slip, a model past its bound) rendered as an error is, but labelled a warning."""
    return warning.render().replace(": error: ", ": warning: ", 1)
