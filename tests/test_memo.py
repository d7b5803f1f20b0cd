"""The in-memory caches' bounded dict: a plain dict until full, then it forgets its oldest entry."""

from __future__ import annotations

import copy
import pickle

from tomcli.memo import CACHE_SIZE, BoundedDict


def test_it_holds_at_most_its_limit_forgetting_the_oldest_entry():
    kept: BoundedDict[int, str] = BoundedDict(limit=3)
    for number in range(5):
        kept[number] = str(number)
    assert dict(kept) == {2: "2", 3: "3", 4: "4"}


def test_writing_a_known_key_again_forgets_nothing():
    kept: BoundedDict[str, int] = BoundedDict(limit=2)
    kept["a"], kept["b"] = 1, 2
    kept["a"] = 3
    assert dict(kept) == {"a": 3, "b": 2}


def test_its_bound_is_the_shared_cache_size_unless_given():
    assert BoundedDict().limit == CACHE_SIZE


def test_a_copy_keeps_the_entries_and_the_bound():
    kept: BoundedDict[int, int] = BoundedDict(limit=2)
    kept[1], kept[2] = 1, 2
    for copied in (copy.deepcopy(kept), pickle.loads(pickle.dumps(kept))):
        assert dict(copied) == {1: 1, 2: 2} and copied.limit == 2
        copied[3] = 3
        assert dict(copied) == {2: 2, 3: 3}
