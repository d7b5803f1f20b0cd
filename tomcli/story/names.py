"""Names as the story first wrote them, found again however a later line spells them."""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterator
from functools import lru_cache

_HYPHEN = re.compile(r"\s*-\s*")


@lru_cache(maxsize=65536)  # a story says the same names again and again
def name_key(text: str) -> str:
    """`green_bucket`, `green bucket`, `the Green Bucket` are one name; so are `t-shirt` and `t - shirt`."""
    words = _HYPHEN.sub("-", text).replace("_", " ").split()
    if words and words[0].lower() == "the" and len(words) > 1:
        words = words[1:]
    return " ".join(words).lower()


class NameTable:
    """Display names in order of first mention, keyed by `name_key`."""

    def __init__(self) -> None:
        self._by_key: dict[str, str] = {}

    def __contains__(self, text: str) -> bool:
        return name_key(text) in self._by_key

    def __iter__(self) -> Iterator[str]:
        return iter(self._by_key.values())

    def __len__(self) -> int:
        return len(self._by_key)

    def get(self, text: str) -> str | None:
        return self._by_key.get(name_key(text))

    def add(self, text: str) -> str:
        return self._by_key.setdefault(name_key(text), text)

    def closest(self, text: str) -> str | None:
        match = difflib.get_close_matches(name_key(text), list(self._by_key), n=1, cutoff=0.5)
        return self._by_key[match[0]] if match else None
