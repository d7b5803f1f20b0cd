"""`tom shell` (and plain `tom`): the shell in batch mode, started with a story or `--strict`."""

from __future__ import annotations

import pytest

from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS

SALLY_ANNE = b"Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.\n"
SALLY_ANNE += b"Anne moves the marble to the box.\nWhere will Sally look for the marble?\n"


@pytest.fixture(autouse=True)
def private_state_directory(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))


@pytest.mark.parametrize("command", [["shell"], []])
def test_piped_lines_are_told_and_answered(command):
    ran = tom(*command, stdin=SALLY_ANNE)
    assert ran.returncode == 0, ran.stderr
    assert "Sally will look for the marble in the basket." in ran.stdout.decode()


def test_a_story_given_is_told_first():
    ran = tom("shell", "--story", str(SCENARIOS / "sally_anne.tom"), stdin=b"Where is the red cube?\n")
    assert ran.returncode == 0, ran.stderr
    assert ran.stdout.decode().splitlines()[-1].strip() == "The red cube is in box 2."
