"""`Where did Sally put the marble?`: memory of the story, the place of her last put of it."""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, question, say, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.formulas import Var, in_atom
from tomcli.story.questions.registry import off_the_model

STORY = """Sally and Anne are in the room.
The marble is in the basket.
Anne picks up the marble.
Sally puts the marble in the basket.
Sally moves the marble to the box, and Anne witnessed it.
Anne takes the marble out of the box and puts it in the basket.
Sally puts the ball in the crate and leaves.
"""


@pytest.mark.parametrize("verb", ["put", "hide", "place", "drop", "leave", "move", "transfer"])
def test_each_verb_of_putting_asks_the_same_question(verb):
    assert question(f"Where did Sally {verb} the marble?") == ast.WherePut(
        ast.Name("Sally"), ast.Name("marble")
    )
    assert question(f"Where does Sally {verb} the marble?") == ast.WherePut(
        ast.Name("Sally"), ast.Name("marble")
    )


def test_where_did_she_move_it_to_is_the_same_question():
    assert question("Where did Sally move the marble to?") == question("Where did Sally move the marble?")
    session = tell(STORY)
    assert say(session, "Where did Sally move the marble to?") == "Sally moved the marble to the box."


def test_the_answer_is_the_place_of_that_agent_s_last_put_of_that_object():
    session = tell(STORY)
    reply = session.feed("Where did Sally put the marble?")[0]
    assert reply.answer.value == ("box",)  # her move, seen by a witness; Anne's later move is Anne's
    assert reply.answer.formula == in_atom("marble", Var("x"))
    assert reply.say == "Sally moved the marble to the box."
    assert answer(session, "Where did Anne put the marble?") == ("basket",)
    assert answer(session, "Where did Sally put the ball?") == ("crate",)  # an action said with a going


def test_why_names_the_line_of_that_put():
    session = tell(STORY)
    answer(session, "Where did Sally put the marble?")
    assert say(session, "Why?") == "Sally moved the marble to the box (line 5)."
    answer(session, "Where did Anne place the marble?")
    assert say(session, "Why?") == "Anne moved the marble to the basket (line 6)."  # `takes … and puts it`
    answer(session, "Where did Sally drop the ball?")
    assert say(session, "Why?") == "Sally put the ball in the crate (line 7)."


def test_a_hiding_is_a_put_and_the_answer_says_it_as_the_story_did():
    session = tell("Sally is in the room.\nSally hid the marble in the box.")
    assert say(session, "Where did Sally hide the marble?") == "Sally hid the marble in the box."
    assert say(session, "Why?") == "Sally hid the marble in the box (line 2)."


def test_an_agent_who_never_put_it_anywhere_did_not_put_it_anywhere():
    session = tell(STORY)
    session.feed("Bob enters.")
    assert say(session, "Where did Bob put the marble?") == "Bob did not put the marble anywhere."
    assert answer(session, "Where did Bob put the marble?") == ()
    assert say(session, "Why?") == "Bob did not put the marble anywhere."
    facts_only = tell("Sally is in the room.\nThe marble is in the basket.")  # a fact is no one's put
    assert say(facts_only, "Where did Sally put the marble?") == "Sally did not put the marble anywhere."


def test_unknown_names_are_refused():
    session = tell(STORY)
    with pytest.raises(TomError, match="Zed"):
        session.feed("Where did Zed put the marble?")
    with pytest.raises(TomError, match="spoon"):
        session.feed("Where did Sally put the spoon?")


def test_it_is_off_the_model():
    assert "story's sentences" in (off_the_model(question("Where did Sally put the marble?")) or "")


# ---------------------------------------------------------------------- where it was before a put


def test_where_it_was_before_her_last_move_is_reality_then():
    session = tell(STORY)
    assert question("Where was the marble before Anne moved it?") == ast.WhereBefore(
        ast.Name("Anne"), ast.Name("marble")
    )
    reply = session.feed("Where was the marble before Anne moved it?")[0]
    assert reply.answer.value == ("box",)  # her last move: out of the box Sally moved it to
    assert reply.say == "Before Anne moved the marble to the basket, it was in the box."
    assert say(session, "Why?") == "Sally moved the marble to the box (line 5)."
    assert answer(session, "Where was the marble before Sally put it?") == ("basket",)


def test_before_the_first_put_it_was_in_no_container_and_before_no_put_there_is_none():
    session = tell("Sally is in the room.\nSally puts the ball in the box.")
    assert say(session, "Where was the ball before Sally put it?") == (
        "Before Sally put the ball in the box, it was not in any container."
    )
    assert say(session, "Why?") == "The story had not placed the ball before line 2."
    session.feed("Bob enters.")
    assert say(session, "Where was the ball before Bob moved it?") == "Bob did not put the ball anywhere."


def test_where_it_was_before_is_off_the_model():
    assert "state before that sentence" in (
        off_the_model(question("Where was the marble before Anne moved it?")) or ""
    )
