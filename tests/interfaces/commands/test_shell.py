"""`tom shell` takes the story settings `tom run` takes, from the same option objects."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS, TWO_STORIES
from tomcli.interfaces.cli import app
from tomcli.interfaces.shell import app as shell_app
from tomcli.language.ast import TrustPolicy
from tomcli.story.session import Limits


def test_shell_takes_containers_trust_max_worlds_strict_and_timeout(monkeypatch):
    """`tom shell` had no --containers, --trust, --max-worlds."""
    started = []
    monkeypatch.setattr(shell_app, "start", lambda voice, story, session: started.append(session) or 0)
    args = ["shell", "--containers", "open", "--trust", "nobody", "--max-worlds", "9", "--strict"]
    result = CliRunner().invoke(app, [*args, "--timeout", "2.5"])
    assert result.exit_code == 0, result.output
    session = started[0]
    assert session.open_containers and session.trust is TrustPolicy.nobody and session.strict
    assert session.limits == Limits(max_worlds=9, timeout=2.5) and session.story.max_worlds == 9


def test_shell_defaults_are_those_of_run(monkeypatch):
    started = []
    monkeypatch.setattr(shell_app, "start", lambda voice, story, session: started.append(session) or 0)
    assert CliRunner().invoke(app, ["shell"]).exit_code == 0
    session = started[0]
    assert not session.open_containers and session.trust is TrustPolicy.everyone and not session.strict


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


def test_shell_story_option_reads_a_file_of_several_stories(tmp_path):
    story = tmp_path / "two.tom"
    story.write_text(TWO_STORIES)
    result = tom("shell", "--story", str(story), stdin=b"Where is the cube?\nWhere is the marble?\n")
    out = result.stdout.decode() + result.stderr.decode()
    assert "loaded 2 lines" in out and out.count("The cube is in the box.") == 2
    assert "no object or container called 'marble'" in out
