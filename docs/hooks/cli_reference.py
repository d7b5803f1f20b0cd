"""An mkdocs hook: the CLI reference page, generated from the `tom` command itself.

The page `reference/cli.md` holds the marker `<!-- tom commands -->`; this hook replaces it with
every command's help, usage, arguments and options, read from the click group that typer builds,
so the reference cannot drift from `tom --help`.  The typer app is found through the `tom` entry
point (`tomcli.__main__.main` imports the module that holds it), wherever that module lives.  That
module attaches most commands only when one of them is run (so that `tom run` starts fast): its
`attach…` functions are called first, so that every command is there.
"""

from __future__ import annotations

import ast
import importlib
import inspect
from types import ModuleType
from typing import Any

import click
import typer.main

MARKER = "<!-- tom commands -->"
PAGE = "reference/cli.md"


def tom_app() -> typer.Typer:
    """The typer app behind `tom`: the one in the module `tomcli.__main__.main` imports its `main` from."""
    entry = importlib.import_module("tomcli.__main__")
    for node in ast.walk(ast.parse(inspect.getsource(entry))):
        if isinstance(node, ast.ImportFrom) and node.module and any(a.name == "main" for a in node.names):
            module = importlib.import_module(node.module)
            apps = [value for value in vars(module).values() if isinstance(value, typer.Typer)]
            if len(apps) == 1:
                attach_every_command(module)
                return apps[0]
    raise LookupError("tomcli.__main__ imports its `main` from no module holding one typer app")


def attach_every_command(module: ModuleType) -> None:
    """Call the module's `attach…` functions: those that attach commands on demand."""
    for name, value in vars(module).items():
        if name.startswith("attach") and callable(value) and not inspect.signature(value).parameters:
            value()


def cell(text: str | None) -> str:
    """Text fit for one Markdown table cell."""
    return " ".join((text or "").split()).replace("|", "\\|")


def parameter_rows(command: click.Command, context: click.Context) -> list[str]:
    rows = []
    for parameter in command.get_params(context):
        if getattr(parameter, "hidden", False):
            continue
        if isinstance(parameter, click.Option):
            record = parameter.get_help_record(context)
            if record is None:
                continue
            names, help_text = record
        else:
            names = parameter.make_metavar(context)
            help_text = getattr(parameter, "help", "") or ""
            if parameter.required:
                help_text += " [required]"
        rows.append(f"| `{cell(names)}` | {cell(help_text)} |")
    return rows


def command_section(name: str, command: click.Command, parent: click.Context) -> str:
    context = click.Context(command, info_name=name, parent=parent)
    usage = " ".join(["tom", name, *command.collect_usage_pieces(context)])
    lines = [f"## `tom {name}`", "", inspect.cleandoc(command.help or ""), "", "```text", usage, "```", ""]
    rows = parameter_rows(command, context)
    if rows:
        lines += ["| argument or option | what it does |", "| --- | --- |", *rows, ""]
    return "\n".join(lines)


def reference() -> str:
    """The help of `tom` and of each of its commands, as Markdown."""
    group = typer.main.get_command(tom_app())
    root = click.Context(group, info_name="tom")
    usage = "tom [OPTIONS] COMMAND [ARGS]..."
    sections = [inspect.cleandoc(group.help or ""), "", "```text", usage, "```", ""]
    rows = parameter_rows(group, root)
    if rows:
        sections += ["| option | what it does |", "| --- | --- |", *rows, ""]
    assert isinstance(group, click.Group)
    for name in group.list_commands(root):
        command = group.get_command(root, name)
        if command is not None and not command.hidden:
            sections.append(command_section(name, command, root))
    return "\n".join(sections)


def on_page_markdown(markdown: str, page: Any, **_: Any) -> str:
    if page.file.src_uri != PAGE:
        return markdown
    if MARKER not in markdown:
        raise ValueError(f"{PAGE} lost its marker {MARKER}")
    return markdown.replace(MARKER, reference())
