"""What containers really hold: putting back, and a belief everyone holds from the start."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS, answer, say, tell
from tomcli.errors import TomError
from tomcli.logic.actions import Witnessed

SMARTIES = """Anne is in the room.
Everyone thinks there are smarties in the tube.
The tube really contains pencils.
"""


@pytest.mark.parametrize("engine", ["view", "explicit", "general"])
def test_the_real_contents_are_seen_by_no_one(engine):
    """Definition 3 with no observers: reality changes, every belief stays the prior one."""
    session = tell(SMARTIES, engine)
    assert answer(session, "What is in the tube?") == ("pencils",)
    assert answer(session, "What does Anne think is in the tube?") == ("smarties",)
    assert answer(session, "Where does Anne think the pencils are?") == ()
    (action,) = session.story.history[-1].actions
    assert isinstance(action, Witnessed) and action.observers == frozenset()


@pytest.mark.parametrize("engine", ["view", "explicit", "general"])
def test_looking_inside_is_a_sensing_action_the_looker_learns_from(engine):
    session = tell(SMARTIES + "Anne opens the tube and looks inside.\nSally enters the room.\n", engine)
    assert answer(session, "What does Anne think is in the tube?") == ("pencils",)
    assert answer(session, "What does Sally think is in the tube?") == ("smarties",)
    assert answer(session, "Does Anne know that Sally thinks the smarties are in the tube?") is True


def test_opening_and_closing_change_no_belief():
    opened = tell(SMARTIES + "Anne opens the tube.\nAnne closes the tube.\n")
    assert answer(opened, "What does Anne think is in the tube?") == ("smarties",)
    assert len(opened.story.history[-1].actions) == 0


def test_a_fact_about_another_container_is_an_ordinary_fact():
    session = tell(SMARTIES.replace("The tube really contains pencils.", "The ball is in the box."))
    assert answer(session, "What does Anne think is in the box?") == ("ball",)
    assert answer(session, "What is in the tube?") == ("smarties",)


def test_the_real_contents_are_said_once():
    """After the tube's real contents are told, a further fact about it is narrated as usual."""
    session = tell(SMARTIES + "The crayons are in the tube.\n")
    assert answer(session, "What is in the tube?") == ("crayons", "pencils")
    assert answer(session, "What does Anne think is in the tube?") == ("crayons", "smarties")


def test_a_prior_belief_after_the_first_event_is_refused():
    session = tell("Anne is in the room.\nAnne puts the ball in the box.\n")
    with pytest.raises(TomError) as caught:
        session.feed("Everyone thinks there are smarties in the tube.")
    assert "before the first event" in caught.value.message
    assert answer(session, "Where is the ball?") == ("box",)


def test_a_prior_belief_says_where_something_is():
    with pytest.raises(TomError) as caught:
        tell("Anne is in the room.").feed("Everyone thinks the smarties are not in the tube.")
    assert caught.value.hint and "Everyone thinks the smarties are in the tube." in caught.value.hint


PUT_BACK = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne picks the marble up.
"""


def test_putting_back_puts_it_where_it_was_taken_from():
    session = tell(PUT_BACK + "Anne puts the marble back.\n")
    assert answer(session, "Where is the marble?") == ("basket",)
    assert say(session, "Who put the marble?") == "Anne put the marble back in the basket."


def test_putting_back_after_a_move_returns_it_to_the_last_container_it_left():
    session = tell(PUT_BACK + "Anne puts it in the box.\nAnne picks up the marble.\nAnne puts it back.\n")
    assert answer(session, "Where is the marble?") == ("box",)


def test_putting_back_what_was_never_taken_anywhere_is_refused():
    session = tell("Sally is in the room.\n")
    with pytest.raises(TomError) as caught:
        session.feed("Sally puts the marble back.")
    assert "not where 'back' is" in caught.value.message
    assert caught.value.hint == "say where: 'Sally puts the marble in the box.'"


def test_the_paraphrased_smarties_scenario_is_the_one_told_here():
    assert (
        "Everyone thinks there are smarties in the tube."
        in (SCENARIOS / "paraphrases" / "smarties.tom").read_text()
    )
