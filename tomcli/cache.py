"""The user's cache directory for tomcli, where what is built once is kept between runs (the built
parser).

A cached parser is a pickle, and unpickling runs code: so a file is loaded only from a folder that
no one but the current user can write to (`private_cache_home`), and only if no one else can have
written the file itself (`safe_to_load`).  A shared folder such as `$TMPDIR` is never used.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import platformdirs

_OTHERS_WRITE = stat.S_IWGRP | stat.S_IWOTH


def cache_home() -> Path | None:
    """The user cache directory (`$XDG_CACHE_HOME/tomcli`, by default `~/.cache/tomcli`), or None
    where no absolute one is known (the XDG spec says to ignore a relative one) or where the default
    would lie in a home directory that does not exist (an account such as `HOME=/nonexistent`)."""
    configured = os.environ.get("XDG_CACHE_HOME", "").strip()
    if configured and not os.path.isabs(configured):
        return None
    if not configured and not os.path.isdir(os.path.expanduser("~")):
        return None
    return Path(platformdirs.user_cache_dir("tomcli", appauthor=False))


def private_cache_home() -> Path | None:
    """`cache_home`, created with mode 0700, if it is a real directory owned by the current user
    that only they can use (one no one else can write to is tightened to 0700); else None."""
    folder = cache_home()
    if folder is None:
        return None
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
        status = folder.lstat()
        if not stat.S_ISDIR(status.st_mode) or status.st_uid != os.getuid() or status.st_mode & _OTHERS_WRITE:
            return None
        if stat.S_IMODE(status.st_mode) != 0o700:
            os.chmod(folder, 0o700)
    except OSError:
        return None
    return folder


def safe_to_load(path: Path) -> bool:
    """Whether the file at `path` may be read back: absent (it will be written by us), or a regular
    file (not a link) owned by the current user that no one else may write."""
    try:
        status = path.lstat()
    except FileNotFoundError:
        return True
    except OSError:
        return False
    ours = status.st_uid == os.getuid() and not status.st_mode & _OTHERS_WRITE
    return stat.S_ISREG(status.st_mode) and ours
