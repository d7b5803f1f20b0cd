"""Witnesses named by the sentence: an action seen by exactly those named, or by all but them, and
a fact noticed by those named; `Sally saw Anne put …`, the action seen by one who sees its actor."""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, tell
from tomcli.errors import TomError
from tomcli.language.parser import parse_line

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


# ---------------------------------------------------------------- `Sally saw Anne put …`


def test_saw_someone_act_is_the_action_and_a_check_that_it_was_seen():
    seen = tell("Sally and Anne are in the room.\nSally saw Anne put the marble in the basket.")
    plain = tell("Sally and Anne are in the room.\nAnne puts the marble in the basket.")
    question = "Where does Sally believe that Anne believes the marble is?"
    assert answer(seen, question) == answer(plain, question) == ("basket",)
    session = tell("Sally and Anne are in the room.\nSally leaves.")
    with pytest.raises(TomError, match="Sally does not see Anne, so cannot have seen that") as refused:
        session.feed("Sally saw Anne put the marble in the basket.", 3)
    assert refused.value.column == 1
    assert session.story.world.objects == set()  # the put was taken back with it


@pytest.mark.parametrize(
    ("line", "hint"),
    [
        ("Sally saw Sally put the marble in the basket.", "write 'Sally puts …', without 'Sally saw'"),
        ("Anne saw Anne move the marble to the box.", "write 'Anne moves …', without 'Anne saw'"),
    ],
)
def test_saw_oneself_act_is_refused_with_the_sentence_it_means(line, hint):
    with pytest.raises(TomError) as refused:
        parse_line(line)
    assert refused.value.hint == hint and "whoever acts sees what they do" in refused.value.message
    assert refused.value.column == line.index(" saw ") + 6


def test_a_taking_and_putting_has_its_witnesses_too():
    """`… takes c from a and puts it on b, and W saw it`: the move, seen by its actor and W alone."""
    session = tell(
        "Mary, John and Bob are in the office.\nThe keys are in the drawer.\n"
        "John takes the keys from the drawer and puts them on the shelf, and Bob saw it."
    )
    assert answer(session, "Where does Bob think the keys are?") == ("shelf",)
    assert answer(session, "Where does Mary think the keys are?") == ("drawer",)


@pytest.mark.parametrize(
    ("line", "unseen_by"),
    [
        ("Secretly, Sally moves the marble to the box.", ("Anne", "Bob")),
        ("Sally moves the marble to the box secretly.", ("Anne", "Bob")),
        ("Sally moves the marble to the box while Anne is not looking.", ("Anne",)),
        ("Sally moves the marble to the box when Anne isn't looking.", ("Anne",)),
        ("Sally moves the marble to the box while Anne and Bob are not looking.", ("Anne", "Bob")),
        ("Without Anne noticing, Sally moves the marble to the box.", ("Anne",)),
        ("Unseen by Anne, Sally moves the marble to the box.", ("Anne",)),
    ],
)
def test_an_action_said_to_be_done_unseen_is_missed_by_exactly_those(line, unseen_by):
    """Each wording is the witness sentence it means: seen by the actor and whoever else watched."""
    session = tell("Sally, Anne and Bob are in the room.\nThe marble is in the basket.\n" + line)
    for agent in ("Sally", "Anne", "Bob"):
        believed = "basket" if agent in unseen_by else "box"
        assert answer(session, f"Where does {agent} think the marble is?") == (believed,)
    # who missed it knows nothing happened; who saw it knows the others missed it
    assert answer(session, "Where does Sally think Anne thinks the marble is?") == (
        ("basket",) if "Anne" in unseen_by else ("box",)
    )


def test_while_away_is_still_a_check_not_an_unseen_action():
    """`… while Anne is away` says she was out (refused where she is not), not that she looked away."""
    session = tell("Sally, Anne and Bob are in the room.\nThe marble is in the basket.")
    with pytest.raises(TomError, match="Anne is in the room with Sally, so not away"):
        session.feed("Sally moves the marble to the box while Anne is away.")
