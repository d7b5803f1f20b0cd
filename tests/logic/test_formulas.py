"""The language of Definition 1: construction, printing, belief chains, terms and variables."""

from __future__ import annotations

import dataclasses

import pytest

from tests.support.example_2 import X, Y
from tomcli.logic.formulas import (
    VARIABLE_NAME,
    And,
    Atom,
    Believes,
    Iff,
    Implies,
    Not,
    Or,
    Sees,
    Var,
    believes_chain,
    in_atom,
    is_ground,
    map_terms,
    split_beliefs,
    substitute,
    terms,
    variables,
)

P, Q = in_atom("red cube", "box 1"), in_atom("red cube", "box 2")


def test_atoms_are_values_equal_by_content():
    assert in_atom("red cube", "box 1") == Atom("In", ("red cube", "box 1"))
    assert hash(in_atom("red cube", "box 1")) == hash(Atom("In", ("red cube", "box 1")))
    assert in_atom("red cube", "box 1") != in_atom("box 1", "red cube")
    assert Sees("A", "B") != Sees("B", "A")
    assert Var("x") == X and Var("x") != Var("y")
    assert len({P, Q, in_atom("red cube", "box 1")}) == 2


@pytest.mark.parametrize(
    "value", [Var("x"), P, Sees("A", "B"), Not(P), And(P, Q), Or(P, Q), Implies(P, Q), Iff(P, Q)]
)
def test_formulas_are_frozen(value):
    field = dataclasses.fields(value)[0].name
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(value, field, None)


def test_believes_is_frozen_too():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Believes("A", P).agent = "B"  # type: ignore[misc]


@pytest.mark.parametrize(
    ("formula", "shown"),
    [
        (P, "In(red cube, box 1)"),
        (in_atom("red cube", X), "In(red cube, x)"),
        (Atom("Holds", ("A", "red cube", "box 1")), "Holds(A, red cube, box 1)"),
        (Sees("A", "B"), "A ◁ B"),
        (Not(P), "¬In(red cube, box 1)"),
        (Not(Not(P)), "¬¬In(red cube, box 1)"),
        (Not(And(P, Q)), "¬(In(red cube, box 1) ∧ In(red cube, box 2))"),
        (And(P, Sees("A", "B")), "In(red cube, box 1) ∧ A ◁ B"),
        (Or(P, Q), "In(red cube, box 1) ∨ In(red cube, box 2)"),
        (Implies(P, Q), "In(red cube, box 1) → In(red cube, box 2)"),
        (Iff(P, Q), "In(red cube, box 1) ↔ In(red cube, box 2)"),
        (And(Or(P, Q), Not(P)), "(In(red cube, box 1) ∨ In(red cube, box 2)) ∧ ¬In(red cube, box 1)"),
        (Believes("A", P), "B_A In(red cube, box 1)"),
        (Believes("A", Believes("B", P)), "B_A B_B In(red cube, box 1)"),
        (Believes(X, P), "B_x In(red cube, box 1)"),
        (Believes("A", And(P, Q)), "B_A (In(red cube, box 1) ∧ In(red cube, box 2))"),
        (Not(Believes("A", Not(P))), "¬B_A ¬In(red cube, box 1)"),
    ],
)
def test_str_is_the_papers_notation(formula, shown):
    assert str(formula) == shown


def test_believes_chain_and_split_beliefs_are_inverse():
    formula = believes_chain(["A", "B", "A"], P)
    assert formula == Believes("A", Believes("B", Believes("A", P)))
    assert split_beliefs(formula) == (("A", "B", "A"), P)
    assert believes_chain((), P) is P
    assert split_beliefs(P) == ((), P)


def test_split_beliefs_stops_at_the_first_other_connective():
    inner = Not(Believes("B", P))
    assert split_beliefs(Believes("A", inner)) == (("A",), inner)


def test_belief_chains_thousands_deep_need_no_recursion():
    agents = ["A", "B"] * 5000
    deep = believes_chain(agents, P)
    assert split_beliefs(deep) == (tuple(agents), P)
    assert deep == believes_chain(list(agents), P)
    assert hash(deep) == hash(believes_chain(list(agents), P))
    assert deep != believes_chain(["B", "A"] * 5000, P)
    assert str(deep).startswith("B_A B_B B_A ") and str(deep).endswith(" In(red cube, box 1)")


def test_belief_equality_depends_on_agents_order_and_operand():
    assert Believes("A", Believes("B", P)) != Believes("B", Believes("A", P))
    assert Believes("A", P) != Believes("A", Q)
    assert Believes("A", P) != P
    assert Believes("A", P) == Believes("A", in_atom("red cube", "box 1"))


def test_terms_flag_where_only_an_agent_may_stand():
    formula = And(Believes("A", in_atom("red cube", X)), Not(Sees(Y, "B")))
    assert list(terms(formula)) == [("A", True), ("red cube", False), (X, False), (Y, True), ("B", True)]


def test_variables_in_order_of_first_appearance_each_once():
    formula = And(in_atom(Y, X), Believes(X, Or(in_atom(X, Var("z")), Sees(Y, "A"))))
    assert variables(formula) == (Y, X, Var("z"))
    assert variables(believes_chain(["A", "B"], P)) == ()


def test_is_ground_is_false_exactly_when_a_variable_stands_in_the_atom():
    assert is_ground(P) and is_ground(Sees("A", "B"))
    assert not is_ground(in_atom("red cube", X)) and not is_ground(in_atom(X, "box 1"))
    assert not is_ground(Sees(X, "B")) and not is_ground(Sees("A", X))
    assert is_ground(Atom("Empty", ()))


def test_map_terms_keeps_the_structure_and_changes_every_term():
    formula = believes_chain(
        ["A", "B"], Iff(Implies(in_atom("cube", "box"), Not(Sees("A", "B"))), Or(P, And(P, Q)))
    )
    upper = map_terms(formula, lambda t: t.upper() if isinstance(t, str) else t)
    assert upper == believes_chain(
        ["A", "B"],
        Iff(
            Implies(in_atom("CUBE", "BOX"), Not(Sees("A", "B"))),
            Or(in_atom("RED CUBE", "BOX 1"), And(in_atom("RED CUBE", "BOX 1"), in_atom("RED CUBE", "BOX 2"))),
        ),
    )
    assert map_terms(formula, lambda t: t) == formula


def test_substitute_replaces_only_the_variables_given():
    query = Believes(X, And(in_atom("red cube", Y), Sees(X, "B")))
    assert substitute(query, {X: "A", Y: "box 1"}) == Believes(
        "A", And(in_atom("red cube", "box 1"), Sees("A", "B"))
    )
    assert substitute(query, {X: "A"}) == Believes("A", And(in_atom("red cube", Y), Sees("A", "B")))
    assert substitute(query, {Var("z"): "C"}) == query


def test_in_atom_is_the_in_predicate():
    atom = in_atom("red cube", X)
    assert atom.predicate == "In" and atom.args == ("red cube", X)


@pytest.mark.parametrize("name", ["x", "y", "z", "x2", "z12"])
def test_variable_names(name):
    assert VARIABLE_NAME.match(name)


@pytest.mark.parametrize("name", ["box", "X", "xy", "x 1", "w", "", "A"])
def test_other_words_are_not_variable_names(name):
    assert not VARIABLE_NAME.match(name)
