"""What `tom check` and `tom eval` add on a terminal, and only there: a progress bar and a red
FAIL.  Piped or redirected, their output stays plain text (and rich is never imported)."""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TextIO

RED = "\x1b[31m"
RESET = "\x1b[0m"

Advance = Callable[[], None]


def drop_diagnostics_if_stderr_is_closed() -> None:
    """Started with `2>&-`, Python has no `sys.stderr`, and `print(..., file=sys.stderr)` writes to
    stdout, between the answers or `--json` records.  Diagnostics then go to /dev/null instead (the
    exit code still says what went wrong), on descriptor 2 itself, so that no file opened later takes
    that descriptor and receives what a library or a child process writes to it."""
    if sys.stderr is not None:
        return
    descriptor = os.open(os.devnull, os.O_WRONLY)
    if descriptor != 2:
        os.dup2(descriptor, 2)
        os.close(descriptor)
    sys.stderr = open(2, "w", encoding="utf-8", errors="backslashreplace", closefd=False)  # noqa: SIM115


def on_terminal() -> bool:
    """Both outputs are a terminal: what stdout prints goes above a bar drawn on stderr."""
    return sys.stdout.isatty() and sys.stderr.isatty() and os.environ.get("TERM") != "dumb"


def red(text: str, stream: TextIO | None = None) -> str:
    """`text` in red if it goes to a terminal (`stream`, stdout by default) and NO_COLOR is unset."""
    if (stream or sys.stdout).isatty() and "NO_COLOR" not in os.environ and os.environ.get("TERM") != "dumb":
        return f"{RED}{text}{RESET}"
    return text


@contextmanager
def progress(what: str, total: int | None) -> Iterator[Advance]:
    """A function to call once per item done: a transient bar on a terminal, nothing elsewhere."""
    if not on_terminal():
        yield lambda: None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    columns = (TextColumn(what), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task(what, total=total)
        yield lambda: bar.advance(task)
