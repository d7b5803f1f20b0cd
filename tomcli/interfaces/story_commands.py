"""`tom run` and `tom check`: tell story files, and answer their questions or verify their
expectations.  The commands scripts call most, so this module imports no other command."""

from __future__ import annotations

from typing import Annotated

import typer

from tomcli.errors import TomError
from tomcli.interfaces.options import (
    AnimatedOption,
    Containers,
    ContainersOption,
    RobotOption,
    SayOption,
    TrustOption,
    checked_voice,
)
from tomcli.interfaces.sinks import json_instead_of_console, open_voice
from tomcli.interfaces.stories import replay, report, story_files
from tomcli.language.ast import TrustPolicy
from tomcli.story.render import show


def run(
    files: Annotated[list[str], typer.Argument(help="Story files (.tom); '-' reads standard input.")],
    json_out: Annotated[bool, typer.Option("--json", help="One JSON object per question, per line.")] = False,
    say: SayOption = "console",
    robot: RobotOption = None,
    animated: AnimatedOption = False,
    containers: ContainersOption = Containers.closed,
    trust: TrustOption = TrustPolicy.everyone,
) -> None:
    """Tell each story and answer its questions."""
    failed = False
    with open_voice(
        checked_voice(json_instead_of_console(say) if json_out else say, robot, animated)
    ) as voice:
        for path in files:
            try:
                voice.speak(replay(path, containers is Containers.open, trust))
            except TomError as error:
                report(error)
                failed = True
    raise typer.Exit(1 if failed else 0)


def check(
    paths: Annotated[list[str], typer.Argument(help="Story files or directories of .tom files.")],
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="List passing questions too.")] = False,
    containers: ContainersOption = Containers.closed,
    trust: TrustOption = TrustPolicy.everyone,
) -> None:
    """Verify the expectations (`=> answer`) written in stories."""
    passed = failed = 0
    for path in story_files(paths):
        try:
            for reply in replay(path, containers is Containers.open, trust):
                if reply.passed is None:
                    continue
                where = f"{reply.source}:{reply.line}"
                if reply.passed:
                    passed += 1
                    if verbose:
                        print(f"ok   {where}: {reply.question}")
                    continue
                failed += 1
                print(f"FAIL {where}: {reply.question}")
                print(f"  expected: {show(reply.expected)}")  # type: ignore[arg-type]
                print(f"  got:      {show(reply.answer.value)} ({reply.answer.say})")
        except TomError as error:
            failed += 1
            report(error)
    print(f"{passed} passed, {failed} failed")
    raise typer.Exit(1 if failed else 0)
