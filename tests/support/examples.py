"""How many examples a property test tries, relative to the Hypothesis profile in use.

The profiles (`tests/conftest.py`) set one count for the whole suite; a test whose examples cost
much more or much less than the usual asks for a multiple of it, so that `thorough` scales it too.
"""

from __future__ import annotations

import os

from hypothesis import settings

# `ci`, `dev` or `thorough` (registered in tests/conftest.py): `ci` where the CI variable is set.
PROFILE = os.environ.get("HYPOTHESIS_PROFILE") or ("ci" if os.environ.get("CI") else "dev")


def examples(scale: float) -> int:
    """`scale` times the profile's example count, at least one: `@settings(max_examples=examples(0.4))`."""
    return max(1, round(settings.default.max_examples * scale))
