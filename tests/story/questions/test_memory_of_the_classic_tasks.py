"""The memory questions people ask of the classic tasks: who put it, who has it, who saw it done,
and where someone will look for the story's one object."""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, say, tell
from tomcli.errors import TomError

WATCHED = """Sally, Anne and Bob are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne moves the marble to the box.
Bob looks away.
Anne moves the marble to the basket.
"""


@pytest.mark.parametrize("engine", ["view", "explicit", "general"])
def test_who_saw_an_action_is_who_saw_the_actor_then(engine):
    """Definition 3: the actor, and whoever saw the actor when it was done."""
    session = tell(WATCHED, engine)
    assert answer(session, "Who saw Sally put the marble in the basket?") == ("Anne", "Bob", "Sally")
    assert answer(session, "Who saw Anne move the marble to the box?") == ("Anne", "Bob")
    assert answer(session, "Who saw Anne move the marble to the basket?") == ("Anne",)
    assert (
        say(session, "Who saw Anne move the marble to the box?")
        == "Anne and Bob saw Anne move the marble to the box."
    )


def test_who_saw_follows_witness_sentences_and_hidings():
    session = tell(
        "Sally, Anne and Bob are in the room.\nSally puts the marble in the basket, but Bob did not notice.\n"
        "Anne hides the marble in the box.\n"
    )
    assert answer(session, "Who saw Sally put the marble in the basket?") == ("Anne", "Sally")
    assert answer(session, "Who saw Anne hide the marble in the box?") == ("Anne",)


def test_who_saw_what_the_story_never_told_is_refused():
    session = tell(WATCHED)
    with pytest.raises(TomError) as caught:
        session.feed("Who saw Anne put the marble in the crate?")
    assert caught.value.message == "the story does not tell that Anne put the marble in the crate"


def test_asking_who_saw_changes_nothing():
    session = tell(WATCHED)
    before = answer(session, "Where does Bob think the marble is?")
    answer(session, "Who saw Sally put the marble in the basket?")
    assert answer(session, "Where does Bob think the marble is?") == before
    assert session.story.mark() == len(WATCHED.strip().splitlines())


def test_who_has_it_is_the_last_sentence_about_it():
    session = tell("Sally and Anne are in the room.\nSally has a marble.\n")
    assert answer(session, "Who has the marble?") == ("Sally",)
    session.feed("Sally puts the marble in the basket.")
    assert answer(session, "Who has the marble?") == ()
    session.feed("Anne takes the marble out of the basket.")
    assert say(session, "Who has the marble?") == "Anne has the marble."


def test_who_put_it_is_the_last_put_there():
    session = tell(WATCHED)
    assert answer(session, "Who put the marble in the box?") == ("Anne",)
    assert say(session, "Who put the marble?") == "Anne moved the marble to the basket."
    assert say(session, "Who put the box in the basket?") == "Nobody put the box in the basket."
    with pytest.raises(TomError) as caught:
        session.feed("Who put the marble in the crate?")
    assert "no object or container called 'crate'" in caught.value.message


def test_where_someone_will_look_for_the_one_object():
    session = tell(WATCHED)
    assert answer(session, "Which box will Sally look in?") == ("basket",)
    assert answer(session, "Where does Bob think Anne will look?") == ("box",)
    session.feed("Anne puts the ball in the box.")
    with pytest.raises(TomError) as caught:
        session.feed("Where will Sally look?")
    assert "ball and marble" in caught.value.message
