"""The worlds a query `B_i1 … B_ik φ` looks at (Definition 2), for pictures that show why.

`(M, w) ⊨ B_i ψ` asks ψ at every world `R_i` leads to from w, so a belief chain is decided
at the worlds reached from the actual world by `R_i1`, then `R_i2`, …: its path.  On a
plausibility model drawn by its belief relation these are the most plausible worlds.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from tomcli.logic import queries
from tomcli.logic.formulas import Believes, Formula
from tomcli.logic.models import EpistemicModel, World
from tomcli.logic.semantics import holds

Edge = tuple[World, World]


@dataclass(frozen=True)
class Step:
    """One `B_i` of the chain: the agent and the edges of `R_i` it follows from the worlds before."""

    agent: str
    edges: frozenset[Edge]

    @property
    def reached(self) -> frozenset[World]:
        return frozenset(target for _, target in self.edges)


@dataclass(frozen=True)
class BeliefPath:
    """The worlds and edges a belief chain follows from `start` (the actual world)."""

    start: World
    steps: tuple[Step, ...]

    @property
    def ends(self) -> frozenset[World]:
        """The worlds the chain's formula is asked at (the start, for no belief)."""
        return self.steps[-1].reached if self.steps else frozenset({self.start})

    def visits(self, world: World) -> list[int]:
        """The steps after which the chain stands at `world` (0: at the start)."""
        found = [0] if world == self.start else []
        return found + [k for k, step in enumerate(self.steps, start=1) if world in step.reached]

    def uses(self, edge: Edge) -> list[int]:
        """The steps (1, 2, …) that follow `edge`."""
        return [k for k, step in enumerate(self.steps, start=1) if edge in step.edges]

    @property
    def worlds(self) -> frozenset[World]:
        return frozenset({self.start}).union(*(step.reached for step in self.steps))


def belief_path(model: EpistemicModel, start: World, agents: Sequence[str]) -> BeliefPath:
    """Follow `R_i1`, `R_i2`, … from `start`, without recursion, whatever the chain's depth."""
    frontier: Iterable[World] = (start,)
    steps = []
    for agent in agents:
        edges = frozenset(
            (world, successor) for world in frontier for successor in model.successors(world, agent)
        )
        steps.append(Step(agent, edges))
        frontier = {target for _, target in edges}
    return BeliefPath(start, tuple(steps))


@dataclass(frozen=True)
class Followed:
    """A query split into its leading chain and the rest, `B_i1 … B_ik φ`, followed through a model.

    `found` gives, for each world the path ends in, the values of φ's variables that make it
    true there (Definition 4): `{()}` or `{}` for a φ without variables, true or false.
    """

    chain: tuple[str, ...]
    inner: Formula
    path: BeliefPath
    found: Mapping[World, frozenset[tuple[str, ...]]]


def leading_chain(query: Formula) -> tuple[tuple[str, ...], Formula]:
    """`B_a B_b φ` → `((a, b), φ)`: the believers up to the first that is a variable (`B_x`), which
    has no one path, so the rest (`B_x φ`) is asked where the named chain ends."""
    agents: list[str] = []
    while isinstance(query, Believes) and isinstance(query.agent, str):
        agents.append(query.agent)
        query = query.operand
    return tuple(agents), query


def follow(
    model: EpistemicModel, actual: World, query: Formula, constants: Iterable[str], agents: Iterable[str]
) -> Followed:
    """The path of `query`'s belief chain from `actual`, and its formula asked at each world it ends in."""
    chain, inner = leading_chain(query)
    path = belief_path(model, actual, chain)
    names, everyone = tuple(constants), tuple(agents)
    found = {
        world: frozenset(queries.answer(_at(model, world), inner, names, everyone))
        for world in sorted(path.ends)
    }
    return Followed(chain, inner, path, found)


def _at(model: EpistemicModel, world: World) -> Callable[[Formula], bool]:
    """`φ ↦ (M, w) ⊨ φ`, for Definition 4's search at one world."""
    return lambda formula: holds(model, world, formula)
