"""Fixtures of the interface tests: the whole `tom` app, as `tom` with any command builds it."""

from __future__ import annotations

import pytest
import typer

from tomcli.interfaces.cli import app, attach_other_commands


@pytest.fixture
def tom_app() -> typer.Typer:
    """The `tom` app with every command attached, for typer's `CliRunner`."""
    attach_other_commands()
    return app
