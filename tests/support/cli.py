"""`tom ARGS` run inside the test process by click's runner: what a command prints and its exit
status, without the start-up of a new interpreter (the entry point's own process is tested apart)."""

from __future__ import annotations

import sys
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import BinaryIO

from typer.testing import CliRunner

from tomcli.interfaces.cli import app


@dataclass(frozen=True)
class Ran:
    """What a command did, as `subprocess.run` reports it."""

    returncode: int
    stdout: bytes
    stderr: bytes
    output: bytes = b""  # stdout and stderr together, in the order written, as a terminal shows them


class TerminalRunner(CliRunner):
    """Click's runner with a terminal's line-buffered standard output and error, so that the two
    mixed (`Ran.output`) are in the order the lines were written, as a terminal shows them."""

    @contextmanager
    def isolation(self, *args: object, **kwargs: object) -> Iterator[tuple[object, ...]]:
        with super().isolation(*args, **kwargs) as streams:
            for stream in (sys.stdout, sys.stderr):
                stream.reconfigure(line_buffering=True)
            yield streams


def tom(
    *args: str, stdin: bytes | BinaryIO | None = None, env: Mapping[str, str | None] | None = None
) -> Ran:
    """Run `tom ARGS` with `env` set (a None unsets the variable), `stdin` its standard input (bytes,
    or an open binary file where the command needs a file descriptor); an exception the command
    did not turn into an exit status is raised here, as a traceback would end the real command."""
    result = TerminalRunner().invoke(app, list(args), input=stdin, env=env, prog_name="tom")
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception
    return Ran(result.exit_code, result.stdout_bytes, result.stderr_bytes, result.output_bytes)
