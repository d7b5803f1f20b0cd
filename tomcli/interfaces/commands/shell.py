"""`tom shell` (also plain `tom`): tell a story line by line and ask about it."""

from __future__ import annotations

import typer

from tomcli.interfaces.commands.options import (
    AnimatedOption,
    RobotOption,
    SayOption,
    StoryOption,
    StrictOption,
    checked_voice,
)


def shell(
    say: SayOption = "console",
    robot: RobotOption = None,
    animated: AnimatedOption = False,
    story: StoryOption = None,
    strict: StrictOption = False,
) -> None:
    """Tell a story line by line and ask about it (what `tom` with no command does)."""
    from tomcli.interfaces.shell.app import start

    raise typer.Exit(start(checked_voice(say, robot, animated), story, strict))
