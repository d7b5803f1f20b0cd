"""Plausibility models (Baltag & Smets 2008): belief as the most plausible worlds.

A standard KD45 model gives each agent, at each world, a *set* of possible worlds; an
agent told something that contradicts all of them would believe everything.  Here each
agent has, at each world, a *ranking* of the worlds it cannot rule out (rank 0 = most
plausible).  Then

- belief `B_a φ` is truth in the agent's rank-0 worlds (so, when nothing was ever told,
  the ranking has only rank 0 and belief is exactly the paper's Definition 2);
- conditional belief `B_a^ψ φ` is truth in the most plausible ψ-worlds of the ranking;
- belief change by soft information ψ is an *upgrade* of the ranking: the radical
  upgrade ⇑ψ puts every ψ-world above every ¬ψ-world, the conservative upgrade ↑ψ only
  the best ψ-worlds.  Both keep the old order otherwise, and both leave belief
  consistent: a ranking never becomes empty.

Baltag and Smets use one order per agent over its information cell; a ranking per agent
*and world* is the same thing where cells are uniform, and also covers the paper's
false beliefs (the actual world need not be among an agent's possibilities).
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import Generic, TypeVar

from tomcli.logic.formulas import Formula, GroundAtom
from tomcli.logic.models import Label, World
from tomcli.logic.semantics import holds

Ranking = Mapping[World, int]  # the worlds an agent cannot rule out, with their ranks
T = TypeVar("T")


def normalised(keys: Mapping[World, tuple]) -> dict[World, int]:
    """Dense ranks 0, 1, 2, … from any sortable plausibility keys (smaller = more plausible)."""
    order = {key: rank for rank, key in enumerate(sorted(set(keys.values())))}
    return {world: order[key] for world, key in keys.items()}


def radical_upgrade(ranking: Ranking, test: Callable[[World], bool]) -> dict[World, int]:
    """⇑ψ: every ψ-world becomes more plausible than every ¬ψ-world; order kept within each."""
    return normalised({w: (not test(w), r) for w, r in ranking.items()})


def conservative_upgrade(ranking: Ranking, test: Callable[[World], bool]) -> dict[World, int]:
    """↑ψ: the best ψ-worlds become the most plausible; everything else keeps its order."""
    best = min((r for w, r in ranking.items() if test(w)), default=None)
    if best is None:
        return dict(ranking)
    return normalised({w: (0, 0) if r == best and test(w) else (1, r) for w, r in ranking.items()})


@dataclass
class PlausibilityModel:
    """Worlds with labels, and per agent and world a ranking of the worlds it considers."""

    labels: list[Label]
    rankings: dict[str, list[dict[World, int]]]
    _best: dict[tuple[str, World], tuple[World, ...]] = field(default_factory=dict, repr=False)

    @classmethod
    def single_world(cls, agents: Iterable[str], facts: Iterable[GroundAtom]) -> PlausibilityModel:
        """One world that every agent considers the only possibility (the paper's s0)."""
        return cls([frozenset(facts)], {agent: [{0: 0}] for agent in agents})

    @property
    def agents(self) -> list[str]:
        return list(self.rankings)

    def __len__(self) -> int:
        return len(self.labels)

    # The Frame protocol of `semantics.holds`: belief follows the most plausible worlds.
    def value(self, world: World, atom: GroundAtom) -> bool:
        return atom in self.labels[world]

    def successors(self, world: World, agent: str) -> tuple[World, ...]:
        key = (agent, world)
        best = self._best.get(key)
        if best is None:
            ranking = self.rankings[agent][world]
            top = min(ranking.values())
            best = self._best[key] = tuple(w for w, r in ranking.items() if r == top)
        return best

    def believes_given(self, world: World, agent: str, condition: Formula, formula: Formula) -> bool:
        """Conditional belief `B_a^ψ φ`: φ holds in the most plausible ψ-worlds a considers."""
        ranking = self.rankings[agent][world]
        candidates = [(r, w) for w, r in ranking.items() if holds(self, w, condition)]
        if not candidates:
            return True
        top = min(r for r, _ in candidates)
        return all(holds(self, w, formula) for r, w in candidates if r == top)

    def considers(self, world: World, agent: str) -> frozenset[World]:
        """Every world the agent cannot rule out (its hard information)."""
        return frozenset(self.rankings[agent][world])

    def reachable_part(self, actual: World) -> tuple[PlausibilityModel, World]:
        """The worlds some chain of agents' rankings reaches from the actual one, renumbered."""
        number = {actual: 0}
        queue = [actual]
        while queue:
            world = queue.pop()
            for per_world in self.rankings.values():
                for other in per_world[world]:
                    if other not in number:
                        number[other] = len(number)
                        queue.append(other)
        return self._renumbered(number), 0

    def contracted(self, actual: World) -> tuple[PlausibilityModel, World]:
        """Merge worlds no formula (with conditional belief) tells apart: partition refinement.

        Two worlds stay together while they have the same label and, per agent, rank the
        blocks they consider in the same order (a block's rank is its best member's).
        """
        agents = sorted(self.rankings)
        block = _numbered([self.labels[w] for w in range(len(self))])
        while True:
            blocked = _Shared(partial(_block_ranking, block=block))
            signatures = [
                (block[w], *(blocked(self.rankings[agent][w]) for agent in agents)) for w in range(len(self))
            ]
            refined = _numbered(signatures)
            if max(refined, default=-1) == max(block, default=-1):
                break
            block = refined
        representative: dict[int, World] = {block[actual]: actual}
        for w in range(len(self)):
            representative.setdefault(block[w], w)
        order = {actual: 0}
        for w in sorted(representative.values()):
            order.setdefault(w, len(order))
        labels = [self.labels[w] for w in order]
        blocked = _Shared(partial(_block_ranking, block=block))
        merged = _Shared(lambda ranking: {order[representative[b]]: r for b, r in blocked(ranking)})
        rankings = {agent: [merged(self.rankings[agent][w]) for w in order] for agent in self.rankings}
        return PlausibilityModel(labels, rankings), 0

    def _renumbered(self, number: Mapping[World, World]) -> PlausibilityModel:
        old = sorted(number, key=number.__getitem__)
        labels = [self.labels[w] for w in old]
        renumbered = _Shared(lambda ranking: {number[v]: r for v, r in ranking.items()})
        rankings = {agent: [renumbered(rows[w]) for w in old] for agent, rows in self.rankings.items()}
        return PlausibilityModel(labels, rankings)


class _Shared(Generic[T]):
    """A function of rankings computed once per ranking *object*, so shared rows stay shared.

    Updates copy a row unchanged into many copies of the state (an agent that did not
    observe an action, a bystander); rankings are never changed in place, so those copies
    are one object, and work on them is done once.
    """

    def __init__(self, function: Callable[[Ranking], T]) -> None:
        self.function = function
        self.done: dict[int, T] = {}

    def __call__(self, ranking: Ranking) -> T:
        key = id(ranking)
        if key not in self.done:
            self.done[key] = self.function(ranking)
        return self.done[key]


def _block_ranking(ranking: Ranking, block: list[int]) -> tuple[tuple[int, int], ...]:
    """The blocks a ranking reaches, each with the dense rank of its best member."""
    best: dict[int, int] = {}
    for other, rank in ranking.items():
        b = block[other]
        if rank < best.get(b, rank + 1):
            best[b] = rank
    ranks = sorted(set(best.values()))
    if len(ranks) == 1:
        return tuple(sorted((b, 0) for b in best))
    dense = {r: i for i, r in enumerate(ranks)}
    return tuple(sorted((b, dense[r]) for b, r in best.items()))


def _numbered(values: Sequence[Hashable]) -> list[int]:
    """Equal values get equal small integers, in order of first appearance."""
    seen: dict[Hashable, int] = {}
    return [seen.setdefault(v, len(seen)) for v in values]
