"""Tests that need a program outside Python skip where it is absent, naming the Debian package.

`.ci/run` installs the packages, so CI runs these tests; a fresh machine skips them and says
what to install.
"""

from __future__ import annotations

import shutil

import pytest


def requires(program: str, package: str) -> pytest.MarkDecorator:
    """A mark that skips the test unless `program` is on PATH: 'install the Debian package X'."""
    return pytest.mark.skipif(
        shutil.which(program) is None,
        reason=f"needs {program}: install the Debian package {package} (apt-get install {package})",
    )
