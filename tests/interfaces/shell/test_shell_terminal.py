"""The shell as people meet it: piped (batch mode) and in a real terminal (tmux)."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

from tests.support.programs import requires
from tests.support.storytelling import ROOT

STORY = (
    b"Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.\n"
    b"Anne moves the marble to the box.\nSally puts the marble in the box.\n"
    b"Where does Sally believe the marble is?\n:formula on\nIs the marble in the box?\n"
)


def tom(*args: str, stdin: bytes, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "tomcli", *args], input=stdin, capture_output=True, timeout=60, env=env
    )


@pytest.mark.parametrize("command", [("shell",), ()])
def test_batch_mode_answers_without_prompt_or_escape_codes(command):
    result = tom(*command, stdin=STORY, env={**os.environ, "FORCE_COLOR": "1", "TERM": "xterm-256color"})
    assert result.stdout.decode() == (
        "Sally believes the marble is in the basket.\nYes.\n  In(marble, box)\n"
    )
    assert b"\x1b" not in result.stdout + result.stderr and b"tom>" not in result.stdout
    assert b"<shell>:5:1: error: Sally is not in the room" in result.stderr
    assert result.returncode == 1


def test_batch_mode_survives_bad_bytes_and_says_to_sinks():
    result = tom(
        "shell", "--say", "jsonl", stdin=b"A enters.\n\xff\nA puts the cube in box 1. Where is the cube?\n"
    )
    assert b"not valid UTF-8 (byte 0xff)" in result.stderr
    assert result.stdout.startswith(b'{"file": "<shell>", "line": 3,')


def test_batch_mode_stops_at_a_line_that_never_ends():
    with open("/dev/zero", "rb") as zeros:
        result = subprocess.run(
            [sys.executable, "-m", "tomcli", "shell"], stdin=zeros, capture_output=True, timeout=60,
            env={**os.environ, "TOM_MAX_INPUT_BYTES": "1000000"},
        )  # fmt: skip
    assert result.returncode == 1 and b"Traceback" not in result.stderr
    assert (
        b"<stdin>:1:65537: error: the line is longer than 65536 bytes and has no line break" in result.stderr
    )


def terminal(tmp_path, tom_command: str):
    """A private tmux server running `tom_command` in a 120×40 pane: (tmux, screen_shows, name)."""
    name = f"tomcli-test-{os.getpid()}-{tmp_path.name}"  # also the name of a private tmux server socket
    env = {key: value for key, value in os.environ.items() if key not in ("COLUMNS", "LINES")}
    env.update(XDG_STATE_HOME=str(tmp_path), TERM="xterm-256color")  # the pane's own size counts

    def tmux(*args: str) -> str:
        return subprocess.run(
            ["tmux", "-L", name, *args], capture_output=True, text=True, env=env, check=True
        ).stdout

    def screen_shows(text: str, timeout: float = 15.0) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            shown = tmux("capture-pane", "-p", "-t", name)
            if text in shown:
                return shown
            time.sleep(0.1)
        raise AssertionError(f"{text!r} never appeared; the screen was:\n{shown}")

    tmux("new-session", "-d", "-s", name, "-x", "120", "-y", "40", "-c", str(ROOT), tom_command)
    return tmux, screen_shows, name, env


# A shell with one more command, `:sleep-test`, that runs until Ctrl-C stops it.
SLEEPY_SHELL = (
    "import time; from tomcli.interfaces.shell.commands import command; "
    "command('sleep-test', '', 'wait')(lambda shell, argument: time.sleep(600)); "
    "import sys; sys.argv = ['tom', 'shell']; from tomcli.interfaces.cli import main; main()"
)


@requires("tmux", "tmux")
def test_ctrl_c_stops_a_long_command_and_keeps_the_story(tmp_path):
    """Ctrl-C during a long `:show` closed the shell (exit 130) and lost the story."""
    tmux, screen_shows, name, env = terminal(tmp_path, f'{sys.executable} -c "{SLEEPY_SHELL}"')
    try:
        screen_shows("tom>")
        tmux("send-keys", "-t", name, "Sally enters.", "Enter")
        tmux("send-keys", "-t", name, "Sally puts the marble in the basket.", "Enter")
        tmux("send-keys", "-t", name, ":sleep-test", "Enter")
        screen_shows("tom> :sleep-test")
        time.sleep(0.5)  # not a timing assertion: Ctrl-C at the prompt would also leave the story alone
        tmux("send-keys", "-t", name, "C-c")
        screen_shows("interrupted: the story is as it was (2 lines)")
        tmux("send-keys", "-t", name, "Where is the marble?", "Enter")
        screen_shows("The marble is in the basket.")
    finally:
        subprocess.run(
            ["tmux", "-L", name, "kill-server"], capture_output=True, env=env
        )  # our own server only


@requires("tmux", "tmux")
def test_a_real_terminal(tmp_path):
    tmux, screen_shows, name, env = terminal(tmp_path, f"{sys.executable} -m tomcli")
    try:
        screen_shows("tom>")
        for line in (
            "Sally and Anne are in the room.",
            "Sally puts the marble in the basket.",
            "Sally leaves.",
            "Anne moves the marble to the box.",
        ):
            tmux("send-keys", "-t", name, line, "Enter")
        tmux("send-keys", "-t", name, "Where does Sally believe the marble is?", "Enter")
        screen_shows("Sally believes the marble is in the basket.")
        tmux("send-keys", "-t", name, "Where is the mar")
        screen_shows("marble  object")  # completion from the story, offered while typing
        tmux("send-keys", "-t", name, "Tab")
        screen_shows("tom> Where is the marble")
        tmux("send-keys", "-t", name, "Enter")
        screen_shows("The marble is in the box.")
        tmux("send-keys", "-t", name, ":beliefs", "Enter")
        screen_shows("thinks Anne")
        tmux("send-keys", "-t", name, "C-d")  # the shell ends, and with it the tmux session
        deadline = time.monotonic() + 10
        while (
            time.monotonic() < deadline
            and subprocess.run(
                ["tmux", "-L", name, "has-session", "-t", name], capture_output=True, env=env
            ).returncode
            == 0
        ):
            time.sleep(0.1)
        assert time.monotonic() < deadline, "Ctrl-D did not leave the shell"
    finally:
        subprocess.run(
            ["tmux", "-L", name, "kill-server"], capture_output=True, env=env
        )  # our own server only
    assert "Where does Sally believe the marble is?" in (tmp_path / "tomcli" / "history").read_text()
    kept = (tmp_path / "tomcli" / "unsaved.tom").read_text().splitlines()  # left unsaved: kept
    assert kept[1:] == [
        "Sally and Anne are in the room.",
        "Sally puts the marble in the basket.",
        "Sally leaves.",
        "Anne moves the marble to the box.",
    ]
