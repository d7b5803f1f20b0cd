"""Where the shell keeps its files: the user's state directory (`platformdirs`; on Linux
`$XDG_STATE_HOME/tomcli/`): history, and the stories left unsaved.

The XDG base directory specification puts history in the state directory, which falls
back to `~/.local/state` when `XDG_STATE_HOME` is unset or not absolute.  A history file
that cannot be read or written (a directory, a full disk) costs one warning: the shell goes
on with the history of this session only.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Callable, Iterable
from datetime import datetime
from pathlib import Path

import platformdirs
from prompt_toolkit.history import FileHistory, History, InMemoryHistory

APP_NAME = "tomcli"
UNSAVED = "unsaved-*.tom"


def state_directory() -> Path:
    configured = os.environ.get("XDG_STATE_HOME", "").strip()
    if configured and not os.path.isabs(configured):  # the XDG spec says to ignore a relative one
        return Path.home() / ".local" / "state" / APP_NAME
    return Path(platformdirs.user_state_dir(APP_NAME, appauthor=False))


def history_path() -> Path:
    return state_directory() / "history"


def autosave_path() -> Path:
    """Where this session keeps a story left without saving: a file of its own, named by the
    time, so that the next session's never overwrites it."""
    folder = state_directory()
    stamp = datetime.now().strftime("%Y-%m-%dT%H-%M-%S")
    names = itertools.chain([f"unsaved-{stamp}"], (f"unsaved-{stamp}-{n}" for n in itertools.count(2)))
    return next(path for name in names if not (path := folder / f"{name}.tom").exists())


def newest_unsaved() -> Path | None:
    """The story kept last by a session left without saving, if any is still there."""

    def modified(path: Path) -> float:
        try:
            return path.stat().st_mtime
        except OSError:
            return 0.0

    return max(state_directory().glob(UNSAVED), key=modified, default=None)


def open_history(warn: Callable[[str], None]) -> History:
    """The file history, or (if the file cannot be made) one in memory, with a warning why."""
    path = history_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.is_dir():
            raise IsADirectoryError(21, "it is a directory")
        path.touch(exist_ok=True)
    except OSError as error:
        warn(_not_kept(path, error))
        return InMemoryHistory()
    return KeptHistory(path, warn)


class KeptHistory(FileHistory):
    """A `FileHistory` that, when the file fails, warns once and keeps this session's lines in memory."""

    def __init__(self, path: Path, warn: Callable[[str], None]) -> None:
        super().__init__(str(path))
        self.path = path
        self.warn = warn
        self.failed = False

    def load_history_strings(self) -> Iterable[str]:
        try:
            return list(super().load_history_strings())
        except OSError as error:
            self._fail(error)
            return []

    def store_string(self, string: str) -> None:
        if self.failed:
            return
        try:
            super().store_string(string)
        except OSError as error:
            self._fail(error)

    def _fail(self, error: OSError) -> None:
        if not self.failed:
            self.failed = True
            self.warn(_not_kept(self.path, error))


def _not_kept(path: Path, error: OSError) -> str:
    return f"history is not kept: cannot write {path} ({error.strerror or error})"
