"""Names as the story first wrote them, found again however a later line spells them."""

from __future__ import annotations

import difflib
import re
from collections.abc import Callable, Iterator
from functools import lru_cache

from tomcli.memo import CACHE_SIZE

_HYPHEN = re.compile(r"\s*-\s*")


@lru_cache(maxsize=CACHE_SIZE)  # a story says the same names again and again
def name_key(text: str) -> str:
    """`green_bucket`, `green bucket`, `the Green Bucket` are one name; so are `t-shirt` and `t - shirt`."""
    words = _HYPHEN.sub("-", text).replace("_", " ").split()
    if words and words[0].lower() == "the" and len(words) > 1:
        words = words[1:]
    return " ".join(words).lower()


class _Spellings(dict[str, "str | None"]):
    """Each spelling looked up, and the name it found (None: none, so far): one dictionary lookup
    for a spelling seen before, which is most of a story's."""

    def __init__(self, by_key: dict[str, str]) -> None:
        super().__init__()
        self._by_key = by_key

    def __missing__(self, text: str) -> str | None:
        found = self[text] = self._by_key.get(name_key(text))
        return found


class NameTable:
    """Display names in order of first mention, keyed by `name_key`."""

    def __init__(self) -> None:
        self._by_key: dict[str, str] = {}
        self._spellings = _Spellings(self._by_key)
        # The name a spelling finds, or None: a dictionary's own lookup, without a call of ours.
        self.get: Callable[[str], str | None] = self._spellings.__getitem__

    def __contains__(self, text: str) -> bool:
        return self._spellings[text] is not None

    def __iter__(self) -> Iterator[str]:
        return iter(self._by_key.values())

    def __len__(self) -> int:
        return len(self._by_key)

    def add(self, text: str) -> str:
        key = name_key(text)
        name = self._by_key.get(key)
        if name is None:
            name = self._by_key[key] = text
            self._spellings.clear()  # a spelling that found nothing may find this name now
        return name

    def __deepcopy__(self, memo: dict[int, object]) -> NameTable:
        """A table of its own: `get` is bound to this table's spellings, which a copy must not share."""
        table = NameTable()
        table._by_key.update(self._by_key)
        return table

    def closest(self, text: str) -> str | None:
        match = difflib.get_close_matches(name_key(text), list(self._by_key), n=1, cutoff=0.5)
        return self._by_key[match[0]] if match else None
