"""Exact classical costs over valuations: a formula's objective content, and the costs themselves."""

from __future__ import annotations

import heapq

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tomcli.logic.models import EpistemicModel
from tomcli.planning.mastar import All, Any_, B, C, Lit, Neg, atom, holds
from tomcli.planning.valuations import Distances, Rule, objective, rule

FLUENTS = ("p", "q", "r", "s")
AGENTS = ("a", "b")


def bit(fluent: str) -> int:
    return 1 << FLUENTS.index(fluent)


literals = st.builds(Lit, st.sampled_from(FLUENTS), st.booleans())
formulas = st.recursive(
    literals,
    lambda inner: st.one_of(
        st.builds(Neg, inner),
        st.builds(lambda parts: All(tuple(parts)), st.lists(inner, max_size=3)),
        st.builds(lambda parts: Any_(tuple(parts)), st.lists(inner, min_size=1, max_size=3)),
        st.builds(B, st.sampled_from(AGENTS), inner),
        st.builds(lambda operand: C(AGENTS, operand), inner),
    ),
    max_leaves=6,
)


@st.composite
def reflexive_models(draw: st.DrawFn) -> EpistemicModel:
    """Three worlds with random labels; each agent considers its own world and any others."""
    worlds = (0, 1, 2)
    labels = {w: frozenset(atom(f) for f in draw(st.sets(st.sampled_from(FLUENTS)))) for w in worlds}
    index = {
        (agent, w): sorted({w} | draw(st.sets(st.sampled_from(worlds)))) for agent in AGENTS for w in worlds
    }
    return EpistemicModel.indexed(worlds, AGENTS, labels, index)


def valuation(model: EpistemicModel, world: int) -> int:
    return sum(bit(a.predicate) for a in model.labels[world])


@settings(max_examples=examples(0.3), deadline=None)
@given(formulas, reflexive_models())
def test_where_a_formula_holds_its_objective_content_holds(formula, model):
    test = objective(formula, bit, truthful=True)
    for world in model.worlds:
        if holds(model, world, formula):
            assert test is None or test(valuation(model, world))


def test_belief_is_read_as_truth_only_where_relations_are_reflexive():
    believed = B("a", Lit("p"))
    assert objective(believed, bit, truthful=True)(0) is False  # type: ignore[misc]
    assert objective(believed, bit, truthful=False) is None
    # A negated belief says nothing about the world: it is dropped, not negated.
    assert objective(Neg(believed), bit, truthful=True) is None
    assert objective(Neg(Lit("p")), bit, truthful=True)(bit("p")) is False  # type: ignore[misc]


rules = st.lists(
    st.builds(
        lambda pre, post, cost: rule(pre, post[0], post[1], cost, bit, truthful=True),
        st.builds(lambda parts: All(tuple(parts)), st.lists(literals, max_size=2)),
        st.tuples(st.integers(0, 15), st.integers(0, 15)),
        st.integers(0, 3),
    ),
    max_size=6,
)


def dijkstra(found: list[Rule], goal: int, start: int) -> int | None:
    """The cheapest plan from `start` to a valuation with every bit of `goal`, forwards."""
    best = {start: 0}
    queue = [(0, start)]
    while queue:
        cost, here = heapq.heappop(queue)
        if here & goal == goal:
            return cost
        if cost > best[here]:
            continue
        for r in found:
            if here & r.positive == r.positive and not here & r.negative:
                there = (here & ~r.deletes) | r.adds
                if cost + r.cost < best.get(there, cost + r.cost + 1):
                    best[there] = cost + r.cost
                    heapq.heappush(queue, (cost + r.cost, there))
    return None


@settings(max_examples=examples(1.0), deadline=None)
@given(rules, st.integers(1, 15), st.permutations(range(16)), st.booleans())
def test_the_costs_are_the_cheapest_plans_in_whatever_order_they_are_asked(found, goal, order, guided):
    # A heuristic of half the true cost is admissible but need not be consistent: A* reopens.
    half = (
        (lambda v: None if (c := dijkstra(found, goal, v)) is None else c // 2) if guided else (lambda v: 0)
    )
    distances = Distances(found, lambda v: v & goal == goal, half)
    for start in order:
        assert distances(start) == dijkstra(found, goal, start)


def test_past_its_limit_a_search_answers_a_lower_bound():
    count_up = [Rule(b, 15 & ~b, None, b + 1, b, 1) for b in range(15)]  # 0, 1, … 15, one a step
    capped = Distances(count_up, lambda v: v == 15, limit=4, settled=0)
    assert 0 < capped(0) < 15 and 0 not in capped.known
    for settled in (0, 100):  # by A*, and settled whole
        assert Distances(count_up, lambda v: v == 15, settled=settled)(0) == 15
        assert Distances(count_up, lambda v: v == 16, settled=settled)(0) is None
