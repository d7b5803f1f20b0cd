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
        """The worlds some chain of agents' rankings reaches from the actual one, renumbered.

        A model that is its own reachable part, already so numbered, is returned as it is."""
        number = self._reachable(actual)
        if len(number) == len(self) and all(w == i for w, i in number.items()):
            return self, 0
        return self._renumbered(number), 0

    def contracted(self, actual: World) -> tuple[PlausibilityModel, World]:
        """Merge worlds no formula (with conditional belief) tells apart: partition refinement.

        Two worlds stay together while they have the same label and, per agent, rank the
        blocks they consider in the same order (a block's rank is its best member's).
        """
        return self._contracted(range(len(self)), actual), 0

    def minimal(self, actual: World) -> tuple[PlausibilityModel, World]:
        """`reachable_part`, then `contracted`, without building the reachable part's rows."""
        return self._contracted(list(self._reachable(actual)), 0), 0

    def _reachable(self, actual: World) -> dict[World, World]:
        """The reachable worlds, numbered from the actual one (0) in the order a search finds them."""
        number = {actual: 0}
        queue = [actual]
        followed: set[int] = set()  # rows already followed (rows are shared by many worlds)
        while queue:
            world = queue.pop()
            for per_world in self.rankings.values():
                ranking = per_world[world]
                if id(ranking) in followed:
                    continue
                followed.add(id(ranking))
                for other in ranking:
                    if other not in number:
                        number[other] = len(number)
                        queue.append(other)
        return number

    def _contracted(self, worlds: Sequence[World], actual: int) -> PlausibilityModel:
        """The contraction of the model on `worlds` (closed under the rankings), numbered as
        `contracted` numbers the worlds of that model renumbered 0, 1, … in this order, with
        `worlds[actual]` the actual world.

        Refinement stops as soon as every world is a block of its own: nothing can merge.
        Each distinct ranking object is looked at once per round, however many worlds share it,
        and rankings alike in the result are one object, so the next update's work on them (the
        copies it makes, the next contraction) is done once too.
        """
        size = len(worlds)
        agents = sorted(self.rankings)
        rows, columns = _distinct_rows([[self.rankings[agent][w] for w in worlds] for agent in agents])
        grouped = [_levels(ranking) for ranking in rows]
        block = _numbered([self.labels[w] for w in worlds])
        count = max(block, default=-1) + 1
        of_world = [0] * len(self)  # each world's block, by its number in this model
        for w, b in zip(worlds, block, strict=True):
            of_world[w] = b
        reached = None  # each row's `_block_levels` in the partition `block`, once computed
        while count < size:
            reached = [_block_levels(levels, of_world) for levels in grouped]
            per_agent = ([reached[i] for i in column] for column in columns)
            refined = _numbered(list(zip(block, *per_agent, strict=True)))
            refined_count = max(refined) + 1
            if refined_count == count:
                break
            block, count, reached = refined, refined_count, None
            for w, b in zip(worlds, block, strict=True):
                of_world[w] = b
        if reached is None:
            reached = [_block_levels(levels, of_world) for levels in grouped]
        representative: dict[int, int] = {block[actual]: actual}
        for i in range(size):
            representative.setdefault(block[i], i)
        order = {actual: 0}
        for i in sorted(representative.values()):
            order.setdefault(i, len(order))
        labels = [self.labels[worlds[i]] for i in order]
        renumbered = [order[representative[b]] for b in range(count)]  # each block's world
        built: dict[tuple[frozenset[int], ...], dict[World, int]] = {}  # rows alike are one object
        merged = []
        for blocks in reached:
            row = built.get(blocks)
            if row is None:
                row = built[blocks] = _merged_row(blocks, renumbered)
            merged.append(row)
        by_agent = dict(zip(agents, columns, strict=True))
        rankings = {agent: [merged[by_agent[agent][i]] for i in order] for agent in self.rankings}
        return PlausibilityModel(labels, rankings)

    def _renumbered(self, number: Mapping[World, World]) -> PlausibilityModel:
        old = sorted(number, key=number.__getitem__)
        labels = [self.labels[w] for w in old]
        renumbered = PerRanking(lambda ranking: {number[v]: r for v, r in ranking.items()})
        rankings = {agent: [renumbered(rows[w]) for w in old] for agent, rows in self.rankings.items()}
        return PlausibilityModel(labels, rankings)


class PerRanking(Generic[T]):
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


def _levels(ranking: Ranking) -> tuple[tuple[World, ...], ...]:
    """The worlds of a ranking grouped by rank, most plausible first."""
    if len(set(ranking.values())) == 1:
        return (tuple(ranking),)
    ranks: dict[int, list[World]] = {}
    for world, rank in ranking.items():
        ranks.setdefault(rank, []).append(world)
    return tuple(tuple(ranks[rank]) for rank in sorted(ranks))


def _block_levels(levels: tuple[tuple[World, ...], ...], block: list[int]) -> tuple[frozenset[int], ...]:
    """The blocks a ranking (given by its `_levels`) reaches, grouped by their best member's rank."""
    if len(levels) == 1:
        return (frozenset(map(block.__getitem__, levels[0])),)
    seen: set[int] = set()
    reached = []
    for level in levels:
        new = frozenset(map(block.__getitem__, level)) - seen
        if new:
            reached.append(new)
            seen |= new
    return tuple(reached)


def _merged_row(reached: tuple[frozenset[int], ...], renumbered: list[World]) -> dict[World, int]:
    """A ranking of blocks (`_block_levels`) as a ranking of their worlds, in order of block."""
    if len(reached) == 1:
        return dict.fromkeys([renumbered[b] for b in sorted(reached[0])], 0)
    ranked = sorted((b, rank) for rank, level in enumerate(reached) for b in level)
    return {renumbered[b]: rank for b, rank in ranked}


def _distinct_rows(tables: Iterable[list[dict[World, int]]]) -> tuple[list[Ranking], list[list[int]]]:
    """The distinct ranking objects of some agents' rows, and per agent each world's row among them.

    Updates copy a row unchanged into many worlds (an agent that did not observe an action, a
    bystander) and never change rows in place, so one object stands for many worlds."""
    rows: list[Ranking] = []
    index: dict[int, int] = {}
    columns = []
    for table in tables:
        column = []
        for ranking in table:
            key = id(ranking)
            i = index.get(key)
            if i is None:
                i = index[key] = len(rows)
                rows.append(ranking)
            column.append(i)
        columns.append(column)
    return rows, columns


def _numbered(values: Sequence[Hashable]) -> list[int]:
    """Equal values get equal small integers, in order of first appearance."""
    seen: dict[Hashable, int] = {}
    return [seen.setdefault(v, len(seen)) for v in values]
