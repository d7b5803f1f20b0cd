"""`tom shell` takes the story settings `tom run` takes, from the same option objects."""

from __future__ import annotations

from typer.testing import CliRunner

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
