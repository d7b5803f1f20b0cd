"""`tom run`: tell story files and answer their questions.  The command scripts call most, so this
module imports no other command, and nothing that only `tom check` or another command needs."""

from __future__ import annotations

from typing import Annotated

import typer

from tomcli.errors import TomError, printable
from tomcli.interfaces.commands.options import (
    AsOption,
    Containers,
    ContainersOption,
    JsonOption,
    MaxWorldsOption,
    StrictOption,
    TimeoutOption,
    TrustOption,
)
from tomcli.interfaces.commands.voice import VoiceOptions, speaks
from tomcli.interfaces.speech.voice import open_voice
from tomcli.interfaces.stories import Refusal, replay, report
from tomcli.language.ast import TrustPolicy
from tomcli.logic.engines import MAX_WORLDS
from tomcli.sources import source_name
from tomcli.story.session import Limits


@speaks
def run(
    context: typer.Context,
    files: Annotated[list[str], typer.Argument(help="Story files (.tom); '-' reads standard input.")],
    *,
    json_out: JsonOption = False,
    voice: VoiceOptions,
    containers: ContainersOption = Containers.closed,
    trust: TrustOption = TrustPolicy.everyone,
    strict: StrictOption = False,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
    as_agent: AsOption = None,
    explain: Annotated[
        bool,
        typer.Option(
            "--explain",
            help="Follow each answer with why: the events each agent saw and missed (JSON: 'because').",
        ),
    ] = False,
) -> None:
    """Tell each story and answer its questions."""
    failed = False
    settings = voice.json_settings(json_out, context)
    headed = len(files) > 1 and "console" in settings.sinks  # whose answers are these? (JSON says)
    with open_voice(settings) as speaking:
        for number, path in enumerate(files):
            if headed:
                print(f"{chr(10) if number else ''}==> {printable(source_name(path))} <==", flush=True)
            try:
                told_lines = replay(
                    path,
                    containers is Containers.open,
                    trust,
                    log_silence=True,
                    strict=strict,
                    limits=Limits(max_worlds, timeout),
                    explain=explain,
                    as_agent=as_agent,
                )
                for told in told_lines:
                    if isinstance(told, Refusal):
                        report(told)
                        speaking.speak(told.unanswered)
                        failed = True
                    else:
                        speaking.speak([told])
            except TomError as error:
                report(error)
                failed = True
    raise typer.Exit(speaking.exit_code(failed))
