"""`She goes out for a walk.`, `Anne puts it in the box.`: a pronoun is the one agent or object the
sentence before names."""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, one, tell
from tomcli.errors import TomError
from tomcli.language.parser import parse_line


def test_he_she_they_are_the_agent_the_sentence_before_names():
    (referring,) = parse_line("She goes out for a walk.")
    assert referring == one("She leaves.") and referring.statement.agent.text == "She"
    session = tell(
        """
        Sally and Anne are in the room.
        Sally puts her marble in her basket.
        She goes out for a walk.
        Anne moves the marble to the box.
        Sally comes back.
        """
    )
    assert answer(session, "Where will Sally look for her marble?") == ("basket",)
    assert answer(session, "Is Sally in the room?") is True
    session.feed("He leaves.")  # names, not genders: the sentence before is about Sally
    assert answer(session, "Is Sally in the room?") is False
    session.feed("Sally enters.")
    session.feed("Anne puts the ball in the box, and Sally witnessed it.")  # two agents: whom would it mean?
    with pytest.raises(TomError) as refused:
        session.feed("They leave.")
    assert refused.value.column == 1 and "names Anne, Sally" in refused.value.message


def test_a_pronoun_opening_a_story_is_refused():
    with pytest.raises(TomError, match="is a pronoun"):
        tell("She enters the room.")


def test_it_is_the_object_the_sentence_before_names():
    session = tell(
        """
        Anne enters the room.
        Anne takes the marble.
        Anne puts it in the box.
        """
    )
    assert answer(session, "What is in the box?") == ("marble",)
    assert answer(session, "Where is the marble?") == ("box",)
    session.feed("Anne takes the marble out of the box.")
    session.feed("Anne puts it in the basket.")  # the box is a container: `it` is the marble
    assert answer(session, "Where is the marble?") == ("basket",)


def test_it_with_no_one_object_before_it_is_refused_with_the_candidates():
    with pytest.raises(TomError) as refused:
        tell("Anne enters the room.\nAnne puts it in the box.")
    assert refused.value.column == 11 and "what it means" in refused.value.message
    assert "object's name" in refused.value.hint
    session = tell("Anne enters the room.\nAnne has a marble and Anne has a ball.")
    with pytest.raises(TomError) as refused:
        session.feed("Anne puts it in the box.")
    assert "names ball, marble" in refused.value.message


@pytest.mark.parametrize(
    "line",
    [
        "Then she leaves.",
        "She then leaves.",
        "Then, she leaves.",
        "After that, she leaves.",
        "Later she leaves the room.",
        "Later, she leaves.",
        "she leaves.",
    ],
)
def test_a_lowercase_pronoun_after_an_opener_is_the_agent_before(line):
    session = tell(f"Sally enters the room.\nSally puts the marble in the basket.\n{line}")
    assert answer(session, "Is Sally in the room?") is False


@pytest.mark.parametrize(
    "line",
    [
        "Sally puts the marble in the basket and then she leaves.",
        "Sally puts the marble in the basket and she leaves.",
        "Sally puts the marble in the basket; then she leaves.",
        "Sally puts the marble in the basket, then leaves.",
        "Sally puts the marble in the basket then leaves.",
    ],
)
def test_she_in_the_same_sentence_is_the_one_who_acted(line):
    session = tell(f"Sally enters the room.\nAnne enters the room.\n{line}")
    assert answer(session, "Is Sally in the room?") is False
    assert answer(session, "Is Anne in the room?") is True
    assert answer(session, "Where is the marble?") == ("basket",)


def test_while_she_is_gone_is_about_the_agent_who_left():
    session = tell(
        """
        Sally and Anne are in the room.
        Sally puts the marble in the basket.
        Sally leaves.
        While she is gone, Anne moves the marble to the box.
        """
    )
    assert answer(session, "Where does Sally think the marble is?") == ("basket",)


def test_an_aside_names_whom_the_next_pronoun_means():
    session = tell(
        """
        Sally enters the room.
        Sally has a marble.
        She puts the marble into her basket.
        """
    )
    assert answer(session, "Where is the marble?") == ("basket",)
