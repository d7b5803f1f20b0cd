"""Fixtures of the speech tests: two replies to say."""

from __future__ import annotations

import pytest

from tomcli.story.session import Session


@pytest.fixture
def replies():
    session = Session("<test>")
    session.feed("A enters. A puts the cube in box 1.")
    return session.feed("Where is the cube? Is the cube in box 1?")
