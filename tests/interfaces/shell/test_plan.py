"""`:plan GOAL` in the shell: the plan shown, the story left as it was."""

from __future__ import annotations

import pytest

from tests.support.shell import SALLY_ANNE, lines, typed
from tomcli.interfaces.shell.commands import load_command_modules


@pytest.fixture(autouse=True)
def every_command() -> None:
    load_command_modules()  # `:plan` is registered by a module of its own


def test_plan_shows_the_sentences_and_their_reasons_and_tells_none():
    shell, out = typed(lines(*SALLY_ANNE, "Sally enters the room.", ":plan Sally knows where the marble is"))
    assert "Robot tells Sally that the marble is in the box." in out
    assert "# why: Robot tells Sally" in out
    assert [text for _, text in shell.session.accepted] == [*SALLY_ANNE, "Sally enters the room."]


def test_plan_without_a_goal_or_with_a_bad_one_is_an_error_and_the_shell_goes_on():
    _, out = typed(lines(*SALLY_ANNE, ":plan", ":plan Sally knows where the ball is", "Where is the marble?"))
    assert "':plan' needs a goal" in out and "no object or container called 'ball'" in out
    assert "The marble is in the box." in out
