"""`tom shell` (also plain `tom`): tell a story line by line and ask about it."""

from __future__ import annotations

import typer

from tomcli.interfaces.commands.options import (
    AsOption,
    Containers,
    ContainersOption,
    MaxWorldsOption,
    StoryOption,
    StrictOption,
    TimeoutOption,
    TrustOption,
)
from tomcli.interfaces.commands.voice import VoiceOptions, speaks
from tomcli.language.ast import TrustPolicy
from tomcli.logic.engines import MAX_WORLDS


@speaks
def shell(
    voice: VoiceOptions,
    story: StoryOption = None,
    containers: ContainersOption = Containers.closed,
    trust: TrustOption = TrustPolicy.everyone,
    strict: StrictOption = False,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
    as_agent: AsOption = None,
) -> None:
    """Tell a story line by line and ask about it (what `tom` with no command does)."""
    from tomcli.interfaces.shell.app import start
    from tomcli.interfaces.shell.state import SHELL_SOURCE
    from tomcli.story.session import Limits, Session

    session = Session(
        SHELL_SOURCE,
        open_containers=containers is Containers.open,
        trust=trust,
        strict=strict,
        limits=Limits(max_worlds, timeout),
        as_agent=as_agent,
    )
    raise typer.Exit(start(voice.settings(), story, session))
