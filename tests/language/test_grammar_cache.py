"""Lark's built parser is kept in the user's cache directory, so a fresh `$TMPDIR` costs no rebuild."""

from __future__ import annotations

from pathlib import Path

from tomcli.language import vocabulary
from tomcli.language.parser import StoryParser, grammar_cache_path


def test_the_cache_lives_in_the_user_cache_directory_keyed_by_the_grammar(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    grammar = vocabulary.grammar_path().read_text(encoding="utf-8")
    path = grammar_cache_path(grammar)
    assert isinstance(path, str) and Path(path).parent == tmp_path / "cache" / "tomcli"
    assert grammar_cache_path(grammar) == path != grammar_cache_path(grammar + "\n// changed\n")


def test_a_parser_writes_its_cache_there_and_reads_it_back(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setenv("TMPDIR", str(tmp_path / "tmp"))
    first = StoryParser().parse("Sally enters the room.")
    [written] = (tmp_path / "cache" / "tomcli").iterdir()
    assert written.stat().st_size > 0
    assert StoryParser().parse("Sally enters the room.") == first


def test_without_a_writable_cache_directory_lark_uses_its_temporary_file(tmp_path, monkeypatch):
    blocked = tmp_path / "file"
    blocked.write_text("not a directory")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocked))
    assert grammar_cache_path('start: "a"') is True
