"""The history file lives in the XDG state directory."""

from __future__ import annotations

from pathlib import Path

from prompt_toolkit.history import FileHistory, InMemoryHistory

from tomcli.interfaces.shell.history import KeptHistory, history_path, open_history


def test_xdg_state_home_is_used(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    assert history_path() == tmp_path / "state" / "tomcli" / "history"
    warnings: list[str] = []
    history = open_history(warnings.append)
    assert isinstance(history, FileHistory) and warnings == []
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
    warnings: list[str] = []
    history = open_history(warnings.append)
    assert isinstance(history, InMemoryHistory) and "history is not kept" in warnings[0]


def test_a_history_file_that_is_a_directory_is_one_warning(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    history_path().mkdir(parents=True)
    warnings: list[str] = []
    history = open_history(warnings.append)
    history.append_string("Sally enters.")
    assert isinstance(history, InMemoryHistory) and len(warnings) == 1
    assert "history is not kept" in warnings[0] and "directory" in warnings[0]


def test_a_full_disk_warns_once_and_the_shell_goes_on(monkeypatch, tmp_path):
    """ "Unhandled exception in event loop" at every prompt when the disk was full."""
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    warnings: list[str] = []
    history = open_history(warnings.append)
    assert isinstance(history, KeptHistory)
    history.filename = "/dev/full"  # every write fails with ENOSPC, as on a full disk
    for line in ("Sally enters.", "Anne enters.", "Where is Sally?"):
        history.append_string(line)
    assert len(warnings) == 1 and "No space left on device" in warnings[0]
    assert list(history.get_strings()) == ["Sally enters.", "Anne enters.", "Where is Sally?"]


def test_an_unreadable_history_file_is_one_warning(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    warnings: list[str] = []
    history = open_history(warnings.append)
    history.filename = str(tmp_path)  # reading a directory fails
    assert list(history.load_history_strings()) == [] and len(warnings) == 1
