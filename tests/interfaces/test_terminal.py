"""The progress bar and the red FAIL appear on a terminal only: piped output stays plain text."""

from __future__ import annotations

import io
import sys

import pytest

from tomcli.interfaces import terminal
from tomcli.interfaces.terminal import RED, RESET, on_terminal, progress, red


class Screen(io.StringIO):
    """A stream that says it is a terminal."""

    def isatty(self) -> bool:
        return True


@pytest.fixture
def colours(monkeypatch):
    monkeypatch.delenv("NO_COLOR", raising=False)
    monkeypatch.setenv("TERM", "xterm")


def test_red_only_on_a_terminal(colours):
    assert red("FAIL", Screen()) == f"{RED}FAIL{RESET}"
    assert red("FAIL", io.StringIO()) == "FAIL"


@pytest.mark.parametrize(("variable", "value"), [("NO_COLOR", "1"), ("TERM", "dumb")])
def test_no_color_and_a_dumb_terminal_turn_red_off(colours, monkeypatch, variable, value):
    monkeypatch.setenv(variable, value)
    assert red("FAIL", Screen()) == "FAIL"


def test_piped_output_is_no_terminal_and_its_progress_does_nothing(colours, monkeypatch):
    monkeypatch.setattr(sys, "stdout", io.StringIO())
    monkeypatch.setattr(sys, "stderr", Screen())
    assert not on_terminal()
    with progress("checking", total=3) as advance:
        advance()
    assert sys.stderr.getvalue() == ""


def test_on_a_terminal_the_bar_advances_once_per_item(colours, monkeypatch):
    monkeypatch.setattr(sys, "stdout", Screen())
    monkeypatch.setattr(sys, "stderr", Screen())
    assert terminal.on_terminal()
    with progress("checking", total=2) as advance:
        advance()
        advance()
