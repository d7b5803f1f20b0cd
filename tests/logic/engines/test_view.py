"""The view engine: exact and fast wherever the actual world fixes an action's observers, and
refusing, without a change, what it cannot take."""

from __future__ import annotations

import pytest

from tests.support.engine_stories import CHAINS, SALLY_ANNE, SEEING
from tomcli.logic.actions import Action, Assignment, WatchAction
from tomcli.logic.engines import UnsupportedAction
from tomcli.logic.engines.explicit import ExplicitEngine
from tomcli.logic.engines.view import FastPathError, ViewEngine
from tomcli.logic.formulas import Sees


def told(engine):
    for spec in SALLY_ANNE:
        engine.apply(spec)
    return engine


def test_it_answers_as_the_explicit_models_do():
    view, explicit = told(ViewEngine(["A", "B"], SEEING)), told(ExplicitEngine(["A", "B"], SEEING))
    assert [view.holds(f) for f in CHAINS] == [explicit.holds(f) for f in CHAINS]
    assert view.constants_at("In", 1) == explicit.constants_at("In", 1)


def test_its_explicit_state_is_the_model_definition_3_builds():
    state = told(ViewEngine(["A", "B"], SEEING)).explicit_state()
    assert all(state.holds(f) for f in CHAINS)


def test_watching_is_refused_as_beyond_the_fast_path_and_nothing_changes():
    engine = told(ViewEngine(["A", "B"], SEEING))
    with pytest.raises(FastPathError) as refused:
        engine.apply(WatchAction(Action("A", frozenset({Assignment(Sees("A", "B"), True)})), secret=True))
    assert isinstance(refused.value, UnsupportedAction)
    assert [engine.holds(f) for f in CHAINS] == [True] * 5
