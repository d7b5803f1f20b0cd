"""Bisimulation contraction: the smallest epistemic state that satisfies the same formulas.

Two worlds are bisimilar when they carry the same atoms and every agent can step from
each to bisimilar worlds only.  Bisimilar worlds satisfy exactly the same formulas of
Definition 1, so merging them changes no answer while shrinking the model: it is what
the drawings show, and what anything that stores or compares models can use.

The coarsest bisimulation is found by partition refinement: start from "same label",
then split every block by which blocks each agent can reach, until nothing splits.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable, Mapping
from dataclasses import dataclass
from typing import cast

from tomcli.logic.models import EpistemicModel, EpistemicState, World
from tomcli.logic.plausibility import PlausibilityModel


@dataclass(frozen=True)
class Contraction:
    """The contracted state, and which of its worlds each original world became."""

    state: EpistemicState
    block_of: Mapping[World, World]
    original_size: int

    @property
    def size(self) -> int:
        return len(self.state.model.worlds)


def coarsest_partition(model: EpistemicModel) -> dict[World, int]:
    """Each world's block in the coarsest bisimulation, blocks numbered by first world in order.

    Only worlds with a successor that changed block in the last round are looked at again,
    and the worlds that did not change stay put, so large stable blocks cost nothing.
    """
    agents = sorted(model.agents)
    predecessors: dict[World, set[World]] = {w: set() for w in model.worlds}
    for edges in model.relations.values():
        for w, v in edges:
            predecessors[v].add(w)
    block = _numbered({w: model.labels[w] for w in model.worlds}, model.worlds)
    members: dict[int, set[World]] = {}
    for w in model.worlds:
        members.setdefault(block[w], set()).add(w)

    def signature(world: World) -> tuple[frozenset[int], ...]:
        return tuple(frozenset(block[v] for v in model.successors(world, a)) for a in agents)

    dirty = set(model.worlds)  # worlds whose signature may differ from the rest of their block
    while dirty:
        moves: dict[World, int] = {}
        touched: dict[int, list[World]] = {}
        for w in dirty:
            touched.setdefault(block[w], []).append(w)
        for b, worlds in touched.items():
            parts: dict[tuple[frozenset[int], ...], list[World]] = {}
            for w in worlds:
                parts.setdefault(signature(w), []).append(w)
            settled = next((w for w in members[b] if w not in dirty), None)
            # Untouched members all still share one signature: their part keeps the block.
            staying = signature(settled) if settled is not None else max(parts, key=lambda k: len(parts[k]))
            for key, part in parts.items():
                if key != staying:
                    new_block = len(members)  # blocks are never removed, so this number is free
                    members[b].difference_update(part)
                    members[new_block] = set(part)
                    moves.update(dict.fromkeys(part, new_block))
        block.update(moves)
        dirty = {p for v in moves for p in predecessors[v]}
    return _numbered(block, model.worlds)


def contract(state: EpistemicState) -> Contraction:
    """Merge bisimilar worlds; the actual world's block is world 0 of the result."""
    model = state.model
    block = coarsest_partition(model)
    order = sorted(model.worlds, key=lambda w: (w != state.actual, w))
    renumber = _numbered({w: block[w] for w in order}, order)
    contracted = EpistemicModel(
        worlds=tuple(sorted(set(renumber.values()))),
        relations={
            agent: frozenset((renumber[w], renumber[v]) for w, v in edges)
            for agent, edges in model.relations.items()
        },
        labels={renumber[w]: model.labels[w] for w in order},
    )
    return Contraction(EpistemicState(contracted, renumber[state.actual]), renumber, len(model.worlds))


def _numbered(key: Mapping[World, Hashable], order: Iterable[World]) -> dict[World, int]:
    """Number the distinct keys 0, 1, … in the order their first world appears."""
    number: dict[Hashable, int] = {}
    return {w: number.setdefault(key[w], len(number)) for w in order}


# ---------------------------------------------------------------------- fingerprints

Colours = dict[Hashable, int]  # interned colours, shared by every state that is to be compared
Graded = Callable[[World], tuple[Iterable[tuple[World, int]], ...]]  # per agent: (world, grade)


def fingerprint(
    actual: World, label: Callable[[World], Hashable], successors: Graded, colours: Colours
) -> Hashable:
    """The key of `refined`, for a graded model: what a search compares."""
    return refined(actual, label, successors, colours, graded=True)[0]


def refined(
    actual: World,
    label: Callable[[World], Hashable],
    successors: Callable[[World], tuple[Iterable, ...]],
    colours: Colours,
    graded: bool,
) -> tuple[Hashable, dict[World, int]]:
    """A key two pointed models share exactly when they are bisimilar (a search merges such nodes),
    and each reachable world's class (its colour).

    Colour refinement of the worlds reachable from `actual`, with colours interned in `colours`
    (shared by every model compared): a world's colour after r rounds is its label and, per agent,
    the set of colours it reaches, so it depends only on the world's r-bisimulation type, and so
    does the number of colours of each round.  Once a round splits nothing, the colours are the
    bisimulation classes, and the key (that round, the actual world's colour, and each class's
    colour with the colours it reaches) describes the contraction up to isomorphism: equal keys,
    bisimilar models, and back.  `successors` gives, per agent, the worlds a world reaches, or
    (`graded`) pairs (world, grade): a plausibility model's ranks, which then count, as a
    bisimulation of plausibility models needs.
    """
    order, seen = [actual], {actual}
    steps: dict[World, tuple[tuple, ...]] = {}
    for world in order:  # grows as it is read: the worlds reachable from the actual one
        steps[world] = step = tuple(tuple(s) for s in successors(world))
        for edges in step:
            for reached_world in edges:
                v = reached_world[0] if graded else reached_world
                if v not in seen:
                    seen.add(v)
                    order.append(v)
    colour = {w: colours.setdefault(("label", label(w)), len(colours)) for w in order}
    blocks, rounds = len(set(colour.values())), 0
    while True:
        # An agent's worlds are often the same tuple from many worlds (an S5 class): one set each.
        reached: dict[tuple, frozenset] = {}
        get = colour.__getitem__
        signatures = {}
        for w in order:
            sets = []
            for edges in steps[w]:
                found = reached.get(edges)
                if found is None:
                    found = reached[edges] = (
                        frozenset((get(v), g) for v, g in edges) if graded else frozenset(map(get, edges))
                    )
                sets.append(found)
            signatures[w] = (colour[w], tuple(sets))
        refined_colour = {w: colours.setdefault(signatures[w], len(colours)) for w in order}
        now = len(set(refined_colour.values()))
        if now == blocks:
            return (rounds, colour[actual], frozenset(signatures.values())), colour
        colour, blocks, rounds = refined_colour, now, rounds + 1


def state_fingerprint(state: EpistemicState, colours: Colours) -> Hashable:
    """`fingerprint` of a Kripke state (Definition 2)."""
    return _kripke(state, colours)[0]


def _kripke(state: EpistemicState, colours: Colours) -> tuple[Hashable, dict[World, int]]:
    model = state.model
    agents = sorted(model.agents)

    def successors(world: World) -> tuple[Iterable[World], ...]:
        return tuple(model.successors(world, agent) for agent in agents)

    return refined(state.actual, lambda w: model.labels[w], successors, colours, graded=False)


def plausibility_fingerprint(model: PlausibilityModel, colours: Colours) -> Hashable:
    """`fingerprint` of a plausibility model at its world 0, each agent's ranks as grades."""
    agents = sorted(model.rankings)

    def successors(world: World) -> tuple[Iterable[tuple[World, int]], ...]:
        return tuple(model.rankings[agent][world].items() for agent in agents)

    return fingerprint(0, lambda w: model.labels[w], successors, colours)


def fingerprinted(state: EpistemicState, colours: Colours) -> tuple[Hashable, EpistemicState]:
    """`state_fingerprint` and, from the same refinement, the contraction of the state generated by
    its actual world (which is world 0): one world a class, reaching the classes the key says."""
    model = state.model
    key, colour = _kripke(state, colours)
    _rounds, actual, classes = cast(tuple[int, int, frozenset], key)
    number = {actual: 0}
    for world in sorted(colour):
        number.setdefault(colour[world], len(number))
    labels = {number[colour[w]]: model.labels[w] for w in colour}
    agents = sorted(model.agents)
    index: dict[tuple[str, World], list[World]] = {}
    for own, reached in classes:
        for agent, others in zip(agents, reached, strict=True):
            index[agent, number[own]] = [number[other] for other in others]
    contracted = EpistemicModel.indexed(tuple(range(len(number))), agents, labels, index)
    return key, EpistemicState(contracted, 0)
