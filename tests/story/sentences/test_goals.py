"""Desires: `Anne wants the marble.` changes no belief, and is what `What will Anne do?` reads."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.support.storytelling import answer, say, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line

STORY = """Anne and Sally are in the room.
Anne puts the marble in the basket.
Anne leaves the room.
Sally moves the marble to the box.
"""


@pytest.mark.parametrize(
    "sentence", ["Anne wants the marble.", "Anne is looking for the marble.", "Anne needs the marble."]
)
def test_each_way_of_saying_a_desire_reads_as_one(sentence):
    assert parse_line(sentence) == (ast.Desire(ast.Name("Anne"), ast.Name("marble")),)


def test_a_desire_is_remembered_and_changes_no_belief():
    session = tell(STORY)
    story = session.story
    before = (story.events, story.engine_name, story.world.location.copy())
    session.feed("Anne wants the marble.")
    assert story.world.desires == {"Anne": ("marble",)}
    assert (story.events, story.engine_name, story.world.location) == before


def test_wanting_two_things_keeps_both_in_the_order_told():
    session = tell(STORY + "Anne wants the marble.\nAnne wants the ball.\nAnne wants the marble.")
    assert session.story.world.desires["Anne"] == ("marble", "ball")


def test_wanting_a_container_is_refused_with_a_hint_and_the_story_kept():
    session = tell(STORY)
    told = session.story.mark()
    with pytest.raises(TomError) as refused:
        session.story.tell(parse_line("Sally wants the box.")[0])
    assert "container" in refused.value.message and refused.value.hint
    assert session.story.mark() == told and session.story.world.desires == {}


def test_a_desire_survives_a_story_told_again():
    session = tell(STORY + "Anne wants the marble.")
    session.story.rollback(session.story.mark())  # nothing to take back
    session.feed("Sally puts the ball in the basket.")
    session.story.rollback(session.story.mark() - 1)
    assert session.story.world.desires == {"Anne": ("marble",)}


@given(st.sampled_from(["wants", "needs", "is looking for", "was looking for", "wanted"]))
def test_every_form_of_the_verb_names_the_same_object(verb):
    (desire,) = parse_line(f"Sally {verb} the red cube.")
    assert isinstance(desire, ast.Desire) and desire.obj.text == "red cube"


def test_a_desire_of_someone_the_story_never_brought_in_is_refused():
    """Guards against a confident wrong answer: `Bob wants the marble.` made up a Bob who had never
    been in the room, and `Who knows where the marble is?` then counted him among those who know."""
    session = tell("Sally and Anne are in the room.\nThe marble is in the basket.")
    with pytest.raises(TomError, match="Bob is not in the story yet, so cannot want the marble"):
        session.feed("Bob wants the marble.", 3)
    assert say(session, "Who knows where the marble is?") == "Anne and Sally know where the marble is."


@pytest.mark.parametrize(
    ("coming", "comers"),
    [
        ("Sally comes back and wants to play with her marble.", ("Sally",)),
        ("Sally and Anne come back and want the marble.", ("Sally", "Anne")),
    ],
)
def test_coming_back_and_wanting_is_the_coming_then_each_one_s_desire(coming, comers):
    story = "Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally and Anne leave.\n"
    together, apart = tell(story + coming), tell(story)
    for agent in comers:
        apart.feed(f"{agent} enters again.")
    for agent in comers:
        apart.feed(f"{agent} wants the marble.")
    for question in ("What will Sally do?", "What will Anne do?", "Who is in the room?"):
        assert say(together, question) == say(apart, question)
    assert answer(together, "Who is in the room?") == comers
