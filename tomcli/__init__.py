"""tomcli: a Theory-of-Mind engine that tracks beliefs about beliefs with Dynamic Epistemic Logic.

The Python API (`tomcli.api`): `Tom` tells a story and answers questions about it, `load`
reads a story file, answers are `Answer`s, and bad input raises `TomError`.  They are
imported on first use, so that the `tom` command starts without them.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING

__version__ = "0.1.0"
__all__ = ["Answer", "Tom", "TomError", "__version__", "load"]

_HOMES = {
    "Tom": "tomcli.api",
    "load": "tomcli.api",
    "TomError": "tomcli.errors",
    "Answer": "tomcli.story.questions.answer",
}

if TYPE_CHECKING:
    from tomcli.api import Tom, load
    from tomcli.errors import TomError
    from tomcli.story.questions.answer import Answer


def __getattr__(name: str) -> object:
    if name in _HOMES:
        return getattr(import_module(_HOMES[name]), name)
    raise AttributeError(f"module 'tomcli' has no attribute {name!r}")
