"""A benchmark's printed table, also written as a Markdown snippet that the docs include.

Each script takes `--markdown FILE`: what it prints still goes to the terminal, and the same
lines land in FILE as a fenced block under the machine and date they were measured on, so the
design pages show figures a script wrote rather than figures copied by hand.
"""

from __future__ import annotations

import argparse
import datetime
import io
import os
import platform
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TextIO


def machine() -> str:
    """The processor, its cores, Python and the system: what the figures depend on."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, {platform.system()}"


class _Tee(io.TextIOBase):
    """Writes to the terminal and keeps a copy."""

    def __init__(self, terminal: TextIO) -> None:
        self.terminal = terminal
        self.copy = io.StringIO()

    def write(self, text: str) -> int:
        self.copy.write(text)
        return self.terminal.write(text)

    def flush(self) -> None:
        self.terminal.flush()


def add_markdown_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--markdown", type=Path, metavar="FILE", help="also write the table to FILE as Markdown"
    )


def _command() -> str:
    """How the script was run, without its `--markdown FILE`: the line a reader can run again."""
    words = [f"benchmarks/{Path(sys.argv[0]).name}"]
    rest = iter(sys.argv[1:])
    for word in rest:
        if word == "--markdown":
            next(rest, None)
        elif not word.startswith("--markdown="):
            words.append(word)
    return " ".join(words)


@contextmanager
def markdown_output(path: Path | None) -> Iterator[None]:
    """Print as usual; with a path, also write what was printed there as a Markdown snippet."""
    if path is None:
        yield
        return
    tee = _Tee(sys.stdout)
    sys.stdout = tee
    try:
        yield
    finally:
        sys.stdout = tee.terminal
    today = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d")
    path.parent.mkdir(parents=True, exist_ok=True)
    table = tee.copy.getvalue().rstrip()
    path.write_text(f"Written by `{_command()}` on {today}, on {machine()}.\n\n```text\n{table}\n```\n")
