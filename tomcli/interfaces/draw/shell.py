"""The shell's `:draw` and `:show`: the epistemic state as it stands, as a picture or a table.

Either may end in `--why QUESTION`, which highlights the worlds the question's chain follows.
"""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

from tomcli.errors import TomError
from tomcli.interfaces.draw.files import INSTALL_DOT, DotMissing, write_drawing
from tomcli.interfaces.draw.graphs import Replay, Snapshot, state_table
from tomcli.interfaces.draw.why import highlight
from tomcli.interfaces.shell.commands import command, refuse_overwrite
from tomcli.interfaces.shell.state import ShellState

DEFAULT_PICTURE = "state.svg"
WHY = re.compile(r"(?:^|\s)--why(?:\s+|$)")


@command(
    "draw",
    "[FILE]",
    f"write the current state as .svg, .png, .pdf, .dot or .json (default {DEFAULT_PICTURE}) and say "
    "where; add --why QUESTION to highlight the worlds it follows (':draw!' overwrites a file)",
    path=True,
    forcible=True,
)
def draw_state(shell: ShellState, argument: str, force: bool = False) -> None:
    name, question = _split_why(argument, "draw")
    path = Path(name or DEFAULT_PICTURE).expanduser()
    refuse_overwrite(path, "draw", force)
    snapshot = _current(shell, question, "draw")
    try:
        written = write_drawing([snapshot], path)
    except DotMissing as missing:
        raise TomError(
            f"cannot draw '{path}' without Graphviz: wrote the DOT text to {missing.written}",
            hint=INSTALL_DOT,
        ) from None
    shell.note(f"wrote {written.absolute()} ({snapshot.summary()})", style="")
    if snapshot.why is not None:
        shell.note(f"{snapshot.why.question} {snapshot.why.say}", style="")


@command(
    "show",
    "[--why QUESTION]",
    "the current state as a table: each world, its atoms, and who points where (--why: QUESTION's path)",
)
def show_state(shell: ShellState, argument: str) -> None:
    rest, question = _split_why(argument, "show")
    if rest:
        raise TomError(
            f"':show' takes no argument but --why QUESTION, not '{rest}'",
            hint="':draw FILE' writes a picture; ':show --why Where is the cube?' highlights a question",
        )
    shell.console.print(state_table(_current(shell, question, "show")))


def _split_why(argument: str, name: str) -> tuple[str, str | None]:
    """`FILE --why QUESTION` → (`FILE`, `QUESTION`); without `--why`, (the argument, None)."""
    found = WHY.search(argument)
    if found is None:
        return argument, None
    question = argument[found.end() :].strip()
    if not question:
        raise TomError(
            "--why needs a question after it",
            hint=f"':{name} --why Where does A believe the red cube is?'",
        )
    return argument[: found.start()].strip(), question


def _current(shell: ShellState, question: str | None, name: str) -> Snapshot:
    """The state as it stands, with the question's path if one is asked."""
    snapshot = Replay.of_session(shell.session).final()
    if question is None:
        return snapshot
    return replace(snapshot, why=highlight(snapshot.state, shell.session, question, source=f":{name} --why"))
