"""Truth at a point (Definition 2), clause by clause, on small models built by hand."""

from __future__ import annotations

from collections.abc import Iterable

import pytest

from tests.support.example_2 import CUBE, IN_BOX_1, IN_BOX_2, W_L, W_R, example_2
from tomcli.logic.formulas import (
    And,
    Believes,
    GroundAtom,
    Iff,
    Implies,
    Not,
    Or,
    Sees,
    Var,
    believes_chain,
    in_atom,
)
from tomcli.logic.models import EpistemicModel, EpistemicState
from tomcli.logic.semantics import OpenFormulaError, holds


def test_example_2_a_believes_the_cube_is_in_box_1_though_it_is_in_box_2():
    s4 = example_2()
    assert s4.holds(IN_BOX_2) and not s4.holds(IN_BOX_1)
    assert s4.holds(Believes("A", IN_BOX_1))
    assert not s4.holds(Believes("A", IN_BOX_2))
    assert s4.holds(Believes("B", IN_BOX_2)) and not s4.holds(Believes("B", IN_BOX_1))


def test_example_2_higher_order_beliefs_follow_chains_of_edges():
    s4 = example_2()
    assert s4.holds(Believes("B", Believes("A", IN_BOX_1)))  # B knows A's false belief
    assert s4.holds(Believes("A", Believes("B", IN_BOX_1)))  # A thinks B shares it
    assert s4.holds(believes_chain(["A", "B", "A", "B"], IN_BOX_1))
    assert not s4.holds(believes_chain(["B", "A"], IN_BOX_2))


def test_truth_at_another_world_than_the_actual_one():
    s4 = example_2()
    assert s4.holds(IN_BOX_1, world=W_R)
    assert s4.holds(Believes("B", IN_BOX_1), world=W_R)


def test_an_atom_holds_iff_it_labels_the_world():
    s4 = example_2()
    assert holds(s4.model, W_L, IN_BOX_2) and not holds(s4.model, W_R, IN_BOX_2)
    assert not holds(s4.model, W_L, in_atom("blue ball", "box 2"))


def test_observability_atoms_are_atoms_and_i_sees_i_always_holds():
    state = EpistemicState.single_world(["A", "B", "C"], [Sees("A", "B")])
    assert state.holds(Sees("A", "B"))
    assert not state.holds(Sees("B", "A")) and not state.holds(Sees("A", "C"))
    assert all(state.holds(Sees(i, i)) for i in "ABC")
    assert state.holds(Sees("D", "D"))  # even for an agent the model never heard of


ONE_WORLD_EACH = [frozenset(), frozenset({IN_BOX_1}), frozenset({IN_BOX_2}), frozenset({IN_BOX_1, IN_BOX_2})]


@pytest.mark.parametrize("label", ONE_WORLD_EACH)
def test_connectives_have_their_truth_tables(label):
    state = EpistemicState.single_world([], label)
    p, q = IN_BOX_1 in label, IN_BOX_2 in label
    assert state.holds(Not(IN_BOX_1)) is (not p)
    assert state.holds(And(IN_BOX_1, IN_BOX_2)) is (p and q)
    assert state.holds(Or(IN_BOX_1, IN_BOX_2)) is (p or q)
    assert state.holds(Implies(IN_BOX_1, IN_BOX_2)) is ((not p) or q)
    assert state.holds(Iff(IN_BOX_1, IN_BOX_2)) is (p == q)


def test_belief_is_truth_in_every_accessible_world():
    model = EpistemicModel(
        worlds=(0, 1, 2),
        relations={"A": frozenset({(0, 1), (0, 2)}), "B": frozenset({(0, 1)})},
        labels={0: frozenset(), 1: frozenset({IN_BOX_1}), 2: frozenset({IN_BOX_1, IN_BOX_2})},
    )
    assert holds(model, 0, Believes("A", IN_BOX_1))
    assert not holds(model, 0, Believes("A", IN_BOX_2))  # false in world 1
    assert not holds(model, 0, Believes("A", Not(IN_BOX_2)))  # false in world 2: A is undecided
    assert holds(model, 0, Believes("B", Not(IN_BOX_2)))


def test_belief_with_no_accessible_world_is_vacuously_true():
    model = EpistemicModel(worlds=(0,), relations={"A": frozenset()}, labels={0: frozenset()})
    assert holds(model, 0, Believes("A", And(IN_BOX_1, Not(IN_BOX_1))))


@pytest.mark.parametrize(
    "formula",
    [
        in_atom(CUBE, Var("x")),
        Sees(Var("x"), "A"),
        Sees("A", Var("y")),
        Believes(Var("x"), IN_BOX_1),
        Believes("A", Not(in_atom(Var("x"), "box 1"))),
        And(IN_BOX_2, Sees("A", Var("x"))),
    ],
)
def test_a_free_variable_is_refused_not_evaluated(formula):
    with pytest.raises(OpenFormulaError):
        example_2().holds(formula)


def test_reflexive_observability_with_a_variable_is_still_open():
    with pytest.raises(OpenFormulaError):
        example_2().holds(Sees(Var("x"), Var("x")))


class Clock:
    """A frame whose points are hours: A's next hour is the only one it considers."""

    def value(self, point: int, atom: GroundAtom) -> bool:
        return atom == in_atom("sun", "sky") and 6 <= point % 24 < 18

    def successors(self, point: int, agent: str) -> Iterable[int]:
        return (point + 1,) if agent == "A" else ()


def test_any_frame_can_be_evaluated_not_only_epistemic_models():
    sun = in_atom("sun", "sky")
    assert holds(Clock(), 12, sun) and not holds(Clock(), 20, sun)
    assert holds(Clock(), 16, Believes("A", sun)) and not holds(Clock(), 17, Believes("A", sun))
    assert holds(Clock(), 0, believes_chain(["A"] * 6, sun))
