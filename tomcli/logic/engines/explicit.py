"""Definition 3 literally, on explicit epistemic models (and, contracted, on the smallest ones)."""

from __future__ import annotations

from collections.abc import Iterable

from tomcli.logic.actions import Action, ActionSpec, GeneralSpec, PresenceChange, Witnessed
from tomcli.logic.engines import ModelTooLarge, Together, UnsupportedAction, check_size, sight_facts
from tomcli.logic.formulas import Atom, Formula, GroundAtom
from tomcli.logic.models import EpistemicState, product_update


class ExplicitEngine:
    """Definition 3 on explicit models; replays its history when a new agent is named."""

    def __init__(self, agents: Iterable[str], facts: Iterable[GroundAtom], together: Together = ()) -> None:
        self.agents: list[str] = list(dict.fromkeys(agents))
        self.facts = frozenset(facts) | frozenset(sight_facts(together))
        self.history: list[ActionSpec] = []
        self.state = EpistemicState.single_world(self.agents, self.facts)
        self.max_worlds: int | None = None
        self.past_bound: ModelTooLarge | None = None  # it refuses instead

    def add_agent(self, agent: str) -> None:
        if agent in self.agents:
            return
        self.agents.append(agent)
        self.state = EpistemicState.single_world(self.agents, self.facts)
        for spec in self.history:
            self.state = self._update(self.state, self._concrete(spec))

    def apply(self, action: GeneralSpec) -> None:
        """The paper's actions; watching and telling need the general engine."""
        if not isinstance(action, (Action, PresenceChange, Witnessed)):
            raise UnsupportedAction(f"{type(self).__name__} cannot apply {action}")
        check_size(2 * len(self.state.model.worlds), self.max_worlds)  # Definition 3's two copies
        self.history.append(action)
        self.state = self._update(self.state, self._concrete(action))

    def holds(self, formula: Formula) -> bool:
        return self.state.holds(formula)

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        return frozenset(
            atom.args[position]
            for label in self.state.model.labels.values()
            for atom in label
            if isinstance(atom, Atom) and atom.predicate == predicate and position < len(atom.args)
        )

    def explicit_state(self) -> EpistemicState:
        return self.state

    def _update(self, state: EpistemicState, action: Action | Witnessed) -> EpistemicState:
        return product_update(state, action)

    def _concrete(self, spec: ActionSpec) -> Action | Witnessed:
        return spec.expand(self.agents) if isinstance(spec, PresenceChange) else spec


class ContractingEngine(ExplicitEngine):
    """Definition 3 followed by bisimulation contraction: same answers, smaller models."""

    def _update(self, state: EpistemicState, action: Action | Witnessed) -> EpistemicState:
        from tomcli.logic.bisimulation import contract  # only this engine needs it: keep start-up short

        return contract(product_update(state, action)).state
