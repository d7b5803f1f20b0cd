"""The `tom` command: the one module that attaches the commands to the app; nothing imports it
but the entry point.

Each command is a function defined in its own module and knows nothing of the app.  `tom run` is
always attached; `tom check` alone when it is the command, and the others only when one of them
may be the command, so that `tom run` and `tom check` start without importing the rest.
"""

from __future__ import annotations

import errno
import os
import sys
from functools import cache
from typing import Annotated, NoReturn

import typer

from tomcli import __version__
from tomcli.interfaces.commands.run import run

app = typer.Typer(
    pretty_exceptions_enable=False,
    help="Track what every agent in a story believes, to any depth, with Dynamic Epistemic Logic.",
    context_settings={"help_option_names": ["-h", "--help"]},
)
app.command()(run)

# How a broken standard output fails a write: a closed pipe, a full disk, a gone terminal.
STDOUT_FAILURES = {errno.EPIPE, errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EBADF}


def _print_version(wanted: bool) -> None:
    if wanted:
        print(f"tom {__version__}")
        raise typer.Exit()


@app.callback(invoke_without_command=True)
def _no_command(
    context: typer.Context,
    version: Annotated[
        bool,
        typer.Option("--version", callback=_print_version, is_eager=True, help="Print the version and exit."),
    ] = False,
) -> None:
    """With no command, `tom` starts the interactive shell."""
    if context.invoked_subcommand is None:
        from tomcli.interfaces.commands.shell import shell

        context.invoke(shell)


@cache
def attach_check() -> None:
    """Attach `tom check` (it imports the JUnit writer and the output files, which `tom run` never needs)."""
    from tomcli.interfaces.commands.check import check

    app.command()(check)


@cache
def attach_other_commands() -> None:
    """Attach every command besides `run` (each module keeps its heavy imports lazy)."""
    attach_check()
    from tomcli.interfaces.commands.draw import draw
    from tomcli.interfaces.commands.eval import evaluate
    from tomcli.interfaces.commands.listen import listen
    from tomcli.interfaces.commands.shell import shell
    from tomcli.interfaces.commands.track import track

    app.command()(draw)
    app.command("eval")(evaluate)
    app.command()(listen)
    app.command()(shell)
    app.command()(track)


def main() -> None:
    """Run the command.  A standard output that cannot be written (closed, a full disk) is one line
    on stderr and exit 1; a reader that stopped reading (`tom run … | head`) ends it quietly, exit 1."""
    if sys.stdout is None:  # started with `>&-`
        _stop("standard output is closed")
    command = sys.argv[1:2]
    if command == ["check"]:
        attach_check()
    elif command != ["run"]:
        attach_other_commands()
    try:
        try:
            app(prog_name="tom")  # also as `python -m tomcli`, so completion scripts name `tom`
        finally:
            sys.stdout.flush()
    except OSError as error:
        if error.errno not in STDOUT_FAILURES or error.filename is not None:
            raise
        _stop(None if error.errno == errno.EPIPE else f"cannot write to standard output: {error.strerror}")


def _stop(message: str | None) -> NoReturn:
    """Say why on stderr and stop, without letting Python's last flush of stdout fail again."""
    if message:
        print(f"error: {message}", file=sys.stderr)
    if sys.stdout is not None:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    raise SystemExit(1)
