"""Definition 3 literally, on explicit models: the paper's actions only, a late agent replayed,
the bound on worlds, and contraction that keeps every answer."""

from __future__ import annotations

import pytest

from tomcli.logic.actions import Action, Assignment, PresenceChange, WatchAction
from tomcli.logic.engines import ModelTooLarge, UnsupportedAction
from tomcli.logic.engines.explicit import ContractingEngine, ExplicitEngine
from tomcli.logic.formulas import Believes, Not, Sees, in_atom

IN_1, IN_2 = in_atom("cube", "box 1"), in_atom("cube", "box 2")
SEEING = [Sees("A", "B"), Sees("B", "A")]


def put(actor: str, atom, positive: bool = True) -> Action:
    return Action(actor, frozenset({Assignment(atom, positive)}))


def sally_anne(engine: ExplicitEngine) -> ExplicitEngine:
    for spec in (
        put("A", IN_1),
        PresenceChange("A", frozenset({"B"})),
        put("B", IN_1, False),
        put("B", IN_2),
    ):
        engine.apply(spec)
    return engine


@pytest.mark.parametrize("make", [ExplicitEngine, ContractingEngine])
def test_sally_anne_by_definition_3(make):
    engine = sally_anne(make(["A", "B"], SEEING))
    assert engine.holds(IN_2) and engine.holds(Believes("A", IN_1)) and engine.holds(Believes("B", IN_2))
    assert engine.constants_at("In", 1) == {"box 1", "box 2"}
    assert engine.explicit_state() is engine.state


def test_contraction_gives_the_same_answers_on_fewer_worlds():
    """B puts the cube in box 1 and takes it out again while A is away: nothing A could tell apart."""
    engines = [make(["A", "B"], SEEING) for make in (ExplicitEngine, ContractingEngine)]
    for engine in engines:
        for spec in (PresenceChange("A", frozenset({"B"})), put("B", IN_1), put("B", IN_1, False)):
            engine.apply(spec)
    explicit, contracted = engines
    for formula in (IN_1, Believes("A", Not(IN_1)), Believes("B", Believes("A", Not(IN_1)))):
        assert explicit.holds(formula) == contracted.holds(formula)
    assert len(contracted.state.model.worlds) < len(explicit.state.model.worlds)


def test_an_agent_named_late_is_replayed_from_the_start():
    engine = sally_anne(ExplicitEngine(["A", "B"], SEEING))
    engine.add_agent("C")
    engine.add_agent("C")  # once only
    assert engine.agents == ["A", "B", "C"]
    assert engine.holds(Believes("A", IN_1)) and not engine.holds(Believes("C", IN_2))


def test_watching_needs_the_general_engine_and_changes_nothing():
    engine = ExplicitEngine(["A", "B"], SEEING)
    with pytest.raises(UnsupportedAction):
        engine.apply(WatchAction(put("A", Sees("A", "B")), secret=True))
    assert engine.history == []


def test_an_update_past_the_bound_is_refused_before_it_is_made():
    engine = ExplicitEngine(["A", "B"], SEEING)
    engine.max_worlds = 1
    with pytest.raises(ModelTooLarge, match="more than the 1 allowed"):
        engine.apply(put("A", IN_1))
    assert engine.history == [] and len(engine.state.model.worlds) == 1
