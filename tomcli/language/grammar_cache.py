"""Where the built parser is kept between runs: Lark's cache of the story grammar, in the private
user cache directory only (`tomcli.cache`), since loading it unpickles it."""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import lark

from tomcli.cache import private_cache_home, safe_to_load


def grammar_cache_path(grammar: str) -> str | None:
    """Where Lark keeps the built parser between runs: the private user cache directory, one file
    per grammar, Lark and Python version (Lark checks the hash inside too).  None (build without a
    cache: slower, never unsafe) where there is no such directory or the file there may have been
    written by someone else, since loading it unpickles it; never Lark's own file in `$TMPDIR`,
    whose predictable name anyone could plant first."""
    folder = private_cache_home()
    if folder is None:
        return None
    key = f"{grammar}{lark.__version__}{sys.version_info[:2]}"
    path = folder / f"grammar-{hashlib.sha256(key.encode()).hexdigest()[:16]}.lark-cache"
    if not safe_to_load(path):
        return None
    if not path.exists():  # about to be built: the parsers of older grammars need not pile up
        _forget_old_parsers(folder)
    return str(path)


KEPT_PARSERS = 3  # built parsers of other grammars kept (other installed versions, other Pythons)


def _forget_old_parsers(folder: Path) -> None:
    """Remove all but the `KEPT_PARSERS` most recently written built parsers (another process may be
    removing them too: a file already gone is fine)."""

    def written(path: Path) -> float:
        try:
            return path.stat().st_mtime
        except OSError:
            return 0.0

    built = sorted(folder.glob("grammar-*.lark-cache"), key=written, reverse=True)
    for old in built[KEPT_PARSERS:]:
        old.unlink(missing_ok=True)
