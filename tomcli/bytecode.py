"""Compiled bytecode of tomcli's own modules, kept in the user's cache directory between runs.

Where Python writes no bytecode (`PYTHONDONTWRITEBYTECODE=1` or `python -B`, common in CI and
containers), an editable install compiles every tomcli module again at each start, which is a
large part of `tom run`'s start-up.  So the `tom` command, and only it (importing tomcli as a
library changes no import behaviour), puts a finder first on `sys.meta_path` that loads tomcli's
modules with a loader keeping their code in `$XDG_CACHE_HOME/tomcli/bytecode` (by default
`~/.cache/tomcli/bytecode`), never next to the sources.

A cached file's path names its source's path, the Python implementation and the optimisation
level; it begins with Python's magic number and a hash of the source, so a changed source (or
another Python) is compiled afresh.  Files are written whole and renamed into place, so runs at
the same time never read half of one.  A cache that cannot be read or written is passed over
silently: the module is compiled as Python would have.  `TOM_NO_BYTECODE_CACHE=1` turns it off.
"""

from __future__ import annotations

import marshal
import os
import sys
from collections.abc import Sequence
from contextlib import suppress
from importlib.machinery import ModuleSpec, PathFinder, SourceFileLoader
from importlib.util import MAGIC_NUMBER, source_hash
from pathlib import Path
from types import CodeType, ModuleType

from tomcli.cache import cache_home

OPT_OUT_ENV = "TOM_NO_BYTECODE_CACHE"
PACKAGE = __name__.partition(".")[0]


def install() -> None:
    """Cache tomcli's bytecode for the rest of this run, where Python writes none of its own and the
    user has not opted out.  Call it before the modules to be cached are imported."""
    folder = cache_folder()
    if sys.dont_write_bytecode and not os.environ.get(OPT_OUT_ENV) and folder is not None:
        sys.meta_path.insert(0, BytecodeCacheFinder(folder))


def cache_folder() -> Path | None:
    """`$XDG_CACHE_HOME/tomcli/bytecode` (by default under `~/.cache`) for this Python, or None where
    no absolute user cache directory is known (the XDG spec says to ignore a relative one)."""
    home = cache_home()
    if home is None:
        return None
    optimisation = f".opt-{sys.flags.optimize}" if sys.flags.optimize else ""
    return home / "bytecode" / f"{sys.implementation.cache_tag}{optimisation}"


class BytecodeCacheFinder:
    """A meta path finder (the protocol of `importlib.abc.MetaPathFinder`, not its class: importing
    `importlib.abc` alone costs some 7 ms) that finds tomcli's modules as Python's own path finder
    does and gives their source files a `CachingLoader`; other modules are left to the next finders."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> ModuleSpec | None:
        if fullname.partition(".")[0] != PACKAGE:
            return None
        spec = PathFinder.find_spec(fullname, path, target)
        if spec is None or type(spec.loader) is not SourceFileLoader or spec.origin is None:
            return None
        loader = CachingLoader(fullname, spec.origin, self.folder)
        spec.loader = loader
        spec.cached = str(loader.cached)
        return spec


class CachingLoader(SourceFileLoader):
    """Python's loader of a source file, with its compiled code kept in `cached` between runs."""

    def __init__(self, fullname: str, path: str, folder: Path) -> None:
        super().__init__(fullname, path)
        source = Path(path).absolute()
        # The source's own path under the folder: the same module in two checkouts never collides.
        self.cached = (folder / source.relative_to(source.anchor)).with_suffix(".pyc")

    def get_code(self, fullname: str) -> CodeType:
        source = self.get_data(self.path)
        header = MAGIC_NUMBER + source_hash(source)
        try:
            data = self.cached.read_bytes()
            if data.startswith(header):
                code = marshal.loads(memoryview(data)[len(header) :])
                if isinstance(code, CodeType):
                    return code
        except (OSError, EOFError, ValueError, TypeError):  # absent, unreadable or not marshal data
            pass
        code = self.source_to_code(source, self.path)
        self._write(header + marshal.dumps(code))
        return code

    def _write(self, data: bytes) -> None:
        """Write the whole file under a new name of its own (a process id alone may repeat in another
        container sharing the cache), then rename it into place."""
        partial = self.cached.with_name(f"{self.cached.name}.{os.getpid()}-{os.urandom(4).hex()}.partial")
        try:
            self.cached.parent.mkdir(parents=True, exist_ok=True)
            partial.write_bytes(data)
            os.replace(partial, self.cached)
        except OSError:
            with suppress(OSError):
                partial.unlink()
