"""The shell's loop: pasted lines, a command typed without its colon, and the notice at start-up."""

from __future__ import annotations

import io

import pytest
from rich.console import Console

from tests.support.shell import SALLY_ANNE, lines, typed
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
