"""`Why …?` answered (tomcli/story/questions/why.py): a premise explained or said to be false, `Why?`
alone after an answer, and after an announcement (Section 6.3), said to the one it was said to."""

from __future__ import annotations

import pytest

from tests.story.explain.test_view import SALLY_ANNE, SALLY_MISSED, SALLY_SAW, TO_SALLY, TO_SALLY_SHORT
from tests.support.storytelling import say, told
from tomcli.errors import TomError
from tomcli.logic.formulas import in_atom
from tomcli.story.explain.explanation import Target


def test_a_false_premise_is_said_with_what_the_view_does_believe():
    session = told(SALLY_ANNE)
    answer = say(session, "Why does Sally believe the cube is in box 2?")
    assert answer == f"No. Sally believes the cube is in box 1. {SALLY_SAW} {SALLY_MISSED}"
    assert (
        say(session, "Why is the cube in box 1?")
        == "No. The cube is in box 2. Anne moved the cube to box 2 (line 4)."
    )


def test_why_alone_explains_the_answer_before_it():
    session = told(SALLY_ANNE)
    session.feed("Where does Sally believe the cube is?")
    assert say(session, "Why?") == f"{SALLY_SAW} {SALLY_MISSED}"
    session.feed("What does Anne believe is in box 2?")
    assert say(session, "Why?") == "Anne saw Anne move the cube to box 2 (line 4)."


def test_why_with_no_answer_before_it_is_refused_and_keeps_the_story():
    session = told(SALLY_ANNE)
    with pytest.raises(TomError, match="no answer before this 'Why"):
        session.feed("Why?")
    assert say(session, "Where is the cube?") == "The cube is in box 2."


def test_why_after_a_reach_explains_the_false_belief_the_robot_spoke_to():
    session = told(SALLY_ANNE + "\nSally enters the room.")
    (announcement,) = session.feed("Sally reaches for box 1")
    assert announcement.kind == "announcement"
    (reply,) = session.feed("Why?")
    assert reply.say == TO_SALLY
    assert reply.because.spoken == TO_SALLY_SHORT
    assert str(reply.answer.formula) == str(Target(("Sally",), in_atom("cube", "box 1")).formula)


def test_an_announcement_is_explained_to_its_listener_from_the_same_records():
    """Second person for the one the robot spoke to; the records, and ordinary questions, unchanged."""
    session = told(SALLY_ANNE + "\nSally enters the room.")
    asked = say(session, "Why does Sally believe the cube is in box 1?")
    session.feed("Does Sally believe the cube is in box 1?")
    (question,) = session.feed("Why?")
    session.feed("Sally reaches for box 1")
    (announced,) = session.feed("Why?")
    assert asked == question.say == f"{SALLY_SAW} {SALLY_MISSED}"
    assert announced.say == TO_SALLY
    assert announced.to_json()["because"] == question.to_json()["because"]
    assert announced.because.because == question.because.because
    assert say(session, "Why does Sally believe the cube is in box 1?") == f"{SALLY_SAW} {SALLY_MISSED}"


def test_why_after_a_pick_up_explains_where_the_speaker_believes_it_is():
    session = told(SALLY_ANNE + "\nSally enters the room.")
    session.feed("Sally: I have come to pick up the cube")
    assert say(session, "Why?") == TO_SALLY


def test_why_after_a_reach_for_two_objects_explains_each():
    session = told(
        """Sally and Anne are in the room.
        Sally puts the cube in box 1.
        Sally puts the ball in box 1.
        Sally leaves the room.
        Anne moves the cube to box 2.
        Anne moves the ball to box 2.
        Sally enters the room."""
    )
    assert len(session.feed("Sally reaches for box 1")) == 2
    (reply,) = session.feed("Why?")
    assert reply.say == (
        "You put the ball in box 1 (line 3). You did not see Anne move the ball to box 2 "
        "(line 6): you had left the room (line 4). You put the cube in box 1 (line 2). "
        "You did not see Anne move the cube to box 2 (line 5): you had left the room (line 4)."
    )
    assert reply.because.spoken == (
        "You did not see Anne move the ball to box 2: you had left the room. "
        "You did not see Anne move the cube to box 2: you had left the room."
    )
    assert reply.answer.value is True and len(reply.because.because) == 4


def test_why_after_a_pick_up_the_speaker_believes_nowhere_explains_what_she_missed():
    session = told(
        "Sally and Anne are in the room.\nSally leaves the room.\n"
        "Anne puts the cube in box 1.\nSally enters the room."
    )
    session.feed("Sally: I have come to pick up the cube")
    (reply,) = session.feed("Why?")
    assert str(reply.answer.formula) == "B_Sally ¬In(cube, box 1)"
    assert reply.say == (
        "At the start, the cube was not in box 1. You did not see Anne put the cube in box 1 (line 3): "
        "you had left the room (line 2)."
    )
