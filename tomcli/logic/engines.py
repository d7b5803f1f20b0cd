"""Belief engines: an epistemic state that actions update and formulas are checked against.

`ExplicitEngine` runs Definition 3 literally on an explicit model.  `ViewEngine` uses a
structural fact of Definition 3: observers are fixed by the actual world, so from the
actual world `B_i1 … B_ik` always leads to one world, the initial state changed by
exactly the actions that every agent of {i1, …, ik} observed.  It stores, per atom, the
assignments with their observer sets, and evaluates a formula at a "view" (a set of
agents) instead of at a world.  Both answer every question identically
(tests/test_engines.py checks this against a literal implementation).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol

from tomcli.logic.actions import Action, ActionSpec, PresenceChange, obs
from tomcli.logic.formulas import Atom, Formula, Sees
from tomcli.logic.models import EpistemicState, product_update
from tomcli.logic.semantics import holds


class BeliefEngine(Protocol):
    """What the story layer needs of an engine."""

    def add_agent(self, agent: str) -> None:
        """Add an agent as if it had been there from the start, out of sight of everyone."""

    def apply(self, action: ActionSpec) -> None:
        """`s := s ⊗ α`."""

    def holds(self, formula: Formula) -> bool:
        """`s ⊨ φ` at the actual world."""


class ExplicitEngine:
    """Definition 3 on explicit models; replays its history when a new agent is named."""

    def __init__(self, agents: Iterable[str], facts: Iterable[Atom | Sees]) -> None:
        self.agents: list[str] = list(dict.fromkeys(agents))
        self.facts = frozenset(facts)
        self.history: list[ActionSpec] = []
        self.state = EpistemicState.single_world(self.agents, self.facts)

    def add_agent(self, agent: str) -> None:
        if agent in self.agents:
            return
        self.agents.append(agent)
        self.state = EpistemicState.single_world(self.agents, self.facts)
        for spec in self.history:
            self.state = product_update(self.state, self._concrete(spec))

    def apply(self, action: ActionSpec) -> None:
        self.history.append(action)
        self.state = product_update(self.state, self._concrete(action))

    def holds(self, formula: Formula) -> bool:
        return self.state.holds(formula)

    def _concrete(self, spec: ActionSpec) -> Action:
        return spec.expand(self.agents) if isinstance(spec, PresenceChange) else spec


View = frozenset[str]
EVERYONE = None  # observer set of a public action: every agent, including ones named later


class ViewEngine:
    """Exact and fast: per atom, the assignments made to it with who observed each."""

    def __init__(self, agents: Iterable[str], facts: Iterable[Atom | Sees]) -> None:
        self.agents: set[str] = set(agents)
        self.initial = frozenset(facts)
        self.log: dict[Atom | Sees, list[tuple[bool, frozenset[str] | None]]] = {}

    def add_agent(self, agent: str) -> None:
        self.agents.add(agent)

    def apply(self, action: ActionSpec) -> None:
        if isinstance(action, PresenceChange):
            concrete = action.expand(self.agents)
            # obs(X) contains every agent, present or absent, unless nobody is left.
            watching = EVERYONE if action.present else self._observers(concrete)
        else:
            concrete = action
            watching = self._observers(concrete)
        # Positives first: `-p` wins over `+p` in the same X, as in Definition 3.
        for assignment in sorted(concrete.assignments, key=lambda a: not a.positive):
            self.log.setdefault(assignment.atom, []).append((assignment.positive, watching))

    def holds(self, formula: Formula) -> bool:
        return holds(self, frozenset(), formula)

    # The Frame protocol: points are views.
    def value(self, view: View, atom: Atom | Sees) -> bool:
        for value, watching in reversed(self.log.get(atom, ())):
            if watching is EVERYONE or view <= watching:
                return value
        return atom in self.initial

    def successors(self, view: View, agent: str) -> Iterable[View]:
        return (view | {agent},)

    def _observers(self, action: Action) -> frozenset[str]:
        empty: View = frozenset()
        seeing = {k for k in self.agents if k == action.actor or self.value(empty, Sees(k, action.actor))}
        return frozenset(seeing) | obs(action.assignments)
