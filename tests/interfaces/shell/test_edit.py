"""`:edit`: the story opened in `$EDITOR` and told again as edited, or kept as it was."""

from __future__ import annotations

import stat

import pytest

from tests.support.shell import SALLY_ANNE, lines, typed
from tomcli.interfaces.shell.commands import load_command_modules
from tomcli.interfaces.shell.state import ShellState


@pytest.fixture(autouse=True)
def every_command() -> None:
    load_command_modules()  # `:edit` is registered by a module of its own


def told(shell: ShellState) -> list[str]:
    return [text for _, text in shell.session.accepted]


def editor(tmp_path, body: str):
    script = tmp_path / "editor.sh"
    script.write_text(f"#!/bin/sh\n{body}\n")
    script.chmod(script.stat().st_mode | stat.S_IEXEC)
    return str(script)


def test_edit_opens_the_story_in_editor_and_tells_the_edited_story(tmp_path, monkeypatch):
    monkeypatch.setenv("EDITOR", editor(tmp_path, "sed -i '$d' \"$1\""))  # the last line deleted
    shell, out = typed(lines(*SALLY_ANNE, ":edit", "Where is the marble?"))
    assert told(shell) == SALLY_ANNE[:3] and "The marble is in the basket." in out
    assert "edited: the story is told again (3 lines)" in out


def test_edit_with_an_editor_that_fails_or_is_unset_keeps_the_story(tmp_path, monkeypatch):
    monkeypatch.setenv("EDITOR", editor(tmp_path, "exit 3"))
    monkeypatch.delenv("VISUAL", raising=False)
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "the editor" in out and "exit status 3" in out and told(shell) == SALLY_ANNE
    monkeypatch.delenv("EDITOR")
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "$EDITOR is not set" in out and told(shell) == SALLY_ANNE
    monkeypatch.setenv("EDITOR", "'vi")
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "$EDITOR cannot be read as a command" in out and told(shell) == SALLY_ANNE
    monkeypatch.setenv("EDITOR", str(tmp_path / "no-such-editor"))
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "cannot start the editor" in out and told(shell) == SALLY_ANNE


def test_edit_that_breaks_the_story_keeps_the_story_as_it_was(tmp_path, monkeypatch):
    monkeypatch.setenv("EDITOR", editor(tmp_path, "echo 'Sally mvoes.' >> \"$1\""))
    monkeypatch.delenv("VISUAL", raising=False)
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "unexpected word 'mvoes'" in out and "the story is as it was" in out
    assert told(shell) == SALLY_ANNE
