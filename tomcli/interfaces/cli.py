"""The `tom` command: the one module that attaches the commands to the app; nothing imports it
but the entry point.

Each command is a function defined in its own module and knows nothing of the app.  `tom run`
and `tom check` are always attached; the others only when one of them may be the command,
so that `tom run` starts without importing them.
"""

from __future__ import annotations

import sys
from functools import cache

import typer

from tomcli.interfaces.story_commands import check, run

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    help="Track what every agent in a story believes, to any depth, with Dynamic Epistemic Logic.",
    context_settings={"help_option_names": ["-h", "--help"]},
)
app.command()(run)
app.command()(check)

FAST_COMMANDS = (["run"], ["check"])  # `sys.argv[1:2]` of the commands attached alone


@app.callback(invoke_without_command=True)
def _no_command(context: typer.Context) -> None:
    """With no command, `tom` starts the interactive shell."""
    if context.invoked_subcommand is None:
        from tomcli.interfaces.shell_command import shell

        context.invoke(shell)


@cache
def attach_other_commands() -> None:
    """Attach every command besides `run` and `check` (each module keeps its heavy imports lazy)."""
    from tomcli.interfaces.draw_command import draw
    from tomcli.interfaces.evaluate import evaluate
    from tomcli.interfaces.listen import listen
    from tomcli.interfaces.shell_command import shell
    from tomcli.interfaces.track import track

    app.command()(draw)
    app.command("eval")(evaluate)
    app.command()(listen)
    app.command()(shell)
    app.command()(track)


def main() -> None:
    if sys.argv[1:2] not in FAST_COMMANDS:
        attach_other_commands()
    app()
