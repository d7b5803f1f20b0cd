"""The shell's loop: pasted lines, a command typed without its colon, and the notice at start-up."""

from __future__ import annotations

import io
import os
import subprocess
import sys
import time

import pytest
from rich.console import Console

from tests.support.cli import tom
from tests.support.programs import requires
from tests.support.shell import SALLY_ANNE, lines, typed
from tests.support.storytelling import ROOT
from tomcli.interfaces.shell.app import rescued_notice
from tomcli.interfaces.shell.commands import COMMANDS, load_command_modules
from tomcli.interfaces.shell.history import newest_unsaved
from tomcli.interfaces.shell.state import ShellState

PASTE_START, PASTE_END = "\x1b[200~", "\x1b[201~"


def pasted(*texts: str) -> str:
    return PASTE_START + "\n".join(texts) + PASTE_END + "\r"


def test_pasted_lines_run_one_by_one_as_if_typed():
    """A paste of several lines was refused whole ("unexpected character '\\n'")."""
    shell, out = typed(pasted(*SALLY_ANNE, "Where is the marble?"))
    assert "unexpected character" not in out and shell.failures == 0
    assert [text for _, text in shell.session.accepted] == SALLY_ANNE
    assert "The marble is in the box." in out


def test_a_paste_stops_at_its_first_refused_line_and_says_which():
    shell, out = typed(pasted(*SALLY_ANNE[:2], "Sally mvoes the marble.", "Sally leaves the room."))
    assert "unexpected word 'mvoes'" in out
    assert "pasted line 3 of 4 was refused: the 1 line after it was not run" in out
    assert [text for _, text in shell.session.accepted] == SALLY_ANNE[:2]


@pytest.mark.parametrize("word", ["help", "quit", "exit", "undo", "Help", "history"])
def test_a_command_typed_without_its_colon_is_pointed_at(word):
    load_command_modules()
    shell, out = typed(lines("Sally enters.", word))
    name = COMMANDS.get(word.lower(), COMMANDS["quit"]).name
    assert f"did you mean ':{name}'?" in out and shell.running
    assert [text for _, text in shell.session.accepted] == ["Sally enters."]


def test_every_registered_command_name_typed_bare_is_pointed_at():
    load_command_modules()
    for name in set(COMMANDS) - {"why"}:  # `why` alone is the question `Why?`
        _, out = typed(lines(name))
        assert f"did you mean ':{name}'?" in out, name


def test_why_without_a_colon_is_still_the_question():
    _, out = typed(lines(*SALLY_ANNE, "Where does Sally believe the marble is?", "Why?"))
    assert "did you mean" not in out


def test_start_up_names_a_story_rescued_last_time(private_state_directory):
    shell = ShellState(console=Console(file=io.StringIO(), record=True, width=300, color_system=None))
    assert rescued_notice() is None
    typed(lines(*SALLY_ANNE))  # left unsaved: kept
    notice = rescued_notice()
    assert notice is not None and f"':load {newest_unsaved()}'" in notice
    shell.note(notice)
    assert "left unsaved is kept in" in shell.console.export_text()


def test_ctrl_c_in_a_pasted_line_stops_the_paste(monkeypatch):
    from tomcli.interfaces.shell import app

    told = []

    def interrupted_at_the_second(shell, line):
        told.append(line)
        if len(told) == 2:
            raise KeyboardInterrupt

    monkeypatch.setattr(app, "handle", interrupted_at_the_second)
    _, out = typed(pasted(*SALLY_ANNE))
    assert told == SALLY_ANNE[:2] and "interrupted" in out
    assert "the 2 lines after it were not run" in out


STORY = (
    b"Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.\n"
    b"Anne moves the marble to the box.\nSally puts the marble in the box.\n"
    b"Where does Sally believe the marble is?\n:formula on\nIs the marble in the box?\n"
)


@pytest.mark.parametrize("command", [("shell",), ()])
def test_batch_mode_answers_without_prompt_or_escape_codes(command):
    result = tom(*command, stdin=STORY, env={"FORCE_COLOR": "1", "TERM": "xterm-256color"})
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
    (unsaved,) = (tmp_path / "tomcli").glob("unsaved-*.tom")  # left unsaved: kept
    kept = unsaved.read_text().splitlines()
    assert kept[1:] == [
        "Sally and Anne are in the room.",
        "Sally puts the marble in the basket.",
        "Sally leaves.",
        "Anne moves the marble to the box.",
    ]


@requires("tmux", "tmux")
def test_a_paste_of_several_lines_runs_each_line(tmp_path):
    """A bracketed paste of several lines was refused whole ("unexpected character '\\n'")."""
    tmux, screen_shows, name, env = terminal(tmp_path, f"{sys.executable} -m tomcli")
    try:
        screen_shows("tom>")
        story = "Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.\n"
        tmux("set-buffer", "-b", name, story + "Where is the marble?")
        tmux("paste-buffer", "-p", "-b", name, "-t", name)  # -p: bracketed, as a terminal pastes
        tmux("send-keys", "-t", name, "Enter")
        screen_shows("The marble is in the basket.")
        tmux("send-keys", "-t", name, ":history", "Enter")
        screen_shows("3  Sally leaves.")
    finally:
        subprocess.run(
            ["tmux", "-L", name, "kill-server"], capture_output=True, env=env
        )  # our own server only
