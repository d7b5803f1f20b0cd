"""The documentation tests' marker: `slow` examples still run; `-m "not slow"` leaves them out."""

from __future__ import annotations

import pytest


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers", "slow: a documentation example that takes seconds (a whole benchmark file)"
    )
