"""Where the shell keeps what was typed: `$XDG_STATE_HOME/tomcli/history`.

The XDG base directory specification puts history in the state directory, which falls
back to `~/.local/state` when `XDG_STATE_HOME` is unset or not absolute.
"""

from __future__ import annotations

import os
from pathlib import Path

from prompt_toolkit.history import FileHistory, History, InMemoryHistory

APP_NAME = "tomcli"


def state_directory() -> Path:
    configured = os.environ.get("XDG_STATE_HOME", "")
    base = (
        Path(configured)
        if configured and Path(configured).is_absolute()
        else Path.home() / ".local" / "state"
    )
    return base / APP_NAME


def history_path() -> Path:
    return state_directory() / "history"


def open_history() -> tuple[History, str | None]:
    """The file history, or (if the directory cannot be made) one in memory and why."""
    path = history_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.touch(exist_ok=True)
    except OSError as error:
        return InMemoryHistory(), f"history is not kept: cannot write {path} ({error.strerror})"
    return FileHistory(str(path)), None
