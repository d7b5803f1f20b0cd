"""`Pepper cannot see the basket.`: an agent that does not observe what goes into a container or
comes out of it, while it sees the actor act (`tomcli.story.sentences.sight`)."""

from __future__ import annotations

import pytest

from tests.support.storytelling import say, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.actions import Action, Witnessed

HIDDEN_BASKET = """\
Pepper, Sally and Anne are in the room.
Pepper cannot see the basket.
Sally puts the cube in the box.
Anne moves the cube to the basket."""


@pytest.mark.parametrize(
    ("line", "seen"),
    [
        ("Pepper cannot see the basket.", False),
        ("Pepper can't see the basket.", False),
        ("Pepper could not see the basket.", False),
        ("Pepper can see the basket again.", True),
        ("Pepper can see the basket.", True),
    ],
)
def test_the_sentence_reads_as_its_writer_means(line, seen):
    (sentence,) = parse_line(line)
    assert sentence == ast.Unseen(ast.Name("Pepper"), ast.Name("basket"), seen)


def test_what_goes_into_a_container_out_of_sight_is_not_observed():
    session = tell(HIDDEN_BASKET)
    # it saw the cube taken out of the box, not where it went
    nowhere = "Pepper believes the cube is not in any container."
    assert say(session, "Where does Pepper think the cube is?") == nowhere
    assert say(session, "Where does Sally think the cube is?") == "Sally believes the cube is in the basket."
    assert say(session, "Where does Sally think Pepper thinks the cube is?") == (
        "Sally believes that Pepper believes the cube is not in any container."
    )
    put, moved_out, moved_in = session.story.actions[-3:]
    assert isinstance(put, Action) and isinstance(moved_out, Action)  # the box is in sight
    assert isinstance(moved_in, Witnessed) and moved_in.observers == {"Sally", "Anne"}


def test_seeing_it_again_or_acting_on_it_oneself_is_observed():
    session = tell(HIDDEN_BASKET + "\nPepper moves the ball to the basket.")
    believed = say(session, "Where does Pepper think the ball is?")
    assert believed == "Pepper believes the ball is in the basket."
    session.feed("Pepper can see the basket again.")
    session.feed("Anne moves the cube to the box.")
    assert say(session, "Where does Pepper think the cube is?") == "Pepper believes the cube is in the box."
    assert session.story.conversation.unseen == {}


def test_a_sentence_refused_after_it_leaves_the_story_as_it_was():
    session = tell(HIDDEN_BASKET)
    with pytest.raises(TomError):
        session.feed("Pepper cannot see the basket. Bob moves the cube to the box.")  # Bob is not here
    assert session.story.conversation.unseen == {"Pepper": frozenset({"basket"})}


@pytest.mark.parametrize(
    ("line", "says", "hint"),
    [
        (
            "Pepper cannot see the ball.",
            "the ball is an object, not a container",
            "Pepper cannot see the box.",
        ),
        (
            "Pepper cannot see Anne.",
            "'cannot see' takes a container, and Anne is an agent",
            "Pepper looks away.",
        ),
        ("Pepper can see Anne.", "'can see' takes a container, and Anne is an agent", "Pepper looks back."),
    ],
)
def test_a_sight_of_what_is_not_a_container_is_refused_with_a_hint(line, says, hint):
    session = tell("Pepper, Sally and Anne are in the room.\nSally puts the ball in the box.")
    with pytest.raises(TomError) as refused:
        session.feed(line)
    assert says in refused.value.message and hint in (refused.value.hint or "")
    assert session.story.mark() == 2 and session.story.conversation.unseen == {}


@pytest.mark.parametrize("line", ["Bob cannot see the basket.", "Bob can see the basket again."])
def test_an_agent_the_story_never_brought_in_is_refused_not_invented(line):
    """Guards against a confident wrong answer: the sentence made up a Bob who had never been in
    the room, and `Who knows where the cube is?` then counted him among those who know."""
    session = tell("Sally and Anne are in the room.\nSally puts the cube in the box.")
    with pytest.raises(TomError, match="Bob is not in the room, so cannot"):
        session.feed(line, 3)
    assert say(session, "Who knows where the cube is?") == "Anne and Sally know where the cube is."
