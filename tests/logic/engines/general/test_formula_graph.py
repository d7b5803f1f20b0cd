"""The formula graph of regression: its folding keeps meaning, and its bitsets agree with `holds`."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tomcli.logic.engines.general.formula_graph import FALSE, TRUE, Nodes, WorldSets, at_only_world
from tomcli.logic.formulas import And, Atom, Believes, Iff, Implies, Not, Or, Sees
from tomcli.logic.plausibility import PlausibilityModel
from tomcli.logic.semantics import holds

AGENTS = ("a", "b")
P, Q = Atom("P", ("x",)), Atom("Q", ("x",))


@st.composite
def models(draw) -> PlausibilityModel:
    """Up to five worlds; per agent and world a non-empty ranking, some rows shared between worlds."""
    size = draw(st.integers(1, 5))
    labels = [frozenset(atom for atom in (P, Q) if draw(st.booleans())) for _ in range(size)]
    rankings = {}
    for agent in AGENTS:
        rows = [
            draw(st.dictionaries(st.integers(0, size - 1), st.integers(0, 2), min_size=1))
            for _ in range(draw(st.integers(1, size)))
        ]
        rankings[agent] = [rows[draw(st.integers(0, len(rows) - 1))] for _ in range(size)]
    return PlausibilityModel(labels, rankings)


formulas = st.recursive(
    st.sampled_from([P, Q, Sees("a", "b"), Sees("a", "a")]),
    lambda inner: st.one_of(
        inner.map(Not),
        st.tuples(st.sampled_from([And, Or, Implies, Iff]), inner, inner).map(lambda t: t[0](t[1], t[2])),
        st.tuples(st.sampled_from(AGENTS), inner).map(lambda t: Believes(*t)),
    ),
    max_leaves=8,
)


@settings(max_examples=examples(3))
@given(models(), formulas)
def test_a_formula_holds_at_the_worlds_its_bitset_names(model, formula):
    nodes = Nodes()
    worlds = WorldSets(model)
    node = nodes.of(formula)
    for world in range(len(model)):
        assert worlds.holds(nodes, node, world) == holds(model, world, formula), (formula, world)


@settings(max_examples=examples(2))
@given(models(), formulas, formulas, st.sampled_from(AGENTS))
def test_conditional_belief_is_the_models(model, condition, formula, agent):
    nodes = Nodes()
    worlds = WorldSets(model)
    node = nodes.belief(agent, nodes.of(condition), nodes.of(formula))
    for world in range(len(model)):
        assert worlds.holds(nodes, node, world) == model.believes_given(world, agent, condition, formula)


@settings(max_examples=examples(2))
@given(formulas, st.frozensets(st.sampled_from([P, Q, Sees("a", "b")])))
def test_at_a_world_every_agent_takes_to_be_the_only_one_beliefs_are_truths(formula, label):
    model = PlausibilityModel([label], {agent: [{0: 0}] for agent in AGENTS})
    nodes = Nodes()
    assert at_only_world(nodes, label, nodes.of(formula)) == holds(model, 0, formula)


def test_folding():
    nodes = Nodes()
    p, q = nodes.of(P), nodes.of(Q)
    assert nodes.belief("a", TRUE, FALSE) == FALSE  # a ranking is never empty
    assert nodes.belief("a", FALSE, p) == TRUE  # no condition-world: vacuous
    assert nodes.belief("a", nodes.conj((p, q)), p) == TRUE
    assert nodes.belief("a", nodes.conj((p, q)), nodes.neg(p)) == nodes.belief("a", nodes.conj((p, q)), FALSE)
    assert nodes.conj((p, nodes.neg(p))) == FALSE
    assert nodes.neg(nodes.neg(p)) == p
    assert nodes.choice(p, q, q) == q
    assert nodes.choice(p, TRUE, FALSE) == p
    assert nodes.possible("a", TRUE) == TRUE
    assert nodes.of(Sees("a", "a")) == TRUE
    assert nodes.of(And(P, Q)) == nodes.of(And(Q, P))  # one node, however it is written


def test_forgetting_the_nodes_made_since_builds_them_anew():
    nodes = Nodes(bound=10)
    p = nodes.of(P)
    kept = len(nodes)
    nodes.of(Believes("a", Believes("b", Q)))
    nodes.forget_from(kept)
    assert len(nodes) == kept and nodes.of(P) == p
    assert nodes.of(Believes("a", Q)) == kept + 1  # Q, then the belief: numbered anew
