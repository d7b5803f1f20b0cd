"""An answer: the query, its value and the sentence, compared and hashed as values."""

from __future__ import annotations

import dataclasses

import pytest

from tests.support.storytelling import tell
from tomcli.story.questions.answer import Answer

STORY = """
Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves.
Anne moves the marble to the box.
"""


def answer(question: str) -> Answer:
    (reply,) = tell(STORY).feed(question)
    return reply.answer


def test_an_answer_holds_the_query_its_value_and_the_sentence():
    where = answer("Where will Sally look for the marble?")
    assert where.value == ("basket",) and "basket" in where.say
    assert where.parts == ()
    assert answer("Does Anne believe that the marble is in the box?").value is True


def test_answers_are_values_that_cannot_be_changed():
    first, again = answer("Where is the marble?"), answer("Where is the marble?")
    assert first == again and hash(first) == hash(again)
    with pytest.raises(dataclasses.FrozenInstanceError):
        first.say = "somewhere"  # type: ignore[misc]
