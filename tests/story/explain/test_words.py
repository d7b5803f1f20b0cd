"""The English of an explanation's events (tomcli/story/explain/words.py): a sentence's words as
its kind registered them, and the start when no sentence changed the fact."""

from __future__ import annotations

from tests.support.storytelling import say, told
from tomcli.story.session import Session


def test_an_unchanged_fact_is_explained_by_the_start():
    session = told("The cube is in box 1.\nSally is in the room.\nAnne enters the room.")
    assert say(session, "Why does Sally believe the cube is in box 1?") == (
        "At the start, the cube was in box 1 (line 1), and nothing has changed that."
    )


def test_a_removal_is_told_as_its_sentence_said_it():
    """`-In(cube, x)` for every container: the explanation names the container the sentence named."""
    session = Session("<why>")
    lines = ["A and B are in the room.", "A puts the cube in box 1.", "A leaves."]
    for line in [*lines, "B moves the cube to box 2.", "B takes the cube out of box 2."]:
        session.feed(line)
    session.feed("Where does A believe the cube is?")
    (why,) = session.feed("Why?")
    assert "A did not see B take the cube out of box 2 (line 5)" in why.say, why.say
    for line in ["A enters.", "B puts the cube in box 3.", "B picks up the cube."]:
        session.feed(line)
    (reply,) = session.feed("Why is the cube not in box 3?")
    assert reply.say.endswith("B picked up the cube (line 8)."), reply.say
