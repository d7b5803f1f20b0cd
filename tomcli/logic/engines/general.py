"""`GeneralEngine`: every action kind, on plausibility models with edge-conditioned observability.

The updates themselves, and why observers are decided world by world for watched pairs,
are in `tomcli.logic.edge_conditioned`.  Without watching and telling its answers equal
the paper's (tests/story/test_secret_watching.py).
"""

from __future__ import annotations

from collections.abc import Iterable

from tomcli.logic.actions import Action, Witnessed
from tomcli.logic.edge_conditioned import (
    GeneralSpec,
    Tell,
    WatchAction,
    Watched,
    ontic_update,
    tell_update,
    witnessed_update,
)
from tomcli.logic.formulas import Atom, Formula, GroundAtom, Sees
from tomcli.logic.models import EpistemicModel, EpistemicState
from tomcli.logic.plausibility import PlausibilityModel, World
from tomcli.logic.semantics import holds


class GeneralEngine:
    """A `BeliefEngine` for every action kind; replays its history when an agent is named."""

    def __init__(self, agents: Iterable[str], facts: Iterable[GroundAtom]) -> None:
        self.agents: list[str] = list(dict.fromkeys(agents))
        self.facts = frozenset(facts)
        self.history: list[GeneralSpec] = []
        self.model = PlausibilityModel.single_world(self.agents, self.facts)
        self.actual: World = 0
        self.watched: Watched = frozenset()

    def add_agent(self, agent: str) -> None:
        if agent in self.agents:
            return
        self.agents.append(agent)
        self.model, self.actual = PlausibilityModel.single_world(self.agents, self.facts), 0
        self.watched = frozenset()
        for spec in self.history:
            self._update(spec)

    def supports(self, action: GeneralSpec) -> bool:
        return True

    def apply(self, action: GeneralSpec) -> None:
        self.history.append(action)
        self._update(action)

    def holds(self, formula: Formula) -> bool:
        return holds(self.model, self.actual, formula)

    def believes_given(self, agent: str, condition: Formula, formula: Formula) -> bool:
        """`B_a^ψ φ` at the actual world."""
        return self.model.believes_given(self.actual, agent, condition, formula)

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        return frozenset(
            atom.args[position]
            for label in self.model.labels
            for atom in label
            if isinstance(atom, Atom) and atom.predicate == predicate and position < len(atom.args)
        )

    def explicit_state(self) -> EpistemicState:
        """The plausibility model by its belief relation: `B_i` quantifies over i's most
        plausible worlds (`PlausibilityModel.successors`), so those are i's edges."""
        model = self.model
        worlds = tuple(range(len(model)))
        relations = {
            agent: frozenset((w, v) for w in worlds for v in model.successors(w, agent))
            for agent in model.agents
        }
        return EpistemicState(EpistemicModel(worlds, relations, dict(enumerate(model.labels))), self.actual)

    def _update(self, spec: GeneralSpec) -> None:
        if isinstance(spec, Tell):
            self.model, self.actual = tell_update(self.model, self.actual, spec, self.watched)
        elif isinstance(spec, WatchAction):
            pairs = {
                (a.atom.observer, a.atom.observed)
                for a in spec.action.assignments
                if isinstance(a.atom, Sees)
            }
            self.watched |= pairs
            self.model, self.actual = ontic_update(
                self.model, self.actual, spec.action, self.watched, secret=spec.secret
            )
        elif isinstance(spec, Witnessed):
            self.model, self.actual = witnessed_update(self.model, self.actual, spec)
        else:
            action = spec if isinstance(spec, Action) else spec.expand(self.agents)
            self.model, self.actual = ontic_update(self.model, self.actual, action, self.watched)
