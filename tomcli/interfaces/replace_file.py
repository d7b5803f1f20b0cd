"""Write a file whole or not at all: a temporary file in the same folder, renamed over the old one.

A full disk or an interrupted write then leaves the old file as it was, never a fragment.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TextIO


@contextmanager
def replacing(path: Path) -> Iterator[TextIO]:
    """A UTF-8 text file to write `path` through (its `.buffer` takes bytes); renamed over `path`
    once all is written, keeping an existing file's permissions, and removed if anything fails
    (an `OSError` is raised as it came)."""
    descriptor, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(temporary, _mode(path))
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def replace_file(path: Path, data: bytes) -> None:
    """Write `data` to `path` atomically; raises `OSError`."""
    with replacing(path) as handle:
        handle.buffer.write(data)


def _mode(path: Path) -> int:
    """The old file's permissions, or what the umask gives a new file."""
    try:
        return path.stat().st_mode & 0o777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask
