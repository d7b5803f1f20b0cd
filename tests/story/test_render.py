"""The one renderer of answer values and expectations: words for `tom check`, JSON for `--json`."""

from __future__ import annotations

import json

import pytest

from tests.support.storytelling import tell
from tomcli.story.render import as_json, show


@pytest.mark.parametrize(
    ("value", "words", "data"),
    [
        (True, "yes", True),
        (False, "no", False),
        ((), "nowhere", []),
        (("box 1",), "box 1", ["box 1"]),
        (("basket", "box 2"), "basket, box 2", ["basket", "box 2"]),
        (
            (("Anne", "box"), ("Sally", "basket")),
            "(Anne, box), (Sally, basket)",
            [["Anne", "box"], ["Sally", "basket"]],
        ),
        ((("box 1",), ("box 2",)), "box 1, box 2", ["box 1", "box 2"]),  # expectations: one name per tuple
    ],
)
def test_values_as_words_and_as_json(value, words, data):
    assert show(value) == words
    assert as_json(value) == data


def test_a_reply_records_its_value_and_expectation_the_same_way():
    session = tell("Sally and Anne are in the room.\nSally puts the marble in the basket.")
    (reply,) = session.feed("B_x In(marble, y)? => (Anne, basket), (Sally, basket)")
    record = reply.to_json()
    assert record["answer"] == record["expected"] == [["Anne", "basket"], ["Sally", "basket"]]
    assert record["passed"] is True
    assert json.loads(json.dumps(record)) == record
