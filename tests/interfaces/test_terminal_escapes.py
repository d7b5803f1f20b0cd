"""Input echoed to a terminal by any command shows its control characters escaped: a story line
cannot retitle the window, clear the screen or reorder what is shown (`tomcli.errors.printable`)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.support.cli import tom

ESCAPES = ("\x1b", "\x07", "\x9b", "\u202e")
HOSTILE_LINE = "A puts the \x1b]0;PWNED\x07\x1b[2J ball in the \u202ebox.\n"


def _no_raw_escapes(output: bytes) -> None:
    text = output.decode()
    assert not any(escape in text for escape in ESCAPES), text


@pytest.mark.parametrize("command", ["run", "check"])
def test_a_bad_story_line_is_echoed_escaped(tmp_path: Path, command: str):
    story = tmp_path / "s\x1b[2J.tom"
    story.write_text(HOSTILE_LINE)
    result = tom(command, str(story))
    assert result.returncode == 1
    _no_raw_escapes(result.stdout + result.stderr)
    assert r"\x1b]0;PWNED\x07\x1b[2J" in result.stderr.decode()


def test_a_bad_json_line_of_a_stream_is_echoed_escaped():
    result = subprocess.run(  # the tracker polls its standard input's descriptor: a process of its own
        [sys.executable, "-m", "tomcli", "track"],
        input='{"event": "\x1b[2J\u202e"}\n'.encode(),
        capture_output=True,
        timeout=120,
    )
    _no_raw_escapes(result.stdout + result.stderr)
    assert "warning" in result.stderr.decode()


def test_a_heard_utterance_is_echoed_escaped():
    result = tom("listen", stdin="Where is the \x1b[2J\x9b ball?\n".encode())
    _no_raw_escapes(result.stdout + result.stderr)
    assert r"Where is the \x1b[2J\x9b ball?" in result.stdout.decode()


def test_a_failed_expectation_is_echoed_escaped(tmp_path: Path):
    story = tmp_path / "s.tom"
    story.write_text("Sally is in the room.\nIs Sally in the room\x1b[2J? => no\n")
    result = tom("check", str(story))
    _no_raw_escapes(result.stdout + result.stderr)


def test_a_file_name_written_by_draw_is_echoed_escaped(tmp_path: Path):
    story = tmp_path / "s.tom"
    story.write_text("Sally is in the room.\n")
    result = tom("draw", str(story), "-o", str(tmp_path / "s\x1b]0;PWNED\x07.dot"))
    assert result.returncode == 0
    _no_raw_escapes(result.stdout + result.stderr)
    assert r"s\x1b]0;PWNED\x07.dot" in result.stdout.decode()
