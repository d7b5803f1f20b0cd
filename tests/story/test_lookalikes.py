"""New names that look like typos of known ones (slips): warned of, or refused with `strict`."""

from __future__ import annotations

import pytest

from tests.support.storytelling import tell
from tomcli.errors import TomError
from tomcli.story.lookalikes import Lookalikes, as_warning, one_edit_apart
from tomcli.story.session import Session

STORY = """
Sally and Anne are in the room.
Sally puts the ball in box 1.
"""


@pytest.mark.parametrize(
    ("a", "b", "apart"),
    [
        ("teh", "the", True),  # two letters swapped
        ("ball", "bell", True),  # one changed
        ("ball", "bal", True),  # one dropped
        ("bal", "ball", True),  # one added
        ("ball", "ball", False),
        ("abcd", "badc", False),
        ("ball", "balloon", False),
        ("cube", "cubes", True),
    ],
)
def test_one_edit_apart(a, b, apart):
    assert one_edit_apart(a, b) is apart


@pytest.mark.parametrize(
    ("new", "known"),
    [
        ("teh ball", "the ball"),  # a misspelt article before a known name
        ("he ball", "the ball"),
        ("red cub", "red cube"),
        ("red cuba", "red cube"),
        ("bx 1", "box 1"),
        ("sallly", "Sally"),
        ("box 2", None),  # numbers make names distinct by design
        ("box 12", None),
        ("cat", None),  # too short to tell a slip from a choice
        ("ball", None),  # known, not new
        ("green apple", None),
    ],
)
def test_lookalikes_find_a_known_name_one_slip_away(new, known):
    index = Lookalikes()
    for key, display in [("ball", "ball"), ("box 1", "box 1"), ("red cube", "red cube"), ("sally", "Sally")]:
        index.add(key, display)
    index.add("hat", "hat")
    assert index.near(new) == known


def test_a_typo_of_a_known_name_is_warned_of_and_accepted():
    session = tell(STORY)
    replies = session.feed("Sally moves teh ball to box 2. Where is the ball?", 3)
    (slip,) = session.warnings
    assert slip.message == "'teh ball' is a new name, one typo away from 'the ball'"
    assert (slip.source, slip.line, slip.column, slip.width) == ("<test>", 3, 13, 8)
    assert slip.hint == "did you mean 'the ball'? (--strict refuses such a name)"
    assert as_warning(slip).startswith("<test>:3:13: warning: 'teh ball' is a new name")
    assert "--strict" in as_warning(slip)
    assert "teh ball" in session.story.world.things
    assert replies[0].answer.value == ("box 1",)


def test_warnings_are_the_last_lines_only():
    session = tell(STORY)
    session.feed("Salyl enters.")
    assert [w.message for w in session.warnings] == ["'Salyl' is a new name, one typo away from 'Sally'"]
    session.feed("Salyl leaves.")
    assert session.warnings == ()


def test_strict_refuses_the_typo_and_keeps_the_story():
    session = Session("<test>", strict=True)
    for number, line in enumerate(STORY.strip().splitlines(), start=1):
        session.feed(line, number)
    told = session.story.statements
    with pytest.raises(TomError) as caught:
        session.feed("Sally moves teh ball to box 2.", 3)
    assert caught.value.message == "'teh ball' is a new name, one typo away from 'the ball'"
    assert caught.value.column == 13
    assert session.story.statements == told and "teh ball" not in session.story.world.things


def test_articles_create_no_names():
    session = tell("Sally enters.\nSally puts a ball in a box.")
    assert list(session.story.world.things) == ["ball", "box"]
    (reply,) = session.feed("Where is the ball?")
    assert reply.answer.value == ("box",)


def test_retelling_the_story_repeats_no_old_warning():
    """A refused line retells the story: the slips of the lines told again are not the new line's."""
    session = tell(STORY + "Sally moves teh ball to box 2.")
    with pytest.raises(TomError):
        session.feed("Sally puts the ball in box 1. Bob leaves.")
    session.feed("Anne leaves.")
    assert session.warnings == ()


def test_numbered_and_short_names_never_warn():
    session = tell("Sally enters.\nSally puts the cat in box 1.\nSally puts the hat in box 2.")
    session.feed("Sally puts obj 7 in box 3.")
    session.feed("Sally puts obj 8 in box 4.")
    assert session.warnings == ()


ROOMS = "Sally entered the kitchen.\nAnne entered the kitchen.\nSally exited the kitchen.\n"


@pytest.mark.parametrize(
    ("line", "column"),
    [("Sally entered the kithcen.", 19), ("Sally is in the kitchn.", 17)],
)
def test_a_room_one_slip_from_a_known_room_is_warned_of_and_refused_with_strict(line, column):
    session = tell(ROOMS)
    session.feed(line, 4)
    (warning,) = session.warnings
    assert "one typo away from 'kitchen'" in warning.message and warning.column == column
    strict = Session("<test>", strict=True)
    for number, told in enumerate(ROOMS.splitlines(), start=1):
        strict.feed(told, number)
    with pytest.raises(TomError, match="one typo away from 'kitchen'"):
        strict.feed(line, 4)
    assert list(strict.story.world.room_names) == ["kitchen"]
    session.feed("Anne entered the pantry.", 5)  # a room of its own
    assert session.warnings == ()
