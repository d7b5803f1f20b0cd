"""`What will Anne do?`, `Where will Anne go to get …?` and `Does Anne like …?`."""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, tell
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.story.questions.registry import off_the_model

STORY = """Anne and Sally are in the room.
Anne puts the marble in the basket.
Anne hates the apple.
Sally loves the apple.
Anne leaves the room.
Sally moves the marble to the box.
Anne enters the room.
"""


def test_what_she_will_do_is_look_where_she_believes_what_she_wants_is():
    session = tell(STORY + "Anne wants the marble.\nSally wants the marble.")
    (reply,) = session.feed("What will Anne do?")
    assert reply.answer.value == ("basket",)
    assert reply.say == "Anne wants the marble: Anne will look for the marble in the basket."
    assert answer(session, "What will Sally do?") == ("box",)
    assert answer(session, "What will Anne do?") == answer(session, "Where will Anne look for the marble?")


def test_where_she_will_go_to_get_it_is_where_she_will_look_for_it():
    (asked,) = parse_line("Where will Anne go to get the marble?")
    assert isinstance(asked, ast.Asked)
    assert asked.question == ast.Where((ast.Name("Anne"),), ast.Name("marble"), looks=True)
    session = tell(STORY)
    assert answer(session, "Where will Anne go to get the marble?") == ("basket",)


def test_why_after_what_she_will_do_names_the_move_she_missed():
    session = tell(STORY + "Anne wants the marble.")
    session.feed("What will Anne do?")
    (why,) = session.feed("Why?")
    assert "did not see Sally move the marble to the box (line 6)" in why.say


def test_with_no_desire_told_the_answer_says_so():
    session = tell(STORY)
    (reply,) = session.feed("What will Sally do?")
    assert reply.answer.value == () and reply.say == "The story does not say what Sally wants."


@pytest.mark.parametrize(
    ("question", "value", "said"),
    [
        ("Does Anne like the apple?", False, "No: Anne hates the apple."),
        ("Does Sally like the apple?", True, "Yes: Sally likes the apple."),
        ("Does Anne hate the apple?", True, "Yes: Anne hates the apple."),
        ("Does Sally hate the apple?", False, "No: Sally likes the apple."),
        ("Does Sally like the pear?", False, "The story does not say that Sally likes the pear."),
    ],
)
def test_an_attitude_is_answered_as_the_story_told_it(question, value, said):
    (reply,) = tell(STORY).feed(question)
    assert (reply.answer.value, reply.say) == (value, said)


def test_an_attitude_changes_no_belief_and_the_last_word_stands():
    plain = tell(STORY.replace("Anne hates the apple.\nSally loves the apple.\n", ""))
    feeling = tell(STORY + "Anne likes the apple.")
    assert feeling.story.actions == plain.story.actions
    assert answer(feeling, "Does Anne like the apple?") is True


def test_an_attitude_is_answered_off_the_model():
    assert off_the_model(ast.Likes(ast.Name("Anne"), ast.Name("apple"))) is not None


def test_why_after_a_liking_quotes_the_sentence_that_told_it():
    session = tell("Ella loves the asparagus.\nElla hates the asparagus.")
    assert answer(session, "Does Ella like the asparagus?") is False  # told of no one else: still answered
    (why,) = session.feed("Why?")
    assert why.say == "The story said so: Ella hates the asparagus (line 2)."
