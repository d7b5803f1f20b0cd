"""The `tom` command: run and check stories (more commands register themselves here)."""

from __future__ import annotations

import sys
from enum import StrEnum
from typing import Annotated

import typer

from tomcli.errors import TomError
from tomcli.interfaces.sinks import (
    AnimatedOption,
    RobotOption,
    SayOption,
    json_instead_of_console,
    open_voice,
)
from tomcli.interfaces.stories import replay, report, story_files
from tomcli.language.ast import TrustPolicy
from tomcli.story.render import show

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    help="Track what every agent in a story believes, to any depth, with Dynamic Epistemic Logic.",
    context_settings={"help_option_names": ["-h", "--help"]},
)


class Containers(StrEnum):
    """The paper's boxes have lids (closed); ToMi, ToM-bAbI and Hi-ToM assume open containers."""

    open = "open"
    closed = "closed"


ContainersOption = Annotated[
    Containers,
    typer.Option(
        "--containers",
        help="Open: entering a room shows what its containers hold. A story's own "
        "'The containers are open.' / 'closed' wins.",
    ),
]


TrustOption = Annotated[
    TrustPolicy,
    typer.Option(
        "--trust",
        help="Whom listeners believe: everyone, nobody, or hitom (only a speaker who left the room "
        "later). A story's own 'Agents trust …' wins.",
    ),
]


@app.callback(invoke_without_command=True)
def _no_command(context: typer.Context) -> None:
    """With no command, `tom` starts the interactive shell."""
    if context.invoked_subcommand is None:
        from tomcli.interfaces.shell_command import shell

        context.invoke(shell)


@app.command()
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
    with open_voice(json_instead_of_console(say) if json_out else say, robot, animated) as voice:
        for path in files:
            try:
                voice.speak(replay(path, containers is Containers.open, trust))
            except TomError as error:
                report(error)
                failed = True
    raise typer.Exit(1 if failed else 0)


@app.command()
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


def _register_commands() -> None:
    """Import the modules that add subcommands to `app` (each keeps its heavy imports lazy)."""
    import tomcli.interfaces.draw_command
    import tomcli.interfaces.evaluate
    import tomcli.interfaces.listen
    import tomcli.interfaces.shell_command
    import tomcli.interfaces.track  # noqa: F401


def main() -> None:
    if sys.argv[1:2] not in (["run"], ["check"]):  # `tom run` starts faster without the others
        _register_commands()
    app()
