"""The worlds a belief chain follows (Definition 2), on small models built by hand."""

from __future__ import annotations

from tomcli.logic.formulas import And, Believes, Not, Var, believes_chain, in_atom
from tomcli.logic.models import EpistemicModel
from tomcli.logic.paths import belief_path, follow, leading_chain

X = Var("x")
BOX1, BOX2 = in_atom("cube", "box 1"), in_atom("cube", "box 2")
# Figure 4's shape: w0 -A-> w1 -B-> w3 and w0 -B-> w2 -A-> w3; the cube is in box 1 only in w3.
FIGURE4 = EpistemicModel(
    (0, 1, 2, 3),
    {
        "A": frozenset({(0, 1), (1, 1), (2, 3), (3, 3)}),
        "B": frozenset({(0, 2), (1, 3), (2, 2), (3, 3)}),
    },
    {0: frozenset({BOX2}), 1: frozenset({BOX2}), 2: frozenset({BOX2}), 3: frozenset({BOX1})},
)


def test_each_step_follows_its_agents_edges_from_the_worlds_before():
    path = belief_path(FIGURE4, 0, ["A", "B"])
    assert [step.agent for step in path.steps] == ["A", "B"]
    assert [step.edges for step in path.steps] == [frozenset({(0, 1)}), frozenset({(1, 3)})]
    assert path.ends == {3} and path.worlds == {0, 1, 3}
    assert path.visits(0) == [0] and path.visits(3) == [2] and path.visits(2) == []
    assert path.uses((1, 3)) == [2] and path.uses((0, 2)) == []


def test_no_belief_stays_at_the_actual_world():
    path = belief_path(FIGURE4, 0, [])
    assert path.steps == () and path.ends == {0} and path.worlds == {0}


def test_a_chain_thousands_deep_is_followed_without_recursion():
    path = belief_path(FIGURE4, 0, ["A", "B"] * 3000)
    assert path.ends == {3} and path.visits(3) == list(range(2, 6001))


def test_the_chain_stops_at_the_first_believer_that_is_a_variable():
    inner = Believes(X, BOX1)
    assert leading_chain(believes_chain(["A", "B"], inner)) == (("A", "B"), inner)
    assert leading_chain(And(Believes("A", BOX1), BOX2)) == ((), And(Believes("A", BOX1), BOX2))


def test_the_formula_is_asked_at_each_end_with_its_values():
    where = follow(
        FIGURE4, 0, believes_chain(["A", "B"], in_atom("cube", X)), ["cube", "box 1", "box 2"], "AB"
    )
    assert where.chain == ("A", "B") and where.inner == in_atom("cube", X)
    assert where.found == {3: {("box 1",)}}
    whether = follow(FIGURE4, 0, Believes("B", Not(BOX1)), ["cube", "box 1", "box 2"], "AB")
    assert whether.found == {2: {()}}
    false = follow(FIGURE4, 0, Believes("A", BOX1), ["cube", "box 1", "box 2"], "AB")
    assert false.found == {1: frozenset()}
