"""Telling story files: replies as they come, and the first refused line placed in its file."""

from __future__ import annotations

import pytest

from tests.support.storytelling import TWO_STORIES
from tomcli.errors import TomError
from tomcli.interfaces.stories import (
    Refusal,
    asks,
    replay,
    story_files,
    story_ranges,
    tell_lines,
    tell_stories,
)
from tomcli.story.session import Session


def test_tell_lines_yields_each_reply_and_places_the_error_in_the_file():
    session = Session("<shell>")
    lines = ["A enters.", "A puts the cube in box 1.", "Where is the cube?", "B leaves."]
    told = tell_lines(session, "story.tom", lines)
    assert next(told).say == "The cube is in box 1."  # answered before the bad line is read
    with pytest.raises(TomError) as refused:
        next(told)
    assert (refused.value.source, refused.value.line, refused.value.text) == ("story.tom", 4, "B leaves.")
    assert [text for _, text in session.accepted] == ["A enters.", "A puts the cube in box 1."]


def test_replay_answers_a_file_numbering_its_lines_from_one(tmp_path):
    story = tmp_path / "s.tom"
    story.write_text("A enters.\n\nDoes A see A? => yes\n")
    (reply,) = replay(str(story))
    assert (reply.source, reply.line, reply.passed) == (str(story), 3, True)


def test_story_files_expand_directories_and_keep_the_rest(tmp_path):
    (tmp_path / "b.tom").write_text("")
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "a.tom").write_text("")
    empty = tmp_path / "empty"
    empty.mkdir()
    found = list(story_files([str(tmp_path / "sub"), "-", str(empty), str(tmp_path / "b.tom")]))
    assert found == [str(tmp_path / "sub" / "a.tom"), "-", str(empty), str(tmp_path / "b.tom")]


def test_replay_ends_a_story_at_its_refused_line_saying_how_much_was_not_read(tmp_path):
    story = tmp_path / "s.tom"
    story.write_text("A enters.\nB leaves.\nDoes A see A? => yes\n\n---\nB enters.\nDoes B see B? => yes\n")
    refusal, reply = replay(str(story))
    assert isinstance(refusal, Refusal) and refusal.unread == 1  # up to the `---`, blank lines aside
    assert (refusal.error.source, refusal.error.line) == (str(story), 2)
    assert refusal.render() == refusal.error.render() + "\n  1 more line of this story not read"
    assert (reply.line, reply.passed) == (7, True)  # the next story, numbered as the file is


def test_a_story_refused_at_its_last_line_has_nothing_unread(tmp_path):
    story = tmp_path / "s.tom"
    story.write_text("A enters.\nB leaves.\n")
    (refusal,) = replay(str(story))
    assert refusal.unread == 0 and refusal.render() == refusal.error.render()


def test_story_ranges_are_cut_at_the_story_breaks():
    assert story_ranges(TWO_STORIES.splitlines()) == [(0, 3), (4, 7)]
    assert story_ranges([]) == [(0, 0)] and story_ranges(["---"]) == [(0, 0), (1, 1)]


def test_tell_stories_leaves_the_session_with_the_last_story_each_told_on_its_own():
    session = Session("<shell>")
    replies = list(tell_stories(session, "two.tom", TWO_STORIES.splitlines()))
    assert [(r.line, r.passed) for r in replies] == [(3, True), (7, True)]
    assert session.accepted == [(5, "Bob and Ann are in the room."), (6, "Bob puts the cube in the box.")]


def test_tell_stories_places_a_refused_line_of_an_earlier_story_in_the_file():
    lines = ["A enters.", "B leaves.", "---", "C enters."]
    session = Session("<shell>")
    with pytest.raises(TomError) as refused:
        list(tell_stories(session, "two.tom", lines))
    assert (refused.value.source, refused.value.line) == ("two.tom", 2) and not session.accepted


@pytest.mark.parametrize(
    ("text", "asking"),
    [
        ("Anne leaves. Where is the marble?", True),
        ("Sally flies. Where is the marble?", True),  # (does not parse: its last sentence asks)
        ("Where is the marble", True),
        ("Anne leaves.", False),
        ("Sally flies away.", False),
    ],
)
def test_asks_finds_a_question_among_sentences(text, asking):
    assert asks(text) is asking


def test_a_refused_or_unread_line_that_asks_among_sentences_is_unanswered(tmp_path):
    """`tom run --json` gave no record for a question that shared its line with a sentence."""
    story = tmp_path / "s.tom"
    story.write_text(
        "Sally and Anne are in the room.\nSally puts the marble in the basket.\n"
        "Anne leaves. Where is the zorb?\nAnne enters. Where is the marble?\n"
    )
    (refusal,) = replay(str(story))
    assert isinstance(refusal, Refusal) and refusal.sentence and refusal.unread == 1
    assert [(u.line, u.error.split(":")[0]) for u in refusal.unanswered] == [
        (3, "line 3, column 27"),
        (4, "not read"),
    ]
    assert [r.kind for r in refusal.records()] == ["refused", "unanswered", "unanswered"]
