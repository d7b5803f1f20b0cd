"""Fixtures of the interface tests: the whole `tom` app, as the entry point runs it."""

from __future__ import annotations

import pytest
import typer

from tomcli.interfaces.cli import app


@pytest.fixture
def tom_app() -> typer.Typer:
    """The `tom` app, for typer's `CliRunner` (its group loads each command when asked for)."""
    return app
