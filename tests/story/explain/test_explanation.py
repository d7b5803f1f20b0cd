"""What an explanation is (tomcli/story/explain/explanation.py): read from the records of the
engine in use, by engine name, or said to be unavailable on an engine that keeps none."""

from __future__ import annotations

from tests.story.explain.test_view import SALLY_ANNE
from tests.support.storytelling import say, told
from tomcli.story.explain.explanation import UNAVAILABLE
from tomcli.story.session import Session


def test_stories_on_the_general_engine_are_explained_from_its_records():
    """(tests/story/explain/test_general.py has the general engine's explanations.)"""
    session = told(f"{SALLY_ANNE}\nSally enters the room.\nAnne tells Sally that the cube is in box 2.")
    assert say(session, "Why does Sally believe the cube is in box 2?") == (
        "Sally believed Anne: Anne told Sally that the cube is in box 2 (line 6)."
    )


def test_an_engine_without_records_says_the_explanation_is_not_available():
    session = Session("<test>", engines=("explicit",))
    for number, line in enumerate(SALLY_ANNE.splitlines(), start=1):
        session.feed(line, number)
    assert say(session, "Why does Sally believe the cube is in box 1?") == UNAVAILABLE
