"""The user's cache directory: `$XDG_CACHE_HOME/tomcli`, `~/.cache/tomcli`, or none for a relative one
or a home that does not exist; a private folder of it, and which files in it may be loaded."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tomcli.cache import cache_home, private_cache_home, safe_to_load


def test_the_cache_lives_under_xdg_cache_home(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache_home() == tmp_path / "tomcli"


def test_without_xdg_cache_home_it_is_under_the_home_directory(monkeypatch, tmp_path):
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    assert cache_home() == Path(tmp_path, ".cache", "tomcli")


def test_a_relative_xdg_cache_home_is_ignored(monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/cache")
    assert cache_home() is None


def test_a_home_that_does_not_exist_has_no_cache(monkeypatch, tmp_path):
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path / "nonexistent"))
    assert cache_home() is None
    assert not (tmp_path / "nonexistent").exists()


def test_the_private_folder_is_made_for_the_user_alone(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    folder = private_cache_home()
    assert folder == tmp_path / "tomcli" and folder.stat().st_mode & 0o777 == 0o700


def test_a_folder_others_may_write_is_not_private(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "tomcli").mkdir(mode=0o777)
    (tmp_path / "tomcli").chmod(0o777)
    assert private_cache_home() is None


def test_a_linked_folder_is_not_private(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "elsewhere").mkdir(mode=0o700)
    (tmp_path / "tomcli").symlink_to(tmp_path / "elsewhere")
    assert private_cache_home() is None


def test_only_own_regular_files_no_one_else_may_write_are_loaded(tmp_path):
    own = tmp_path / "own"
    own.write_text("built")
    own.chmod(0o644)
    assert safe_to_load(own) and safe_to_load(tmp_path / "absent")
    own.chmod(0o664)
    assert not safe_to_load(own)
    (tmp_path / "link").symlink_to(tmp_path / "absent")
    assert not safe_to_load(tmp_path / "link")


@pytest.mark.skipif(os.getuid() != 0, reason="only root can give a file to another user")
def test_a_file_someone_else_owns_is_not_loaded(tmp_path):
    theirs = tmp_path / "theirs"
    theirs.write_text("built")
    theirs.chmod(0o644)
    os.chown(theirs, 4242, -1)
    assert not safe_to_load(theirs)
