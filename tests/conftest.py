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

import gc
import os
from pathlib import Path

import pytest
from hypothesis import settings

from tests.support.examples import PROFILE
from tests.support.storytelling import SCENARIOS

EXAMPLES = 25  # per property test under `ci` and `dev`: the suite stays within a minute on 2 cores

settings.register_profile("ci", max_examples=EXAMPLES, deadline=None, derandomize=True, database=None)
settings.register_profile("dev", max_examples=EXAMPLES, deadline=None)
settings.register_profile("thorough", max_examples=10 * EXAMPLES, deadline=None)
settings.load_profile(PROFILE)


# The suite's heap is large (the test items, and the caches of parsed lines and built models: up to
# 800,000 objects a worker), so a full collection costs 0.1-0.2 s, and by default one came about every
# twenty gen-1 collections: 8 s of each worker's minute.  A full collection every hundred, and the
# collected test items kept out of them (`gc.freeze`), halve that.  Measured on 2 cores, runs
# alternating, `/usr/bin/time`: 122-126 s of user CPU before, 99-110 s after; at a busier hour
# 149-153 s before, 131-132 s after (wall time 85-87 s against 76-77 s).
FULL_COLLECTION_EVERY = 100


def pytest_configure(config: pytest.Config) -> None:
    young, middle, _old = gc.get_threshold()
    gc.set_threshold(young, middle, FULL_COLLECTION_EVERY)


def pytest_collection_finish(session: pytest.Session) -> None:
    gc.freeze()  # what collecting made lives as long as the run


def pytest_addoption(parser: pytest.Parser, pluginmanager: pytest.PytestPluginManager) -> None:
    """With `-p no:xdist`, the `-n` and `--dist` that `addopts` gives xdist are taken and ignored,
    so the suite still runs, in this one process."""
    if not pluginmanager.has_plugin("xdist"):
        group = parser.getgroup("xdist", "without pytest-xdist (-p no:xdist): ignored")
        group._addoption("-n", "--numprocesses", dest="numprocesses", help="ignored without xdist")
        group.addoption("--dist", dest="dist", help="ignored without xdist")


def pytest_report_header(config: pytest.Config) -> str:
    return f"hypothesis profile: {PROFILE} ({settings.default.max_examples} examples a property)"


def run_folder(factory: pytest.TempPathFactory) -> Path:
    """A folder of this run's own that all its workers share (xdist gives each one inside it)."""
    base = factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def kept_folder(request: pytest.FixtureRequest, factory: pytest.TempPathFactory, name: str) -> Path:
    """A folder of the suite's own kept from run to run in pytest's cache folder (which all the
    workers share), or this run's own without it (`-p no:cacheprovider`); only we may use it."""
    cache = getattr(request.config, "cache", None)
    folder = cache.mkdir(name) if cache else run_folder(factory) / name
    folder.mkdir(mode=0o700, exist_ok=True)
    folder.chmod(0o700)
    return folder


@pytest.fixture(scope="session", autouse=True)
def bytecode_kept_for_the_processes_tests_start(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
):
    """The interpreters the tests start (`tom`, `python -m tomcli`, the docs' commands) keep the
    bytecode they compile in a folder of the suite's own, even where `PYTHONDONTWRITEBYTECODE` is
    set (as on many CI machines and containers): else each of them compiles tomcli from source
    again, 0.1 s more a process.  Python checks each file's source time and size before it uses
    its bytecode.  The tree gets no bytecode, and the test process itself is left as it was
    started."""
    with pytest.MonkeyPatch.context() as patch:
        patch.delenv("PYTHONDONTWRITEBYTECODE", raising=False)
        patch.setenv("PYTHONPYCACHEPREFIX", str(kept_folder(request, tmp_path_factory, "bytecode")))
        yield


@pytest.fixture(scope="session", autouse=True)
def private_user_directories(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory):
    """The caches and shell state in folders of the suite's own, never the user's: the commands the
    tests run (in process or as processes) write there.  The state is each worker's; the cache
    (Lark's built parsers) is kept from run to run (`kept_folder`), so that a grammar is built
    once, not once a run and worker (1 s each); Lark checks a file's hash before it loads it,
    and the file is named after the grammar's hash, so a changed grammar is built again."""
    cache = kept_folder(request, tmp_path_factory, "xdg_cache_home")
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("XDG_CACHE_HOME", str(cache))
        patch.setenv("XDG_STATE_HOME", str(tmp_path_factory.mktemp("xdg_state_home")))
        yield


@pytest.fixture
def scenarios():
    """The folder of example stories shipped with the project."""
    return SCENARIOS
