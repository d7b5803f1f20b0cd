"""Telling story files: replies as they come, and the first refused line placed in its file."""

from __future__ import annotations

import pytest

from tomcli.errors import TomError
from tomcli.interfaces.stories import Refusal, replay, story_files, tell_lines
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
