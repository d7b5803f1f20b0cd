"""The `tom` command's bytecode cache, run end to end in subprocesses on a copy of the package (so a
test may change its sources), each with a cache directory of its own."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import tomcli
from tomcli.bytecode import OPT_OUT_ENV

PACKAGE = Path(tomcli.__file__).parent
GRAMMAR = PACKAGE.parent / "grammar"
STORY = "Sally and Anne are in the room.\nThe marble is in the basket.\nWhere is the marble? => basket\n"


@pytest.fixture
def checkout(tmp_path: Path) -> Path:
    """A copy of tomcli and its grammar, as another checkout would hold them, and a story to run."""
    folder = tmp_path / "checkout"
    shutil.copytree(PACKAGE, folder / "tomcli", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(GRAMMAR, folder / "grammar")
    (folder / "story.tom").write_text(STORY, encoding="utf-8")
    return folder


def tom(checkout: Path, cache: Path, *args: str, **env: str) -> subprocess.CompletedProcess[str]:
    """`python -m tomcli ARGS` on the copy, as this machine runs it: writing no bytecode of its own."""
    environment = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", "XDG_CACHE_HOME": str(cache)}
    environment.pop(OPT_OUT_ENV, None)
    environment.update(env)
    return subprocess.run(
        [sys.executable, "-m", "tomcli", *args],
        cwd=checkout,
        env=environment,
        capture_output=True,
        text=True,
        timeout=60,
    )


def cached_files(cache: Path) -> dict[str, int]:
    """Each cached file, by its path below the copy's package, with the time it was last written."""
    return {
        str(path).partition("/checkout/")[2]: path.stat().st_mtime_ns
        for path in (cache / "tomcli" / "bytecode").rglob("*")
        if path.is_file()
    }


def test_the_cache_is_written_then_reused(checkout, tmp_path):
    cache = tmp_path / "cache"
    first = tom(checkout, cache, "run", "story.tom")
    written = cached_files(cache)
    second = tom(checkout, cache, "run", "story.tom")
    assert first.returncode == second.returncode == 0, first.stderr + second.stderr
    assert first.stdout == second.stdout and "in the basket" in first.stdout
    assert first.stderr == second.stderr == ""
    assert {"tomcli/interfaces/cli.pyc", "tomcli/story/session.pyc", "tomcli/language/__init__.pyc"} <= set(
        written
    )
    assert all(name.endswith(".pyc") for name in written)  # no partial file left behind
    assert cached_files(cache) == written  # read, not written again
    assert not list(checkout.rglob("__pycache__")) and not list(checkout.rglob("*.pyc"))


def test_a_changed_source_is_compiled_afresh_even_with_its_size_and_time_kept(checkout, tmp_path):
    cache = tmp_path / "cache"
    assert tom(checkout, cache, "--version").stdout == f"tom {tomcli.__version__}\n"
    source = checkout / "tomcli" / "interfaces" / "cli.py"
    before = source.stat()
    source.write_text(source.read_text(encoding="utf-8").replace('f"tom {', 'f"TOM {'), encoding="utf-8")
    os.utime(source, ns=(before.st_atime_ns, before.st_mtime_ns))
    assert source.stat().st_size == before.st_size
    assert tom(checkout, cache, "--version").stdout == f"TOM {tomcli.__version__}\n"


def test_a_damaged_cache_file_is_compiled_afresh_and_replaced(checkout, tmp_path):
    cache = tmp_path / "cache"
    tom(checkout, cache, "--version")
    (damaged,) = (cache / "tomcli" / "bytecode").rglob("interfaces/cli.pyc")
    damaged.write_bytes(damaged.read_bytes()[:40])
    result = tom(checkout, cache, "--version")
    assert (result.returncode, result.stdout, result.stderr) == (0, f"tom {tomcli.__version__}\n", "")
    assert len(damaged.read_bytes()) > 40


def test_an_unwritable_cache_directory_changes_nothing(checkout, tmp_path):
    blocked = tmp_path / "not-a-directory"
    blocked.write_text("", encoding="utf-8")
    result = tom(checkout, blocked, "run", "story.tom")
    expected = tom(checkout, tmp_path / "cache", "run", "story.tom", **{OPT_OUT_ENV: "1"})
    assert (result.returncode, result.stdout, result.stderr) == (0, expected.stdout, "")


def test_a_relative_cache_directory_is_not_used(checkout, tmp_path):
    result = tom(checkout, Path("relative-cache"), "--version")
    assert result.returncode == 0 and not (checkout / "relative-cache" / "tomcli" / "bytecode").exists()


def test_opting_out_keeps_no_cache(checkout, tmp_path):
    cache = tmp_path / "cache"
    result = tom(checkout, cache, "--version", **{OPT_OUT_ENV: "1"})
    assert result.returncode == 0 and cached_files(cache) == {}


def test_where_python_writes_bytecode_itself_tom_keeps_none(checkout, tmp_path):
    cache = tmp_path / "cache"
    result = tom(checkout, cache, "--version", PYTHONDONTWRITEBYTECODE="")
    assert result.returncode == 0 and cached_files(cache) == {}


def test_help_and_version_are_the_same_cold_warm_and_without_the_cache(checkout, tmp_path):
    cache = tmp_path / "cache"
    for arguments in (["--help"], ["--version"], ["run", "--help"]):
        cold, warm = tom(checkout, cache, *arguments), tom(checkout, cache, *arguments)
        without = tom(checkout, cache, *arguments, **{OPT_OUT_ENV: "1"})
        outputs = {(result.returncode, result.stdout, result.stderr) for result in (cold, warm, without)}
        assert len(outputs) == 1 and cold.returncode == 0, arguments


def test_runs_at_the_same_time_share_a_cold_cache(checkout, tmp_path):
    cache = tmp_path / "cache"
    environment = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", "XDG_CACHE_HOME": str(cache)}
    environment.pop(OPT_OUT_ENV, None)
    runs = [
        subprocess.Popen(
            [sys.executable, "-m", "tomcli", "run", "story.tom"],
            cwd=checkout,
            env=environment,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(4)
    ]
    results = [(*run.communicate(timeout=60), run.returncode) for run in runs]
    assert len(set(results)) == 1 and results[0][2] == 0 and results[0][1] == "", results[0]
    assert all(name.endswith(".pyc") for name in cached_files(cache))


def test_importing_tomcli_as_a_library_installs_no_finder(checkout):
    program = "import sys, tomcli.api; print(sorted(type(f).__name__ for f in sys.meta_path))"
    result = subprocess.run([sys.executable, "-c", program], cwd=checkout, capture_output=True, text=True)
    assert result.returncode == 0 and "BytecodeCacheFinder" not in result.stdout, result.stderr
