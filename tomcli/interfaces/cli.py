"""The `tom` command: the one module that knows every command; nothing imports it but the entry point.

Each command is a function defined in its own module of `tomcli.interfaces.commands` and knows
nothing of the app.  The app's click group imports a command's module only when that command is
asked for (`LazyCommands`), so that `tom run` starts without importing the others.  Other code gets
the whole group as `typer.main.get_command(app)`, and each command from its `get_command`.
"""

from __future__ import annotations

import errno
import importlib
import os
import sys
from typing import Annotated, NoReturn

import click
import typer
from typer.core import TyperGroup
from typer.main import get_command_from_info
from typer.models import CommandInfo

from tomcli import __version__
from tomcli.interfaces.terminal import drop_diagnostics_if_stderr_is_closed

# Each command's name: its module and function, in the order `tom --help` lists them.
COMMANDS = {
    "run": ("tomcli.interfaces.commands.run", "run"),
    "check": ("tomcli.interfaces.commands.check", "check"),
    "draw": ("tomcli.interfaces.commands.draw", "draw"),
    "eval": ("tomcli.interfaces.commands.eval", "evaluate"),
    "listen": ("tomcli.interfaces.commands.listen", "listen"),
    "shell": ("tomcli.interfaces.commands.shell", "shell"),
    "track": ("tomcli.interfaces.commands.track", "track"),
    "plan": ("tomcli.interfaces.commands.plan", "plan_command"),
}

# How a broken standard output fails a write: a closed pipe, a full disk, a gone terminal.
STDOUT_FAILURES = {errno.EPIPE, errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EBADF}


class LazyCommands(TyperGroup):
    """The commands of `COMMANDS`, each module imported when its command is first asked for."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in COMMANDS:
            return None
        if cmd_name not in self.commands:
            module, function = COMMANDS[cmd_name]
            callback = getattr(importlib.import_module(module), function)
            self.commands[cmd_name] = get_command_from_info(
                CommandInfo(name=cmd_name, callback=callback),
                pretty_exceptions_short=app.pretty_exceptions_short,
                rich_markup_mode=self.rich_markup_mode,
            )
        return self.commands[cmd_name]

    def resolve_command(
        self, ctx: click.Context, args: list[str]
    ) -> tuple[str | None, click.Command | None, list[str]]:
        """An unknown command is told the closest known ones, so all of them are loaded to compare."""
        if args and args[0] not in COMMANDS:
            for name in COMMANDS:
                self.get_command(ctx, name)
        return super().resolve_command(ctx, args)


app = typer.Typer(
    cls=LazyCommands,
    pretty_exceptions_enable=False,
    help="Track what every agent in a story believes, to any depth, with Dynamic Epistemic Logic.",
    context_settings={"help_option_names": ["-h", "--help"]},
)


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
        group = context.command
        assert isinstance(group, click.Group)
        shell = group.get_command(context, "shell")
        assert shell is not None
        context.invoke(shell)


def main() -> None:
    """Run the command.  A standard output that cannot be written (closed, a full disk) is one line
    on stderr and exit 1; a reader that stopped reading (`tom run … | head`) ends it quietly, exit 1."""
    drop_diagnostics_if_stderr_is_closed()
    from tomcli.sources import InputLimits, SettingError

    if sys.stdout is None:  # started with `>&-`
        _stop("standard output is closed")
    try:
        try:
            InputLimits.from_environment()  # a bad setting stops `tom` before any input is read
            app(prog_name="tom")  # also as `python -m tomcli`, so completion scripts name `tom`
        finally:
            sys.stdout.flush()
    except SettingError as error:
        print(error.render(), file=sys.stderr)
        raise SystemExit(2) from None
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
