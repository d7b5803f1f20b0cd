"""The `tom` command: run and check stories (more commands register themselves here)."""

from __future__ import annotations

import json
from typing import Annotated

import typer

from tomcli.errors import TomError
from tomcli.interfaces.stories import replay, report, story_files
from tomcli.story.session import show_expected

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    help="Track what every agent in a story believes, to any depth, with Dynamic Epistemic Logic.",
    context_settings={"help_option_names": ["-h", "--help"]},
)


@app.command()
def run(
    files: Annotated[list[str], typer.Argument(help="Story files (.tom); '-' reads standard input.")],
    json_out: Annotated[bool, typer.Option("--json", help="One JSON object per question, per line.")] = False,
) -> None:
    """Tell each story and answer its questions."""
    failed = False
    for path in files:
        try:
            for reply in replay(path):
                if json_out:
                    print(json.dumps(reply.to_json(), ensure_ascii=False), flush=True)
                else:
                    print(f"{reply.question}\n  {reply.answer.say}", flush=True)
        except TomError as error:
            report(error)
            failed = True
    raise typer.Exit(1 if failed else 0)


@app.command()
def check(
    paths: Annotated[list[str], typer.Argument(help="Story files or directories of .tom files.")],
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="List passing questions too.")] = False,
) -> None:
    """Verify the expectations (`=> answer`) written in stories."""
    passed = failed = 0
    for path in story_files(paths):
        try:
            for reply in replay(path):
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
                print(f"  expected: {show_expected(reply.expected)}")  # type: ignore[arg-type]
                print(f"  got:      {show_value(reply.answer.value)} ({reply.answer.say})")
        except TomError as error:
            failed += 1
            report(error)
    print(f"{passed} passed, {failed} failed")
    raise typer.Exit(1 if failed else 0)


def show_value(value: object) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    items = [v if isinstance(v, str) else f"({', '.join(v)})" for v in value]  # type: ignore[union-attr]
    return ", ".join(items) or "nowhere"


def _register_commands() -> None:
    """Import the modules that add subcommands to `app` (each keeps its heavy imports lazy)."""
    import tomcli.interfaces.draw_command  # noqa: F401


def main() -> None:
    _register_commands()
    app()
