"""The `tom` app: its commands listed and loaded when asked for, the version, completion, usage errors."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

import tomcli
from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS


def tom_process(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    """`python -m tomcli ARGS`, for what only the real process shows (completion scripts)."""
    return subprocess.run(
        [sys.executable, "-m", "tomcli", *args],
        capture_output=True,
        timeout=60,
        env={**os.environ, **(env or {})},
    )


def test_missing_file_and_usage_errors():
    result = tom("run", "no/such/story.tom")
    assert result.returncode == 1 and "no such file" in result.stderr.decode()
    assert "Traceback" not in result.stderr.decode()
    assert tom("run").returncode == 2
    assert tom("frobnicate").returncode == 2


def test_version():
    result = tom("--version")
    assert result.returncode == 0 and result.stdout.decode() == f"tom {tomcli.__version__}\n"


def test_shell_completion_is_offered_for_bash_zsh_and_fish():
    assert "--install-completion" in tom("--help").stdout.decode()
    named = {"_TYPER_COMPLETE_TEST_DISABLE_SHELL_DETECTION": "1"}  # take the shell's name, not the parent's
    for shell, marker in (
        ("bash", "complete -o default -F _tom_completion tom"),
        ("zsh", "#compdef tom"),
        ("fish", "complete --command tom"),
    ):
        result = tom_process("--show-completion", shell, env=named)
        assert result.returncode == 0 and marker in result.stdout.decode(), shell


def test_help_lists_every_command():
    result = tom("--help")
    lines = result.stdout.decode().splitlines()
    table = lines[next(i for i, line in enumerate(lines) if "Commands" in line) + 1 :]
    rows = table[: next(i for i, line in enumerate(table) if line.startswith("╰"))]
    assert result.returncode == 0
    assert [row[2:].split()[0] for row in rows if row[2:3].strip()] == [
        "run",
        "check",
        "draw",
        "eval",
        "listen",
        "shell",
        "track",
        "plan",
    ]


OTHER_COMMAND_MODULES = (
    "tomcli.interfaces.commands.draw",
    "tomcli.interfaces.commands.eval",
    "tomcli.interfaces.commands.listen",
    "tomcli.interfaces.commands.shell",
    "tomcli.interfaces.commands.track",
)


def modules_loaded_by(command: str) -> set[str]:
    """The modules `tom COMMAND sally_anne.tom` has imported when it ends."""
    program = (
        "import sys\n"
        f"sys.argv = ['tom', {command!r}, {str(SCENARIOS / 'sally_anne.tom')!r}]\n"
        "from tomcli.interfaces.cli import main\n"
        "try:\n    main()\n"
        "finally:\n    print(' '.join(sorted(sys.modules)), file=sys.stderr)\n"
    )
    result = subprocess.run([sys.executable, "-c", program], capture_output=True, timeout=60)
    assert result.returncode == 0
    return set(result.stderr.decode().split())


@pytest.mark.parametrize("command", ["run", "check"])
def test_run_and_check_start_without_the_other_commands(command):
    """`tom run` and `tom check` are what scripts call: they must not pay for the other commands."""
    loaded = modules_loaded_by(command)
    assert f"tomcli.interfaces.commands.{command}" in loaded
    assert loaded.isdisjoint([*OTHER_COMMAND_MODULES, "prompt_toolkit", "graphviz", "rich"])


def test_run_starts_without_what_only_check_needs():
    loaded = modules_loaded_by("run")
    check_only = ["tomcli.interfaces.commands.check", "tomcli.interfaces.junit", "tomcli.interfaces.outputs"]
    assert "tomcli.interfaces.commands.run" in loaded and loaded.isdisjoint(check_only)


@pytest.mark.parametrize("command", ["run", "check", "draw", "eval", "listen", "shell", "track"])
def test_help_shows_the_help_of_every_argument(command):
    """click 8.5 with typer 0.24 drops arguments' help texts: the bounds on click keep them."""
    import click
    import typer.main

    from tomcli.interfaces import cli

    group = typer.main.get_command(cli.app)
    assert isinstance(group, click.Group)
    loaded = group.get_command(click.Context(group), command)
    assert loaded is not None
    arguments = [p for p in loaded.params if isinstance(p, click.Argument)]
    shown = " ".join(tom(command, "--help").stdout.decode().split())
    for argument in arguments:
        text = getattr(argument, "help", None)
        assert text, f"{command} {argument.name} has no help"
        assert " ".join(text.split())[:30] in shown.replace("│ ", ""), (command, argument.name)


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("TOM_MAX_INPUT_BYTES", "²"),
        ("TOM_MAX_INPUT_BYTES", "99999999999999999999999"),
        ("TOM_MAX_INPUT_BYTES", "1099511627776"),
        ("TOM_MAX_LINE_BYTES", "9223372036854775806"),
    ],
)
def test_a_bad_limit_in_the_environment_is_a_usage_error_naming_it(name, value):
    result = tom_process("run", str(SCENARIOS / "sally_anne.tom"), env={name: value})
    err = result.stderr.decode()
    assert result.returncode == 2 and "Traceback" not in err and result.stdout == b""
    assert err.startswith(f"error: {name}={value!r} is not a number of bytes from 1 to 1073741824\n")


@pytest.mark.parametrize("args", [["run", "-"], ["shell"], ["listen"], ["track"], ["draw", "-"]])
def test_a_closed_standard_input_is_a_usage_error(args):
    result = subprocess.run(
        [sys.executable, "-m", "tomcli", *args], stdin=subprocess.DEVNULL, capture_output=True, timeout=60,
        preexec_fn=lambda: os.close(0),
    )  # fmt: skip
    err = result.stderr.decode()
    assert result.returncode == 2 and "Traceback" not in err
    assert err.startswith("error: standard input is closed\n")
