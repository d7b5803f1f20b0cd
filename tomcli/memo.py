"""In-memory caches: the one bound on their size, and a dict that keeps to it.

Stories repeat their lines and actions, so what is worked out once is kept; a long session must
not grow without end, so each cache keeps at most `CACHE_SIZE` entries, forgetting the oldest.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TypeVar

CACHE_SIZE = 65536  # entries kept by each in-memory cache (`functools.lru_cache` or `BoundedDict`)

K = TypeVar("K")
V = TypeVar("V")


class BoundedDict(dict[K, V]):
    """A dict, for a cache that belongs to one object, that forgets its oldest entry when a new one
    would pass `limit` (reads are a plain dict's, which is why it is not an `lru_cache`)."""

    __slots__ = ("limit",)

    def __init__(self, limit: int = CACHE_SIZE) -> None:
        super().__init__()
        self.limit = limit

    def __setitem__(self, key: K, value: V) -> None:
        if key not in self and len(self) >= self.limit:
            del self[next(iter(self))]
        super().__setitem__(key, value)

    def __reduce__(self) -> tuple[type[BoundedDict[K, V]], tuple[int], None, None, Iterator[tuple[K, V]]]:
        """Copied and pickled with its bound, which its entries are then kept to."""
        return type(self), (self.limit,), None, None, iter(self.items())
