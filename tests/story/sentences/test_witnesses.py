"""Witnesses named by the sentence: an action seen by exactly those named, or by all but them, and
a fact noticed by those named."""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, tell
from tomcli.errors import TomError

ROOM = "A, B and C are in the room.\nThe ball is in the box.\n"


def test_those_named_witnessed_the_action_and_the_others_did_not():
    session = tell(ROOM + "A moves the ball to the basket and B witnessed it.")
    assert answer(session, "Where does B believe the ball is?") == ("basket",)
    assert answer(session, "Where does C believe the ball is?") == ("box",)
    assert answer(session, "Where does B believe A believes the ball is?") == ("basket",)


def test_those_named_did_not_witness_it_and_everyone_else_present_did():
    session = tell(ROOM + "A moves the ball to the basket, but B did not witness it.")
    assert answer(session, "Where does B believe the ball is?") == ("box",)
    assert answer(session, "Where does C believe the ball is?") == ("basket",)


def test_a_fact_noticed_by_those_named():
    session = tell(ROOM + "Both A and C noticed that the cube is in the crate.")
    assert answer(session, "Where does C believe the cube is?") == ("crate",)
    assert answer(session, "Where does B believe the cube is?") == ()


def test_a_witness_who_is_no_agent_is_refused_and_changes_nothing():
    session = tell(ROOM)
    with pytest.raises(TomError, match="no agent called 'Zed'"):
        session.feed("A moves the ball to the basket and Zed witnessed it.")
    assert answer(session, "Where is the ball?") == ("box",)
