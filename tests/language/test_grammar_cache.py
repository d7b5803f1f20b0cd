"""Lark's built parser is kept in the user's cache directory, so a fresh `$TMPDIR` costs no rebuild."""

from __future__ import annotations

import os
from pathlib import Path

from tomcli.language import vocabulary
from tomcli.language.parser import KEPT_PARSERS, StoryParser, grammar_cache_path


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


def test_building_a_new_grammar_forgets_all_but_the_newest_older_parsers(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    folder = tmp_path / "cache" / "tomcli"
    folder.mkdir(parents=True)
    for age in range(5):  # five older grammars' parsers, the first the newest
        old = folder / f"grammar-old{age}.lark-cache"
        old.write_text("built")
        os.utime(old, (1_000_000 - age, 1_000_000 - age))
    (folder / "bytecode").mkdir()  # the rest of the cache directory is not the parser's to clean
    path = grammar_cache_path('start: "a"')
    assert sorted(p.name for p in folder.iterdir()) == [
        "bytecode",
        *(f"grammar-old{age}.lark-cache" for age in range(KEPT_PARSERS)),
    ]
    Path(path).write_text("built")
    grammar_cache_path('start: "a"')  # its own parser is there: nothing is removed
    assert len(list(folder.glob("grammar-*.lark-cache"))) == KEPT_PARSERS + 1
