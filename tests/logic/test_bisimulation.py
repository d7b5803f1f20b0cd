"""Bisimulation contraction: same formulas, fewest worlds, checked against a literal oracle."""

from __future__ import annotations

from contextlib import suppress
from itertools import product

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tomcli.errors import TomError
from tomcli.logic.bisimulation import (
    coarsest_partition,
    contract,
    plausibility_fingerprint,
    state_fingerprint,
)
from tomcli.logic.engines import preferring
from tomcli.logic.formulas import And, Believes, Formula, Not, Sees, in_atom
from tomcli.logic.models import EpistemicModel, EpistemicState
from tomcli.logic.plausibility import PlausibilityModel
from tomcli.logic.semantics import holds
from tomcli.story.session import Session

AGENTS = ["A", "B", "C"]
OBJECTS = ["red cube", "blue ball"]
BOXES = ["box 1", "box 2"]
SENTENCES = (
    [f"{a} enters the room." for a in AGENTS]
    + [f"{a} leaves the room." for a in AGENTS]
    + [f"{a} puts the {o} into {b}." for a, o, b in product(AGENTS, OBJECTS, BOXES)]
    + [f"{a} moves the {o} to {b}." for a, o, b in product(AGENTS, OBJECTS, BOXES)]
    + [f"{a} takes the {o} out of {b}." for a, o, b in product(AGENTS, OBJECTS, BOXES)]
)


def greatest_bisimulation(model: EpistemicModel) -> set[tuple[int, int]]:
    """The definition, literally: drop pairs violating atoms, forth or back until none do."""
    pairs = {(w, v) for w in model.worlds for v in model.worlds if model.labels[w] == model.labels[v]}
    changed = True
    while changed:
        changed = False
        for w, v in sorted(pairs):
            for agent in model.agents:
                forth = all(
                    any((w2, v2) in pairs for v2 in model.successors(v, agent))
                    for w2 in model.successors(w, agent)
                )
                back = all(
                    any((w2, v2) in pairs for w2 in model.successors(w, agent))
                    for v2 in model.successors(v, agent)
                )
                if not (forth and back):
                    pairs.discard((w, v))
                    changed = True
                    break
    return pairs


def told(lines: list[str]) -> EpistemicState:
    """The explicit state after the lines the story accepts (refused lines change nothing)."""
    session = Session("<random>", preferring("explicit"))
    session.feed("A, B and C are in the room.")
    session.feed("The red cube is in box 1.")
    for line in lines:
        with suppress(TomError):
            session.feed(line)
    return session.story.engine.state


stories = st.lists(st.sampled_from(SENTENCES), min_size=1, max_size=14)
atoms = st.sampled_from(
    [in_atom(o, b) for o, b in product(OBJECTS, BOXES)] + [Sees(i, j) for i, j in product(AGENTS, AGENTS)]
)
formulas: st.SearchStrategy[Formula] = st.recursive(
    atoms,
    lambda inner: st.one_of(
        inner.map(Not),
        st.tuples(inner, inner).map(lambda pair: And(*pair)),
        st.tuples(st.sampled_from(AGENTS), inner).map(lambda pair: Believes(*pair)),
    ),
    max_leaves=8,
)


def model(worlds: int, labels: dict[int, set], edges: dict[str, set[tuple[int, int]]]) -> EpistemicState:
    return EpistemicState(
        EpistemicModel(
            tuple(range(worlds)),
            {a: frozenset(e) for a, e in edges.items()},
            {w: frozenset(labels.get(w, ())) for w in range(worlds)},
        ),
        0,
    )


def test_two_worlds_alike_in_every_way_become_one():
    p, q = in_atom("cube", "box 1"), in_atom("cube", "box 2")
    edges = {"A": {(0, 1), (0, 2), (1, 1), (2, 2)}, "B": {(0, 0), (1, 2), (2, 1)}}
    state = model(3, {0: {p}, 1: {q}, 2: {q}}, edges)
    contraction = contract(state)
    assert (contraction.original_size, contraction.size) == (3, 2)
    assert contraction.block_of[1] == contraction.block_of[2] != contraction.block_of[0]
    merged = contraction.state.model
    assert merged.relations["A"] == {(0, 1), (1, 1)}
    assert merged.relations["B"] == {(0, 0), (1, 1)}


def test_same_atoms_but_different_beliefs_stay_apart():
    p, q = in_atom("cube", "box 1"), in_atom("cube", "box 2")
    # Worlds 1 and 2 carry the same atoms, but from 2 agent A considers a q-world possible.
    state = model(4, {1: {p}, 2: {p}, 3: {q}}, {"A": {(0, 1), (0, 2), (1, 1), (2, 3), (3, 3)}})
    contraction = contract(state)
    assert contraction.size == 4
    assert len(set(contraction.block_of.values())) == 4


def test_an_unseen_move_that_changes_nothing_leaves_one_world():
    # C misses B taking the cube out of box 1 and putting it back: C's world and the
    # actual one differ in nothing anyone can tell, so Definition 3's two worlds merge.
    state = told(["C leaves the room.", "B moves the red cube to box 1."])
    contraction = contract(state)
    assert (contraction.original_size, contraction.size) == (2, 1)
    assert contraction.state.model.labels[0] == {in_atom("red cube", "box 1"), Sees("A", "B"), Sees("B", "A")}
    assert all(contraction.state.model.relations[a] == {(0, 0)} for a in AGENTS)


def test_the_actual_world_is_world_zero_of_the_contraction():
    p = in_atom("cube", "box 1")
    state = EpistemicState(model(3, {2: {p}}, {"A": {(0, 0), (1, 1), (2, 0), (2, 1)}}).model, 2)
    contraction = contract(state)
    assert contraction.state.actual == 0
    assert contraction.state.model.labels[0] == {p}
    assert contraction.size == 2


@given(stories, st.lists(formulas, min_size=1, max_size=6))
def test_every_world_satisfies_what_its_block_satisfies(lines, checks):
    state = told(lines)
    contraction = contract(state)
    for world in state.model.worlds:
        for formula in checks:
            assert holds(state.model, world, formula) == holds(
                contraction.state.model, contraction.block_of[world], formula
            )


@given(stories)
def test_blocks_are_exactly_the_greatest_bisimulation(lines):
    state = told(lines)
    block = coarsest_partition(state.model)
    bisimilar = greatest_bisimulation(state.model)
    for w, v in product(state.model.worlds, repeat=2):
        assert (block[w] == block[v]) == ((w, v) in bisimilar)


@st.composite
def random_models(draw) -> EpistemicModel:
    """Any Kripke model, not only those stories reach: few labels, so many worlds look alike."""
    size = draw(st.integers(1, 9))
    worlds = st.integers(0, size - 1)
    labels = {
        w: draw(st.sets(st.sampled_from([in_atom("cube", "box 1"), Sees("A", "B")]), max_size=1))
        for w in range(size)
    }
    edges = {a: draw(st.sets(st.tuples(worlds, worlds), max_size=2 * size)) for a in ("A", "B")}
    return model(size, labels, edges).model


@settings(max_examples=examples(2))
@given(random_models())
def test_blocks_are_the_greatest_bisimulation_of_any_model(kripke):
    block = coarsest_partition(kripke)
    bisimilar = greatest_bisimulation(kripke)
    for w, v in product(kripke.worlds, repeat=2):
        assert (block[w] == block[v]) == ((w, v) in bisimilar)


@given(stories)
def test_the_contraction_is_minimal(lines):
    contracted = contract(told(lines)).state.model
    bisimilar = greatest_bisimulation(contracted)
    assert bisimilar == {(w, w) for w in contracted.worlds}
    assert contract(EpistemicState(contracted, 0)).size == len(contracted.worlds)


def union(first: EpistemicModel, second: EpistemicModel) -> tuple[EpistemicModel, int]:
    """The two models side by side, the second's worlds numbered after the first's; that offset."""
    offset = len(first.worlds)
    agents = first.agents | second.agents
    return (
        EpistemicModel(
            tuple(range(offset + len(second.worlds))),
            {
                a: first.relations.get(a, frozenset())
                | {(w + offset, v + offset) for w, v in second.relations.get(a, ())}
                for a in agents
            },
            {**first.labels, **{w + offset: label for w, label in second.labels.items()}},
        ),
        offset,
    )


@settings(max_examples=examples(3))
@given(random_models(), random_models(), st.integers(0, 8), st.integers(0, 8))
def test_fingerprints_are_equal_exactly_for_bisimilar_pointed_models(first, second, at_first, at_second):
    at_first, at_second = at_first % len(first.worlds), at_second % len(second.worlds)
    colours: dict = {}
    one = state_fingerprint(EpistemicState(first, at_first), colours)
    other = state_fingerprint(EpistemicState(second, at_second), colours)
    both, offset = union(first, second)
    assert (one == other) == ((at_first, at_second + offset) in greatest_bisimulation(both))


@given(stories)
def test_a_state_and_its_contraction_have_one_fingerprint(lines):
    state, colours = told(lines), {}
    assert state_fingerprint(state, colours) == state_fingerprint(contract(state).state, colours)


def test_a_plausibility_model_s_ranks_count_in_its_fingerprint():
    p = frozenset({in_atom("cube", "box 1")})
    flat = PlausibilityModel([p, frozenset()], {"A": [{0: 0, 1: 0}, {0: 0, 1: 0}]})
    ranked = PlausibilityModel([p, frozenset()], {"A": [{0: 0, 1: 1}, {0: 0, 1: 1}]})
    colours: dict = {}
    assert plausibility_fingerprint(flat, colours) != plausibility_fingerprint(ranked, colours)
    assert plausibility_fingerprint(flat, colours) == plausibility_fingerprint(
        PlausibilityModel([p, frozenset()], {"A": [{0: 0, 1: 0}, {0: 0, 1: 0}]}), colours
    )
