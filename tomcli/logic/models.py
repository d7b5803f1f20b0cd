"""Epistemic models and states (Definition 2), and the product update `s ⊗ α` (Definition 3)."""

from __future__ import annotations

from collections import deque
from collections.abc import Hashable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from functools import cached_property
from typing import TypeVar

from tomcli.logic.actions import Action, Witnessed, obs
from tomcli.logic.formulas import Formula, GroundAtom, Sees
from tomcli.logic.semantics import holds

World = int
Label = frozenset[GroundAtom]
Copy = TypeVar("Copy", bound=Hashable)  # a world of the product before renumbering, e.g. (w, 2)


class _Relations(Mapping[str, frozenset[tuple[World, World]]]):
    """Each agent's relation as a set of pairs, made from a successor index when first read."""

    def __init__(
        self, agents: tuple[str, ...], worlds: tuple[World, ...], index: dict[tuple[str, World], list[World]]
    ) -> None:
        self._agents, self._worlds, self._index = agents, worlds, index
        self._made: dict[str, frozenset[tuple[World, World]]] = {}

    def __getitem__(self, agent: str) -> frozenset[tuple[World, World]]:
        if agent not in self._agents:
            raise KeyError(agent)
        made = self._made.get(agent)
        if made is None:
            index = self._index
            made = self._made[agent] = frozenset(
                (w, v) for w in self._worlds for v in index.get((agent, w), ())
            )
        return made

    def __iter__(self) -> Iterator[str]:
        return iter(self._agents)

    def __len__(self) -> int:
        return len(self._agents)


@dataclass(frozen=True)
class EpistemicModel:
    """`M = (W, R, L)`: worlds, one accessibility relation per agent, and labels."""

    worlds: tuple[World, ...]
    relations: Mapping[str, frozenset[tuple[World, World]]]
    labels: Mapping[World, Label]

    @property
    def agents(self) -> frozenset[str]:
        return frozenset(self.relations)

    def value(self, world: World, atom: GroundAtom) -> bool:
        return atom in self.labels[world]

    def successors(self, world: World, agent: str) -> Iterable[World]:
        return self._successors.get((agent, world), ())

    @classmethod
    def indexed(
        cls,
        worlds: tuple[World, ...],
        agents: Iterable[str],
        labels: Mapping[World, Label],
        successors: dict[tuple[str, World], list[World]],
    ) -> EpistemicModel:
        """A model given by its successor index, as an update builds it: the relations are made
        from the index only if something asks for them (most searches never do)."""
        model = cls(worlds, _Relations(tuple(agents), worlds, successors), labels)
        model.__dict__["_successors"] = successors  # what `cached_property` would have stored
        return model

    @cached_property
    def _successors(self) -> dict[tuple[str, World], list[World]]:
        index: dict[tuple[str, World], list[World]] = {}
        for agent, edges in self.relations.items():
            for w, v in edges:
                index.setdefault((agent, w), []).append(v)
        return index


@dataclass(frozen=True)
class EpistemicState:
    """`(M, w0)`: a model with its actual world."""

    model: EpistemicModel
    actual: World

    def holds(self, formula: Formula, world: World | None = None) -> bool:
        return holds(self.model, self.actual if world is None else world, formula)

    @classmethod
    def single_world(cls, agents: Iterable[str], facts: Iterable[GroundAtom]) -> EpistemicState:
        """One world labelled with `facts`, seen as the only possibility by every agent."""
        relation = frozenset({(0, 0)})
        model = EpistemicModel((0,), {agent: relation for agent in agents}, {0: frozenset(facts)})
        return cls(model, 0)


def observers(state: EpistemicState, action: Action | Witnessed) -> frozenset[str]:
    """`{k | s ⊨ k ◁ i} ∪ obs(X)`: who observes `i:X` taking place (i ◁ i always holds)."""
    if isinstance(action, Witnessed):
        return action.observers
    seeing = {k for k in state.model.agents if state.holds(Sees(k, action.actor))}
    return frozenset(seeing) | obs(action.assignments) | {action.actor}


def product_update(state: EpistemicState, action: Action | Witnessed) -> EpistemicState:
    """`s ⊗ α` exactly as Definition 3, with worlds unreachable from the actual one dropped.

    World (w, 1) is the copy where α did not happen, (w, 2) the copy where it did.
    """
    model = state.model
    watching = observers(state, action)
    relations: dict[str, set[tuple[tuple[World, int], tuple[World, int]]]] = {}
    for agent, edges in model.relations.items():
        sees_it = agent in watching
        relations[agent] = {((w, 1), (v, 1)) for (w, v) in edges} | {
            ((w, 2), (v, 2 if sees_it else 1)) for (w, v) in edges
        }
    labels = {(w, 1): model.labels[w] for w in model.worlds} | {
        (w, 2): action.apply_to(model.labels[w]) for w in model.worlds
    }
    return _reachable_part(relations, labels, (state.actual, 2))


def _reachable_part(
    relations: Mapping[str, set[tuple[Copy, Copy]]], labels: Mapping[Copy, Label], actual: Copy
) -> EpistemicState:
    """Keep only worlds reachable from the actual one, numbered in breadth-first order."""
    edges_from: dict[Copy, list[Copy]] = {}
    for edges in relations.values():
        for w, v in edges:
            edges_from.setdefault(w, []).append(v)
    number = {actual: 0}
    queue = deque([actual])
    while queue:
        for v in edges_from.get(queue.popleft(), ()):
            if v not in number:
                number[v] = len(number)
                queue.append(v)
    model = EpistemicModel(
        worlds=tuple(range(len(number))),
        relations={
            agent: frozenset((number[w], number[v]) for (w, v) in edges if w in number)
            for agent, edges in relations.items()
        },
        labels={number[w]: labels[w] for w in number},
    )
    return EpistemicState(model, 0)
