"""Fixtures of the interface tests: the whole `tom` app, as the entry point runs it, and benchmark
files in the ToMi format (one with refused sentences)."""

from __future__ import annotations

from pathlib import Path

import pytest
import typer

from tests.support.tomi import REFUSED, STORY, TRACE
from tomcli.interfaces.cli import app


@pytest.fixture
def tom_app() -> typer.Typer:
    """The `tom` app, for typer's `CliRunner` (its group loads each command when asked for)."""
    return app


@pytest.fixture
def tomi_file(tmp_path: Path) -> Path:
    path = tmp_path / "stories.txt"
    path.write_text(STORY)
    (tmp_path / "stories.trace").write_text(TRACE)
    return path


@pytest.fixture
def refused_file(tmp_path: Path) -> Path:
    path = tmp_path / "refused.txt"
    path.write_text(REFUSED)
    return path
