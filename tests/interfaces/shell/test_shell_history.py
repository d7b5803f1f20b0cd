"""The history file lives in the XDG state directory."""

from __future__ import annotations

from pathlib import Path

from prompt_toolkit.history import FileHistory, InMemoryHistory

from tomcli.interfaces.shell.history import history_path, open_history


def test_xdg_state_home_is_used(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    assert history_path() == tmp_path / "state" / "tomcli" / "history"
    history, problem = open_history()
    assert isinstance(history, FileHistory) and problem is None
    history.append_string("Where is the red cube?")
    assert "Where is the red cube?" in history_path().read_text()


def test_fallback_is_local_state_under_home(monkeypatch, tmp_path):
    monkeypatch.setenv("HOME", str(tmp_path))
    for unusable in ("", "relative/dir"):
        monkeypatch.setenv("XDG_STATE_HOME", unusable)
        assert history_path() == Path(tmp_path) / ".local" / "state" / "tomcli" / "history"


def test_an_unwritable_directory_keeps_history_in_memory(monkeypatch, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("XDG_STATE_HOME", str(blocker))
    history, problem = open_history()
    assert isinstance(history, InMemoryHistory) and "history is not kept" in (problem or "")
