"""Write a file whole or not at all: a temporary file in the same folder, renamed over the old one.

A full disk or an interrupted write then leaves the old file as it was, never a fragment.  What is
not a plain file is never renamed over: a FIFO or a device (`/dev/null`, `/dev/stdout`) is written
to as it is, a symlink is written through (its target replaced), and a read-only file is refused.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import TextIO

READ_ONLY = "the file is read-only (make it writable, or choose another name)"


@contextmanager
def replacing(path: Path) -> Iterator[TextIO]:
    """A UTF-8 text file to write `path` through (its `.buffer` takes bytes); renamed over `path`
    once all is written, keeping an existing file's permissions, and removed if anything fails
    (an `OSError` is raised as it came; a read-only file is a `PermissionError`)."""
    target = path.resolve()  # a symlink's target, which is replaced and the link kept
    status = _status(target)
    if status is not None and _read_only(target, status):
        raise PermissionError(errno.EACCES, READ_ONLY, str(path))
    if status is not None and not stat.S_ISREG(status.st_mode):
        with _closed_after(target.open("w", encoding="utf-8")) as special:  # never renamed over
            yield special
        return
    descriptor, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with _closed_after(os.fdopen(descriptor, "w", encoding="utf-8")) as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(temporary, _mode(status))
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


@contextmanager
def _closed_after(handle: TextIO) -> Iterator[TextIO]:
    """`handle`, closed at the end; after a failure, closed without a second error from flushing
    what could not be written (a full disk), so that the first error is the one reported."""
    try:
        yield handle
    except BaseException:
        with suppress(OSError):
            handle.close()
        raise
    handle.close()


def replace_file(path: Path, data: bytes) -> None:
    """Write `data` to `path` atomically; raises `OSError`."""
    with replacing(path) as handle:
        handle.buffer.write(data)


def _status(path: Path) -> os.stat_result | None:
    try:
        return path.stat()
    except FileNotFoundError:
        return None


def _read_only(path: Path, status: os.stat_result) -> bool:
    """Not writable by us, or by anyone (root may write anything, yet 0444 still says: keep it)."""
    return not os.access(path, os.W_OK) or not status.st_mode & 0o222


def _mode(status: os.stat_result | None) -> int:
    """The old file's permissions, or what the umask gives a new file."""
    if status is not None:
        return status.st_mode & 0o777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask
