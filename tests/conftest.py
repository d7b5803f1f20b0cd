"""Shared fixtures: the story helpers live in `tests.support`, imported by the test modules."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS


@pytest.fixture
def scenarios():
    """The folder of example stories shipped with the project."""
    return SCENARIOS
