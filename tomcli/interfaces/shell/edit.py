"""`:edit`: the story in `$EDITOR` (as pgcli's `\\e`), told again as edited, or left as it was.

The story goes to a temporary `.tom` file with the questions and comments it was loaded with;
when the editor exits with status 0 the edited file is told to a new session with the same
settings, all or nothing.  An unset `$EDITOR`, an editor that cannot start or fails, or an
edited story with a refused line leaves the story as it was.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import tempfile
from dataclasses import replace
from pathlib import Path

from tomcli.errors import TomError
from tomcli.interfaces.shell.commands import command
from tomcli.interfaces.shell.state import ShellState
from tomcli.sources import read_lines

EDITOR_HINT = "set it to your editor first, e.g. 'export EDITOR=nano', then ':edit' again"


@command("edit", "", "open the story in $EDITOR and tell it again as edited", changes_story=True)
def edit(shell: ShellState, argument: str) -> None:
    try:
        editor = shlex.split(os.environ.get("EDITOR", ""))
    except ValueError as error:  # an unclosed quote
        raise TomError(f"$EDITOR cannot be read as a command: {error}", hint=EDITOR_HINT) from None
    if not editor:
        raise TomError("$EDITOR is not set: there is no editor to open the story in", hint=EDITOR_HINT)
    with tempfile.TemporaryDirectory(prefix="tom-edit-") as folder:
        path = Path(folder) / "story.tom"
        path.write_text("".join(f"{line}\n" for line in shell.story_lines()), encoding="utf-8")
        _run_editor([*editor, str(path)])
        lines = read_lines(str(path))
    before, kept = shell.session, shell.kept
    shell.session, shell.kept = replace(before), []  # the same settings, a new story
    try:
        told = shell.tell_file("<edited story>", lines)
    except TomError:
        shell.session, shell.kept = before, kept
        shell.note("the story is as it was: the edited story was not taken", style="yellow")
        raise
    shell.undone = []
    shell.note(f"edited: the story is told again ({told} line{'s' * (told != 1)})")


def _run_editor(command: list[str]) -> None:
    """Run the editor on the terminal; a `TomError` if it cannot start or does not exit with 0."""
    try:
        finished = subprocess.run(command, check=False)
    except OSError as error:
        raise TomError(
            f"cannot start the editor '{command[0]}': {error.strerror or error}", hint=EDITOR_HINT
        ) from None
    if finished.returncode != 0:
        raise TomError(
            f"the editor '{command[0]}' stopped with exit status {finished.returncode}: "
            "the story is as it was",
            hint="save and quit the editor normally to tell the edited story",
        )
