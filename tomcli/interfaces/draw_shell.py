"""The shell's `:draw` and `:show`: the epistemic state as it stands, as a picture or a table."""

from __future__ import annotations

from pathlib import Path

from tomcli.errors import TomError
from tomcli.interfaces.draw import Replay, state_table
from tomcli.interfaces.draw_files import INSTALL_DOT, DotMissing, write_drawing
from tomcli.interfaces.shell.commands import command
from tomcli.interfaces.shell.state import ShellState

DEFAULT_PICTURE = "state.svg"


@command(
    "draw",
    "[FILE]",
    f"write the current state as .svg, .png, .pdf, .dot or .json (default {DEFAULT_PICTURE})",
    path=True,
)
def draw_state(shell: ShellState, argument: str) -> None:
    path = Path(argument or DEFAULT_PICTURE).expanduser()
    snapshot = Replay.of_session(shell.session).final()
    try:
        written = write_drawing([snapshot], path)
    except DotMissing as missing:
        raise TomError(
            f"cannot draw '{path}' without Graphviz: wrote the DOT text to {missing.written}",
            hint=INSTALL_DOT,
        ) from None
    shell.note(f"wrote {written} ({snapshot.summary()})", style="")


@command("show", "", "the current state as a table: each world, its atoms, and who points where")
def show_state(shell: ShellState, argument: str) -> None:
    if argument:
        raise TomError(f"':show' takes no argument, not '{argument}'", hint="':draw FILE' writes a picture")
    shell.console.print(state_table(Replay.of_session(shell.session).final()))
