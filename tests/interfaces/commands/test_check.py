"""`tom check` end to end: expectations passed and failed, directories, stories of one file."""

from __future__ import annotations

from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS


def test_check_passes_the_scenarios():
    result = tom("check", str(SCENARIOS))
    assert result.returncode == 0, result.stdout.decode() + result.stderr.decode()
    last = result.stdout.decode().splitlines()[-1]
    assert last.endswith(" passed, 0 failed") and int(last.split()[0]) > 100


def test_check_reports_failures_with_file_and_line(tmp_path):
    story = tmp_path / "wrong.tom"
    story.write_text(
        "A is in the room.\nA puts the cube in box 1.\nWhere is the cube? => box 2\n"
        "Where is the cube? => box 1\n"
    )
    result = tom("check", str(story))
    out = result.stdout.decode()
    assert result.returncode == 1
    assert f"{story}:3" in out and "expected: box 2" in out and "got:      box 1" in out
    assert out.splitlines()[-1] == "1 passed, 1 failed"


def test_check_of_a_directory_without_stories_is_a_usage_error(tmp_path):
    """Nothing to check is not "1 failed": it says so, checks nothing, and exits 2."""
    (tmp_path / "notes.txt").write_text("A enters.\n")
    result = tom("check", str(tmp_path), str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 2 and result.stdout == b""
    assert result.stderr.decode() == f"error: '{tmp_path}' has no .tom files under it; nothing to check\n"


def test_check_warns_of_a_story_without_expectations(tmp_path):
    story = tmp_path / "plain.tom"
    story.write_text("A enters.\nDoes A see A?\n")
    result = tom("check", str(story), str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 0
    assert result.stderr.decode() == f"warning: {story} has no expectations ('Question? => answer')\n"


def test_one_file_may_hold_several_stories_each_told_on_its_own(tmp_path):
    """`---` ends a story: the next starts from nothing, and a refused line ends only its own story."""
    story = tmp_path / "two.tom"
    story.write_text(
        "A enters.\nB leaves.\nDoes A see A? => yes\n---\n"
        "B enters.\nDoes B see B? => yes\nDoes B see A? => no\n"
    )
    result = tom("check", str(story))
    err = result.stderr.decode()
    assert result.returncode == 1 and result.stdout.decode().splitlines()[-1] == "1 passed, 2 failed"
    assert err.startswith(f"{story}:2:1: error: B is not in the room")
    assert "1 more line of this story not read" in err
    assert f"{story}:7:12: error: no agent called 'A' in the story" in err  # A was in the other story


def test_check_of_a_directory_skips_pipes_and_unreadable_folders_saying_so(tmp_path, monkeypatch):
    import os

    (tmp_path / "a.tom").write_text("Sally enters.\nIs Sally in the room? => yes\n")
    os.mkfifo(tmp_path / "waits.tom")  # reading it would wait for a writer for ever
    (tmp_path / "locked").mkdir()
    scandir = os.scandir

    def refusing(path="."):
        if str(path).endswith("locked"):
            raise PermissionError(13, "Permission denied", str(path))
        return scandir(path)

    monkeypatch.setattr(os, "scandir", refusing)
    result = tom("check", str(tmp_path))
    err = result.stderr.decode()
    assert result.returncode == 0 and result.stdout.decode().endswith("1 passed, 0 failed\n")
    assert f"warning: '{tmp_path / 'waits.tom'}' is not a regular file (a pipe or a device): skipped" in err
    assert f"warning: cannot read the folder '{tmp_path / 'locked'}' (Permission denied): skipped" in err
