"""The user's cache directory for tomcli, where what is built once is kept between runs (the built
parser, compiled bytecode)."""

from __future__ import annotations

import os
from pathlib import Path


def cache_home() -> Path | None:
    """`$XDG_CACHE_HOME/tomcli` (by default `~/.cache/tomcli`), or None where no absolute user cache
    directory is known (the XDG spec says to ignore a relative one)."""
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path(os.path.expanduser("~"), ".cache"))
    return base / "tomcli" if base.is_absolute() else None
