"""The view engine: exact and fast wherever the actual world fixes an action's observers, and
refusing, without a change, what it cannot take."""

from __future__ import annotations

import pytest

from tomcli.logic.actions import Action, Assignment, PresenceChange, WatchAction
from tomcli.logic.engines import UnsupportedAction
from tomcli.logic.engines.explicit import ExplicitEngine
from tomcli.logic.engines.view import FastPathError, ViewEngine
from tomcli.logic.formulas import Believes, Not, Sees, in_atom

IN_1, IN_2 = in_atom("cube", "box 1"), in_atom("cube", "box 2")
SEEING = [Sees("A", "B"), Sees("B", "A")]
SALLY_ANNE = [
    Action("A", frozenset({Assignment(IN_1, True)})),
    PresenceChange("A", frozenset({"B"})),
    Action("B", frozenset({Assignment(IN_1, False), Assignment(IN_2, True)})),
]
CHAINS = [
    IN_2,
    Believes("A", IN_1),
    Believes("B", IN_2),
    Believes("B", Believes("A", IN_1)),
    Not(Believes("A", IN_2)),
]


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
