"""`She goes out for a walk.`: He, She and They are the one agent the sentence before names."""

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
