"""The shell driven through prompt-toolkit's pipe input, for tests."""

from __future__ import annotations

import io

from prompt_toolkit.history import InMemoryHistory
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput
from rich.console import Console

from tomcli.interfaces.shell.app import interactive
from tomcli.interfaces.shell.commands import load_command_modules
from tomcli.interfaces.shell.state import ScreenSink, ShellState
from tomcli.interfaces.speech.voice import Voice

SALLY_ANNE = [
    "Sally and Anne are in the room.",
    "Sally puts the marble in the basket.",
    "Sally leaves the room.",
    "Anne moves the marble to the box.",
]


def new_shell() -> ShellState:
    shell = ShellState(console=Console(file=io.StringIO(), record=True, width=300, color_system=None))
    shell.voice = Voice([ScreenSink(shell)], shell.warn)
    return shell


def told_shell(story: list[str]) -> ShellState:
    """A shell with its `:` commands registered, told every line of `story` (each must be taken)."""
    load_command_modules()
    state = ShellState(console=Console(record=True, width=400, color_system=None))
    for line in story:
        assert state.tell(line)
    return state


def typed(*keys: str) -> tuple[ShellState, str]:
    """Run the prompt loop on keystrokes, then Ctrl-D; the shell and everything it printed."""
    shell = new_shell()
    with create_pipe_input() as pipe:
        pipe.send_text("".join(keys) + "\x04")
        interactive(shell, InMemoryHistory(), input=pipe, output=DummyOutput())
    return shell, shell.console.export_text()


def lines(*texts: str) -> str:
    return "".join(text + "\r" for text in texts)
