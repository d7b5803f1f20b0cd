"""Every scenario's expectations hold, and the paper's stories agree across both engines."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS, tell

PAPER_LANGUAGE = [
    "sally_anne",
    "second_order",
    "third_order",
    "fourth_order",
    "several_objects",
    "reentering",
    "removed_put_back",
    "late_arrivals",
]


@pytest.mark.parametrize("name", PAPER_LANGUAGE)
def test_engines_agree_and_expectations_hold(name):
    lines = (SCENARIOS / f"{name}.tom").read_text().splitlines()
    replies = {}
    for engine in ("view", "explicit"):
        session = tell("", engine)
        replies[engine] = [r for n, line in enumerate(lines, 1) for r in session.feed(line, n)]
    fast, explicit = replies["view"], replies["explicit"]
    assert [r.answer.value for r in fast] == [r.answer.value for r in explicit]
    assert all(r.passed for r in fast if r.expected is not None)
    assert sum(r.expected is not None for r in fast) >= 8
