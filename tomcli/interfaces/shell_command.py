"""`tom shell` (also plain `tom`): tell a story line by line and ask about it."""

from __future__ import annotations

from typing import Annotated

import typer

from tomcli.interfaces.cli import app
from tomcli.interfaces.sinks import AnimatedOption, RobotOption, SayOption


@app.command()
def shell(
    say: SayOption = "console",
    robot: RobotOption = None,
    animated: AnimatedOption = False,
    story: Annotated[
        str | None, typer.Option("--story", metavar="FILE", help="Load a story file first.")
    ] = None,
) -> None:
    """Tell a story line by line and ask about it (what `tom` with no command does)."""
    from tomcli.interfaces.shell.app import start

    raise typer.Exit(start(say, robot, animated, story))
