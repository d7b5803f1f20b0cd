"""The files `tom check` and `tom eval` write besides stdout (`--junit`, `--summary-json`,
`--disagreements`): never one of their own inputs, and never half-written."""

from __future__ import annotations

import os
import stat
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import NoReturn, TextIO

from tomcli.errors import printable
from tomcli.interfaces.replace_file import replacing
from tomcli.sources import STDIN


def refuse_inputs_as_outputs(outputs: dict[str, Path | None], inputs: list[str]) -> None:
    """A usage error (exit 2) if an output option names a file that is also read (a file given,
    one inside a folder given, or what standard input is), or one another output names too;
    checked before any of them is opened."""
    read = _files_read(inputs)
    named: dict[FileIdentity, str] = {}
    for option, output in outputs.items():
        if output is None:
            continue
        identity = _identity(output)
        if identity in read:
            usage_error(f"{option} '{output}' is also an input; writing it would destroy it")
        if identity in named:
            usage_error(f"{named[identity]} and {option} both name '{output}'")
        named[identity] = option


FileIdentity = tuple[int, int] | Path


def names_an_input(output: Path, inputs: list[str]) -> bool:
    """Whether writing `output` would write over one of the files `inputs` reads."""
    return _identity(output) in _files_read(inputs)


def _files_read(inputs: list[str]) -> set[FileIdentity]:
    return {identity for path in inputs for identity in _identities_read(path)}


def _identities_read(path: str) -> Iterator[FileIdentity]:
    """The files reading `path` reads: standard input's file (if it is one), or the file, or
    every file under the folder."""
    if path == STDIN:
        yield from _standard_input()
        return
    given = Path(path)
    yield _identity(given)
    if given.is_dir():
        yield from (_identity(inner) for inner in given.rglob("*") if inner.is_file())


def _standard_input() -> Iterator[FileIdentity]:
    """What `< FILE` gave as standard input, by device and inode; a pipe or terminal is no file."""
    try:
        status = os.fstat(sys.stdin.fileno())
    except (AttributeError, ValueError, OSError):  # closed, or not backed by a descriptor
        return
    if stat.S_ISREG(status.st_mode):
        yield (status.st_dev, status.st_ino)


def _identity(path: Path) -> FileIdentity:
    """One file however it is named: by device and inode if it exists, else by its absolute path."""
    try:
        status = path.stat()
    except OSError:
        return path.resolve()
    return (status.st_dev, status.st_ino)


@contextmanager
def atomic_output(path: Path, option: str) -> Iterator[TextIO]:
    """A file to write `path` through, whole or not at all (`replacing`); an OSError is a usage error."""
    try:
        with replacing(path) as handle:
            yield handle
    except OSError as error:
        usage_error(f"cannot write {option} '{path}': {error.strerror}")


def usage_error(message: str) -> NoReturn:
    """Say what is wrong with the command line and stop with the usage exit code, 2."""
    print(f"error: {printable(message)}", file=sys.stderr)
    raise SystemExit(2)
