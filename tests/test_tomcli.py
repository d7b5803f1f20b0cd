"""The package `tomcli`: its names are imported on first use, so the `tom` command starts without them."""

from __future__ import annotations

import subprocess
import sys

import pytest

import tomcli
from tomcli.api import Tom, load
from tomcli.errors import TomError
from tomcli.story.questions.answer import Answer


def test_every_public_name_is_its_home_module_s():
    assert (tomcli.Tom, tomcli.load, tomcli.TomError, tomcli.Answer) == (Tom, load, TomError, Answer)
    assert sorted(tomcli.__all__) == [
        "Answer",
        "Belief",
        "Tom",
        "TomError",
        "TomWarning",
        "WhyAnswer",
        "__version__",
        "load",
    ]
    assert all(getattr(tomcli, name) is not None for name in tomcli.__all__)


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="module 'tomcli' has no attribute 'Nope'"):
        tomcli.Nope  # noqa: B018


def test_importing_the_package_imports_none_of_them():
    program = "import sys, tomcli; print(any(m in sys.modules for m in ('tomcli.api', 'lark')))"
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, timeout=60)
    assert done.stdout.strip() == "False", done.stderr
