"""A file is written whole or not at all, keeping its permissions, leaving no temporary behind."""

from __future__ import annotations

import pytest

from tomcli.interfaces.replace_file import replace_file, replacing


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
