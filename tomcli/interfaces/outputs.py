"""The files `tom check` and `tom eval` write besides stdout (`--junit`, `--summary-json`,
`--disagreements`): never one of their own inputs, and never half-written."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import NoReturn, TextIO

from tomcli.errors import printable
from tomcli.interfaces.replace_file import replacing


def refuse_inputs_as_outputs(outputs: dict[str, Path | None], inputs: list[str]) -> None:
    """A usage error (exit 2) if an output option names a file that is also read, before either is opened."""
    read = {_identity(Path(path)) for path in inputs if path != "-"}
    for option, output in outputs.items():
        if output is not None and _identity(output) in read:
            usage_error(f"{option} '{output}' is also an input; writing it would destroy it")


def _identity(path: Path) -> tuple[int, int] | Path:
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
