"""A new name one typo away from a known one, or one a sentence takes as known though no sentence
introduced it: `run`, `check`, `listen` and `shell` warn on stderr and go on; with `--strict` each
refuses the line."""

from __future__ import annotations

import pytest

from tests.support.cli import tom

TYPO = b"Sally enters.\nSally puts the ball in box 1.\nSally moves teh ball to box 2.\nWhere is the ball?\n"
WARNING = "3:13: warning: 'teh ball' is a new name, one typo away from 'the ball'"
ERROR = "3:13: error: 'teh ball' is a new name, one typo away from 'the ball'"
# `cup` is no slip of a known name: nothing introduced it before Sally moved it.
UNKNOWN = TYPO.replace(b"teh ball", b"the cup")
NEW = "3:17: warning: 'cup' is a new object: no earlier sentence introduced it"
STRICT = "3:17: error: 'cup' is a new object: no earlier sentence introduced it"


STORIES = pytest.mark.parametrize(
    ("story", "warning", "error"), [(TYPO, WARNING, ERROR), (UNKNOWN, NEW, STRICT)]
)


@STORIES
@pytest.mark.parametrize("command", [["run", "-"], ["listen"], ["shell"]])
def test_a_typo_is_warned_of_on_stderr_and_the_story_goes_on(command, story, warning, error):
    result = tom(*command, stdin=story)
    assert result.returncode == 0, result.stderr
    assert warning in result.stderr.decode()
    assert "The ball is in box 1." in result.stdout.decode()


@STORIES
@pytest.mark.parametrize("command", [["run", "-"], ["check", "-"], ["listen"], ["shell"]])
def test_strict_makes_the_typo_an_error(command, story, warning, error):
    result = tom(*command, "--strict", stdin=story)
    assert error in result.stderr.decode()
    assert "warning:" not in result.stderr.decode()
    if command[0] != "listen":  # listen apologises and listens on
        assert result.returncode == 1


@STORIES
def test_check_warns_of_a_typo_without_failing(story, warning, error):
    story = story.replace(b"Where is the ball?", b"Where is the ball? => box 1")
    result = tom("check", "-", stdin=story)
    assert result.returncode == 0, result.stdout
    assert warning in result.stderr.decode()
