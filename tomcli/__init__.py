"""tomcli: a Theory-of-Mind engine that tracks beliefs about beliefs with Dynamic Epistemic Logic.

The Python API (`tomcli.api`): `Tom` tells a story and answers questions about it, `load`
reads a story file, answers are `Answer`s (a `Why?`'s a `WhyAnswer`), `beliefs()` gives
`Belief`s, bad input raises `TomError` and warnings are `TomWarning`s.  They are imported on
first use, so that the `tom` command starts without them.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING

__version__ = "0.1.0"

_HOMES = {
    "Tom": "tomcli.api",
    "load": "tomcli.api",
    "Belief": "tomcli.api",
    "TomWarning": "tomcli.api",
    "TomError": "tomcli.errors",
    "Answer": "tomcli.story.questions.answer",
    "WhyAnswer": "tomcli.story.questions.why_answer",
}
__all__ = ["Answer", "Belief", "Tom", "TomError", "TomWarning", "WhyAnswer", "__version__", "load"]

if TYPE_CHECKING:
    from tomcli.api import Belief, Tom, TomWarning, load
    from tomcli.errors import TomError
    from tomcli.story.questions.answer import Answer
    from tomcli.story.questions.why_answer import WhyAnswer


def __getattr__(name: str) -> object:
    if name in _HOMES:
        return getattr(import_module(_HOMES[name]), name)
    raise AttributeError(f"module 'tomcli' has no attribute {name!r}")


def __dir__() -> list[str]:
    """What Tab completes in a notebook: the API, not this module's own imports."""
    return sorted([*__all__, "__doc__", "__file__", "__name__", "__path__"])
