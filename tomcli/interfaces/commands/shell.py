"""`tom shell` (also plain `tom`): tell a story line by line and ask about it."""

from __future__ import annotations

import typer

from tomcli.interfaces.commands.options import StoryOption, StrictOption
from tomcli.interfaces.commands.voice import VoiceOptions, speaks


@speaks
def shell(
    voice: VoiceOptions,
    story: StoryOption = None,
    strict: StrictOption = False,
) -> None:
    """Tell a story line by line and ask about it (what `tom` with no command does)."""
    from tomcli.interfaces.shell.app import start

    raise typer.Exit(start(voice.settings(), story, strict))
