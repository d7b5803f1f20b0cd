"""Shared fixtures and the Hypothesis profiles; the story helpers live in `tests.support`.

Profiles, chosen by `HYPOTHESIS_PROFILE` (`ci` where the `CI` variable is set, else `dev`):

- `ci`: the same examples at every run (derandomized, no example database), so a red CI run
  is red again on a laptop;
- `dev`: as many examples, random ones, remembered in `.hypothesis/` to replay a failure;
- `thorough`: ten times as many, random, for a long run before a release.

None has a deadline: on a loaded machine an example's time says nothing about the code.
A test whose examples cost unusually much or little scales the count with `tests.support.examples`.
"""

from __future__ import annotations

import pytest
from hypothesis import settings

from tests.support.examples import PROFILE
from tests.support.storytelling import SCENARIOS

EXAMPLES = 25  # per property test under `ci` and `dev`: the suite stays within a minute on 2 cores

settings.register_profile("ci", max_examples=EXAMPLES, deadline=None, derandomize=True, database=None)
settings.register_profile("dev", max_examples=EXAMPLES, deadline=None)
settings.register_profile("thorough", max_examples=10 * EXAMPLES, deadline=None)
settings.load_profile(PROFILE)


def pytest_addoption(parser: pytest.Parser, pluginmanager: pytest.PytestPluginManager) -> None:
    """With `-p no:xdist`, the `-n` and `--dist` that `addopts` gives xdist are taken and ignored,
    so the suite still runs, in this one process."""
    if not pluginmanager.has_plugin("xdist"):
        group = parser.getgroup("xdist", "without pytest-xdist (-p no:xdist): ignored")
        group._addoption("-n", "--numprocesses", dest="numprocesses", help="ignored without xdist")
        group.addoption("--dist", dest="dist", help="ignored without xdist")


def pytest_report_header(config: pytest.Config) -> str:
    return f"hypothesis profile: {PROFILE} ({settings.default.max_examples} examples a property)"


@pytest.fixture(scope="session", autouse=True)
def private_user_directories(tmp_path_factory: pytest.TempPathFactory):
    """Each worker's caches and shell state in folders of its own, never the user's: the commands
    the tests run (in process or as processes) write there."""
    with pytest.MonkeyPatch.context() as patch:
        for variable in ("XDG_CACHE_HOME", "XDG_STATE_HOME"):
            patch.setenv(variable, str(tmp_path_factory.mktemp(variable.lower())))
        yield


@pytest.fixture
def scenarios():
    """The folder of example stories shipped with the project."""
    return SCENARIOS
