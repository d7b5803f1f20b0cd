"""Lark's built parser is kept in the user's private cache directory, so a fresh `$TMPDIR` costs no
rebuild; a cached parser is unpickled, so nothing is ever loaded from a folder or a file that
someone else could have written (the parser is then built without a cache)."""

from __future__ import annotations

import getpass
import hashlib
import os
import pickle
import sys
import tempfile
from pathlib import Path

import lark
import pytest

from tomcli.language import vocabulary
from tomcli.language.grammar_cache import KEPT_PARSERS, grammar_cache_path
from tomcli.language.parser import StoryParser

OTHER_USER = 4242  # a uid that is not ours, for files someone else planted


class Planted:
    """A pickle that, once loaded, creates `marker`: proof that the file was unpickled."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[object, tuple[str]]:
        return os.mkdir, (str(self.marker),)


def plant(path: Path, marker: Path) -> None:
    """Write a cache file as Lark reads one (a hash line, then pickles) that creates `marker`."""
    path.write_bytes(b"0" * 64 + b"\n" + pickle.dumps(Planted(marker)))


def lark_temporary_cache(grammar: str) -> Path:
    """The file Lark's `cache=True` reads for the story parser's options: in `$TMPDIR`, named
    after the user and a hash of the grammar and options (lark/lark.py)."""
    options = "parserlalr" + "lexercontextual" + "maybe_placeholdersFalse" + "cacheTrue"
    key = grammar + options + lark.__version__ + str(sys.version_info[:2])
    digest = hashlib.sha256(key.encode()).hexdigest()
    name = f".lark_cache_{getpass.getuser()}_{digest}_{sys.version_info[0]}_{sys.version_info[1]}.tmp"
    return Path(tempfile.gettempdir(), name)


@pytest.fixture
def temporary(tmp_path, monkeypatch) -> Path:
    """A `$TMPDIR` of the test's own, with a planted parser at the path Lark's `cache=True` reads."""
    folder = tmp_path / "tmp"
    folder.mkdir()
    monkeypatch.setenv("TMPDIR", str(folder))
    monkeypatch.setattr(tempfile, "tempdir", None)  # gettempdir reads $TMPDIR again
    grammar = vocabulary.grammar_path().read_text(encoding="utf-8")
    plant(lark_temporary_cache(grammar), tmp_path / "unpickled-from-tmp")
    return folder


def assert_parses_without_loading(tmp_path: Path) -> None:
    """The story parser is built, without loading anything planted (end to end: a full build)."""
    assert StoryParser().parse("Sally enters the room.")
    assert not list(tmp_path.glob("unpickled-*"))


def assert_not_used(tmp_path: Path) -> None:
    """There is no cache path for the story grammar, which is what makes `StoryParser` build
    without a cache (shown end to end by the tests that call `assert_parses_without_loading`),
    and nothing planted was loaded."""
    assert grammar_cache_path(vocabulary.grammar_path().read_text(encoding="utf-8")) is None
    assert not list(tmp_path.glob("unpickled-*"))


def test_the_cache_lives_in_the_user_cache_directory_keyed_by_the_grammar(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    grammar = vocabulary.grammar_path().read_text(encoding="utf-8")
    path = grammar_cache_path(grammar)
    assert isinstance(path, str) and Path(path).parent == tmp_path / "cache" / "tomcli"
    assert grammar_cache_path(grammar) == path != grammar_cache_path(grammar + "\n// changed\n")


def test_the_cache_directory_is_created_for_the_user_alone(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    grammar_cache_path('start: "a"')
    status = (tmp_path / "cache" / "tomcli").stat()
    assert status.st_mode & 0o777 == 0o700 and status.st_uid == os.getuid()


def test_a_parser_writes_its_cache_there_and_reads_it_back(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setenv("TMPDIR", str(tmp_path / "tmp"))
    first = StoryParser().parse("Sally enters the room.")
    [written] = (tmp_path / "cache" / "tomcli").iterdir()
    assert written.stat().st_size > 0
    assert StoryParser().parse("Sally enters the room.") == first


def test_the_exact_file_lark_would_read_in_tmpdir_is_never_loaded(tmp_path, monkeypatch, temporary):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    assert_parses_without_loading(tmp_path)


def test_a_planted_file_of_lark_would_be_loaded_by_its_own_temporary_cache(tmp_path, temporary):
    """The attack the checks stop: Lark's `cache=True` unpickles whatever sits at its path."""
    grammar = vocabulary.grammar_path().read_text(encoding="utf-8")
    lark.Lark(grammar, parser="lalr", lexer="contextual", maybe_placeholders=False, cache=True)
    assert (tmp_path / "unpickled-from-tmp").is_dir()


def test_with_a_relative_xdg_cache_home_there_is_no_cache_and_nothing_loads(tmp_path, monkeypatch, temporary):
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/cache")
    assert grammar_cache_path('start: "a"') is None
    assert_not_used(tmp_path)


def test_with_a_home_that_does_not_exist_the_parser_works_and_loads_nothing(tmp_path, monkeypatch, temporary):
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setenv("HOME", "/nonexistent")
    if os.path.exists("/nonexistent"):
        pytest.skip("this machine has a /nonexistent")
    assert grammar_cache_path('start: "a"') is None
    assert_parses_without_loading(tmp_path)
    assert not os.path.exists("/nonexistent")


def test_without_a_usable_cache_directory_there_is_no_cache(tmp_path, monkeypatch):
    blocked = tmp_path / "file"
    blocked.write_text("not a directory")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocked))
    assert grammar_cache_path('start: "a"') is None


def planted_cache_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The story parser's cache file in the user cache directory, planted to create a marker."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    grammar = vocabulary.grammar_path().read_text(encoding="utf-8")
    path = grammar_cache_path(grammar)
    assert path is not None
    plant(Path(path), tmp_path / "unpickled-from-cache")
    return Path(path)


def test_a_cache_file_others_may_write_is_not_loaded(tmp_path, monkeypatch, temporary):
    planted_cache_file(tmp_path, monkeypatch).chmod(0o666)
    assert_parses_without_loading(tmp_path)


def test_a_cache_file_someone_else_owns_is_not_loaded(tmp_path, monkeypatch, temporary):
    path = planted_cache_file(tmp_path, monkeypatch)
    path.chmod(0o644)
    if os.getuid() != 0:
        pytest.skip("only root can give a file to another user")
    os.chown(path, OTHER_USER, -1)
    assert_not_used(tmp_path)


def test_a_linked_cache_file_is_not_loaded(tmp_path, monkeypatch, temporary):
    path = planted_cache_file(tmp_path, monkeypatch)
    elsewhere = tmp_path / "elsewhere"
    path.rename(elsewhere)
    path.symlink_to(elsewhere)
    assert_not_used(tmp_path)


def test_a_cache_folder_others_may_write_is_not_used(tmp_path, monkeypatch, temporary):
    path = planted_cache_file(tmp_path, monkeypatch)
    path.parent.chmod(0o777)
    assert_not_used(tmp_path)
    assert path.parent.stat().st_mode & 0o777 == 0o777  # not ours to tighten: someone may be in it


def test_a_cache_folder_someone_else_owns_is_not_used(tmp_path, monkeypatch, temporary):
    path = planted_cache_file(tmp_path, monkeypatch)
    if os.getuid() != 0:
        pytest.skip("only root can give a folder to another user")
    os.chown(path.parent, OTHER_USER, -1)
    assert_not_used(tmp_path)


def test_an_own_cache_folder_that_others_may_read_is_tightened_and_used(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    folder = tmp_path / "cache" / "tomcli"
    folder.mkdir(parents=True, mode=0o755)
    folder.chmod(0o755)
    assert grammar_cache_path('start: "a"') is not None
    assert folder.stat().st_mode & 0o777 == 0o700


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
    assert path is not None
    assert sorted(p.name for p in folder.iterdir()) == [
        "bytecode",
        *(f"grammar-old{age}.lark-cache" for age in range(KEPT_PARSERS)),
    ]
    Path(path).write_text("built")
    grammar_cache_path('start: "a"')  # its own parser is there: nothing is removed
    assert len(list(folder.glob("grammar-*.lark-cache"))) == KEPT_PARSERS + 1
