"""Files written whole or not at all, and what is not a plain file: a FIFO or a device is written
to, never renamed over; a symlink is written through; a read-only file is refused."""

from __future__ import annotations

import os
import stat
import threading
from contextlib import suppress
from pathlib import Path

import pytest

from tomcli.interfaces.replace_file import replace_file, replacing


def test_a_fifo_is_written_to_and_stays_a_fifo(tmp_path: Path):
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    received: list[bytes] = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_bytes()), daemon=True)
    reader.start()
    replace_file(fifo, b"hello\n")
    reader.join(timeout=10)
    assert received == [b"hello\n"]
    assert stat.S_ISFIFO(fifo.stat().st_mode) and os.listdir(tmp_path) == ["out.fifo"]


@pytest.mark.skipif(os.geteuid() != 0, reason="making a device node needs root")
def test_a_character_device_is_written_to_never_replaced(tmp_path: Path):
    null = tmp_path / "null"
    os.mknod(null, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # a /dev/null of our own
    with suppress(PermissionError):  # a file system mounted nodev refuses to open it: still untouched
        replace_file(null, b"gone\n")
    assert stat.S_ISCHR(null.stat().st_mode) and os.listdir(tmp_path) == ["null"]


def test_a_symlink_is_written_through(tmp_path: Path):
    target = tmp_path / "real.xml"
    target.write_text("old\n")
    link = tmp_path / "link.xml"
    link.symlink_to(target)
    replace_file(link, b"new\n")
    assert link.is_symlink() and target.read_text() == "new\n"
    assert sorted(os.listdir(tmp_path)) == ["link.xml", "real.xml"]


def test_a_dangling_symlink_creates_its_target(tmp_path: Path):
    link = tmp_path / "link.xml"
    link.symlink_to(tmp_path / "made.xml")
    replace_file(link, b"new\n")
    assert link.is_symlink() and (tmp_path / "made.xml").read_text() == "new\n"


def test_a_read_only_file_is_refused_and_kept(tmp_path: Path):
    kept = tmp_path / "kept.xml"
    kept.write_text("precious\n")
    kept.chmod(0o444)
    with pytest.raises(PermissionError, match="read-only"):
        replace_file(kept, b"overwritten\n")
    assert kept.read_text() == "precious\n" and os.listdir(tmp_path) == ["kept.xml"]


def test_writes_a_new_file_and_replaces_an_old_one(tmp_path):
    path = tmp_path / "story.tom"
    replace_file(path, b"first\n")
    replace_file(path, "second ✓\n".encode())
    assert path.read_text(encoding="utf-8") == "second ✓\n"
    assert [p.name for p in tmp_path.iterdir()] == ["story.tom"]


def test_keeps_the_old_files_permissions(tmp_path):
    path = tmp_path / "story.tom"
    path.write_text("old")
    path.chmod(0o640)
    replace_file(path, b"new")
    assert path.stat().st_mode & 0o777 == 0o640


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "story.tom"
    path.write_text("old")
    with pytest.raises(OSError, match="disk full"), replacing(path) as handle:
        handle.write("half")
        raise OSError("disk full")
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["story.tom"]


def test_a_missing_folder_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        replace_file(tmp_path / "absent" / "story.tom", b"text")
