"""The user's cache directory: `$XDG_CACHE_HOME/tomcli`, `~/.cache/tomcli`, or none for a relative one."""

from __future__ import annotations

from pathlib import Path

from tomcli.cache import cache_home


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
