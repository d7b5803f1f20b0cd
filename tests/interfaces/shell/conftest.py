"""Every shell test keeps its history and unsaved stories in a folder of its own."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True)
def private_state_directory(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    return tmp_path / "state" / "tomcli"
