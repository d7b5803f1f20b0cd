"""The model queries (tomcli/story/queries.py): the announcements' (Section 6.3), where
something really is, and knowing where, which needs a container."""

from __future__ import annotations

import pytest

from tests.story.questions.test_forms import FALSE_BELIEF, asked
from tests.support.storytelling import tell
from tomcli.errors import TomError
from tomcli.story.queries import pick_up_query, reach_query, solutions, whereabouts


@pytest.fixture(params=["view", "explicit"])
def session(request):
    return tell(FALSE_BELIEF, request.param)


def test_the_announcement_queries_are_the_papers(session):
    pick_up = pick_up_query("Sally", "marble")
    assert str(pick_up) == "In(marble, x) ∧ ¬B_Sally In(marble, x)"
    assert solutions(session.story, pick_up) == ("box",)
    assert solutions(session.story, pick_up_query("Anne", "marble")) == ()
    reach = reach_query("Sally", "basket")
    assert str(reach) == "¬In(x, basket) ∧ B_Sally In(x, basket)"
    assert solutions(session.story, reach) == ("marble",)
    assert solutions(session.story, reach_query("Sally", "box")) == ()


def test_whereabouts_is_reality(session):
    assert whereabouts(session.story, "marble") == ("box",)
    session.feed("Anne takes the marble out of the box.")
    assert whereabouts(session.story, "marble") == ()


def test_knowing_where_needs_a_container():
    session = tell("Sally entered the kitchen.")  # a room is a thing, but no container
    with pytest.raises(TomError, match="there is no container in the story yet"):
        asked(session, "Does Sally know where the kitchen is?")
