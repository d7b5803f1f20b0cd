"""Belief engines: an epistemic state that actions update and formulas are checked against.

`ExplicitEngine` runs Definition 3 literally on an explicit model (`ContractingEngine`
also merges bisimilar worlds after each update).  `ViewEngine` is exact and fast because
of a structural fact of Definition 3: the observers of an action are fixed by the actual
world, so from the actual world `B_i1 … B_ik` always leads to one world, the initial
state changed by exactly the actions that every agent of {i1, …, ik} observed.  A point
of evaluation is therefore a *view* (a set of agents, as a bitmask), and an atom's value
at a view is its last assignment among the actions the whole view observed.
tests/test_differential.py checks both against a literal implementation.
"""

from __future__ import annotations

from array import array
from bisect import bisect_right
from collections.abc import Iterable, Iterator
from typing import Protocol

from tomcli.logic.actions import Action, ActionSpec, Assignment, PresenceChange, Witnessed, obs
from tomcli.logic.formulas import Atom, Formula, Not, Sees, Var, split_beliefs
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

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        """Constants standing at that argument of an atom true in some world of the state.

        Every other atom is false in every world, which lets a query (Definition 4) treat
        all other constants alike and evaluate them once.
        """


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
            self.state = self._update(self.state, self._concrete(spec))

    def apply(self, action: ActionSpec) -> None:
        self.history.append(action)
        self.state = self._update(self.state, self._concrete(action))

    def holds(self, formula: Formula) -> bool:
        return self.state.holds(formula)

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        return frozenset(
            atom.args[position]  # type: ignore[misc]
            for label in self.state.model.labels.values()
            for atom in label
            if isinstance(atom, Atom) and atom.predicate == predicate and position < len(atom.args)
        )

    def _update(self, state: EpistemicState, action: Action) -> EpistemicState:
        return product_update(state, action)

    def _concrete(self, spec: ActionSpec) -> Action:
        return spec.expand(self.agents) if isinstance(spec, PresenceChange) else spec


class ContractingEngine(ExplicitEngine):
    """Definition 3 followed by bisimulation contraction: same answers, smaller models."""

    def _update(self, state: EpistemicState, action: Action) -> EpistemicState:
        from tomcli.logic.bisimulation import contract  # only this engine needs it: keep start-up short

        return contract(product_update(state, action)).state


class FastPathError(ValueError):
    """An action outside the fragment `ViewEngine` is exact for; use `ExplicitEngine`."""


View = int  # a set of agents, bit k standing for the k-th agent named
PLAN_CACHE = 65536  # distinct assignment sets remembered
Plan = tuple[bool, int, list[tuple[array, bytearray, bool]]]  # assigns i ◁ j?, obs(X), (log, value)s


def _bits(mask: int) -> Iterator[int]:
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


class ViewEngine:
    """Exact and fast for every action whose observers the actual world fixes (Definition 3).

    - Each action `i:X` (or `Witnessed` X) gets a time 0, 1, 2, …; per atom, a log of the
      times it was assigned and the values (`array`s: a few bytes an assignment).
    - Per agent, the times at which it started or stopped observing ontic actions
      (`_flips`): the observer set rarely changes between consecutive actions, so this
      costs nothing for most actions, and "did agent k observe action t" is a bisection.
    - A presence change (`PresenceChange`, Section 5.1) is observed by every agent and so
      changes the observability atoms alike in every world.  Their actual values follow
      from "the last presence change whose Φ held each agent": `j ◁ k` iff j and k were
      last in the same one.  That needs an update only for agents who drop out of Φ.

    - Actions that assign `i ◁ j` themselves (named rooms) log those atoms like any other;
      mixing them with public presence changes raises `FastPathError` (use ExplicitEngine).

    The value of an atom at a view is found by leapfrogging backwards over the atom's log
    and the view's agents' flips to the last assignment every agent of the view observed.
    """

    def __init__(self, agents: Iterable[str], facts: Iterable[Atom | Sees]) -> None:
        self.agents: list[str] = []
        self._bit: dict[str, int] = {}
        self._flips: list[array] = []
        self.initial = frozenset(facts)
        self._logs: dict[Atom, tuple[array, bytearray]] = {}
        self._occurs: dict[tuple[str, int], set[str]] = {}
        self._time = 0  # number of ontic actions so far
        self._watching = 0  # observers of the last ontic action
        self._phi = 0  # Φ of the last presence change with someone present
        self._phi_group: int | None = None
        self._phi_names: frozenset[str] = frozenset()
        self._group: dict[int, int] = {}  # agent bit -> the last Φ it was in, if not the current one
        self._changes = 0
        self._local_sight = False  # some action assigned `i ◁ j` (named rooms): no public Φ then
        self._plans: dict[frozenset[Assignment], Plan] = {}
        for agent in agents:
            self.add_agent(agent)
        for fact in self.initial:
            if isinstance(fact, Atom):
                self._note(fact)
        self._adopt_initial_clique()

    # ---------------------------------------------------------------- updates
    def add_agent(self, agent: str) -> None:
        if agent not in self._bit:
            self._bit[agent] = len(self.agents)
            self.agents.append(agent)
            self._flips.append(array("l"))

    def apply(self, action: ActionSpec) -> None:
        if isinstance(action, PresenceChange):
            self._presence(action.present)
            return
        plan = self._plans.get(action.assignments) or self._plan(action.assignments)
        sight, affected, entries = plan
        if sight and not self._local_sight:
            self._assigned_sight()
        if isinstance(action, Witnessed):
            watching = self._mask(action.observers)
        else:
            watching = self._observers(action.actor) | affected
        time = self._time
        if watching != self._watching:
            for agent in _bits(watching ^ self._watching):
                self._flips[agent].append(time)
            self._watching = watching
        for times, values, value in entries:
            times.append(time)
            values.append(value)
        self._time = time + 1

    def _assigned_sight(self) -> None:
        """An action assigns `i ◁ j`: then no public presence change may have happened."""
        if self._changes:
            raise FastPathError("observability assigned by an action after public presence changes")
        self._local_sight = True

    def _presence(self, present: frozenset[str]) -> None:
        """Φ's agents see each other and nobody outside; pairs outside Φ are untouched."""
        if not present:
            return  # X is empty: no world's labels change
        if self._local_sight:
            raise FastPathError("a public presence change after observability assigned by actions")
        phi = self._phi
        for agent in present.symmetric_difference(self._phi_names):
            phi ^= 1 << self._index(agent)
        for dropped in _bits(self._phi & ~phi):
            self._group[dropped] = self._phi_group  # type: ignore[assignment]
        self._changes += 1
        self._phi, self._phi_group, self._phi_names = phi, self._changes, present

    def _plan(self, assignments: frozenset[Assignment]) -> Plan:
        """What X does, worked out once per distinct X (stories repeat their actions):
        whether it assigns `i ◁ j` atoms (named rooms, `tomcli.story.rooms`), obs(X) as a
        bitmask, and its net assignments as the logs to append to."""
        net: dict[Atom | Sees, bool] = {}
        for assignment in assignments:
            # `(L ∪ {p | +p ∈ X}) − {p | -p ∈ X}`: -p wins over +p.
            net[assignment.atom] = net.get(assignment.atom, True) and assignment.positive
        sight = any(isinstance(atom, Sees) for atom in net)
        if sight:
            self._assigned_sight()  # refuse before any log is made
        entries = []
        for atom, value in net.items():
            log = self._logs.get(atom)  # type: ignore[arg-type]
            if log is None:
                log = self._logs[atom] = (array("l"), bytearray())  # type: ignore[index]
                if isinstance(atom, Atom):
                    self._note(atom)
            entries.append((*log, value))
        plan = (sight, self._mask(obs(assignments)), entries)
        if len(self._plans) > PLAN_CACHE:
            self._plans.clear()
        self._plans[assignments] = plan
        return plan

    def _observers(self, actor: str) -> int:
        """`{k | s ⊨ k ◁ i} ∪ {i}` as a bitmask."""
        index = self._index(actor)
        if self._local_sight:
            seeing = (k for k, agent in enumerate(self.agents) if self.value(0, Sees(agent, actor)))
            return (1 << index) | sum(1 << k for k in seeing)
        if self._phi >> index & 1:
            return self._phi
        return (1 << index) | sum(1 << k for k, agent in enumerate(self.agents) if self._sees(agent, actor))

    # ---------------------------------------------------------------- queries
    def holds(self, formula: Formula) -> bool:
        """`B_i1 … B_ik ℓ` for a literal ℓ (what questions ask) is one view and one atom."""
        agents, inner = split_beliefs(formula)
        negated = isinstance(inner, Not)
        literal = inner.operand if isinstance(inner, Not) else inner
        if isinstance(literal, Atom):
            ground = not any(isinstance(term, Var) for term in literal.args)
        elif isinstance(literal, Sees):
            ground = not (isinstance(literal.observer, Var) or isinstance(literal.observed, Var))
        else:
            ground = False
        if not ground or any(isinstance(agent, Var) for agent in agents):
            return holds(self, 0, formula)
        view = 0
        for agent in agents:
            view |= 1 << self._index(agent)  # type: ignore[arg-type]
        reflexive = isinstance(literal, Sees) and literal.observer == literal.observed
        return (reflexive or self.value(view, literal)) != negated  # type: ignore[arg-type]

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        return frozenset(self._occurs.get((predicate, position), ()))

    # The Frame protocol of tomcli.logic.semantics: points are views.
    def successors(self, view: View, agent: str) -> tuple[View]:
        return (view | 1 << self._index(agent),)

    def value(self, view: View, atom: Atom | Sees) -> bool:
        log = self._logs.get(atom)  # type: ignore[arg-type]
        if log is None or not log[0]:  # never assigned yet (`_plan` makes a log before its first entry)
            if isinstance(atom, Sees):
                return self._sees(atom.observer, atom.observed)  # type: ignore[arg-type]
            return atom in self.initial
        times, values = log
        flips = [self._flips[k] for k in _bits(view)]
        entry = len(times) - 1
        time = times[entry]
        while True:
            earliest = time
            for changes in flips:
                count = bisect_right(changes, earliest)
                if not count & 1:  # not observing at `earliest`
                    if not count:
                        return atom in self.initial
                    earliest = changes[count - 1] - 1
            if earliest == time:
                return bool(values[entry])
            entry = bisect_right(times, earliest) - 1
            if entry < 0:
                return atom in self.initial
            time = times[entry]

    # ---------------------------------------------------------------- observability
    def _sees(self, observer: str, observed: str) -> bool:
        if observer == observed:
            return True
        mine, theirs = self._group_of(observer), self._group_of(observed)
        if mine is None and theirs is None:
            return Sees(observer, observed) in self.initial
        return mine == theirs

    def _group_of(self, agent: str) -> int | None:
        index = self._bit.get(agent)
        if index is None:
            return None
        if self._phi >> index & 1:
            return self._phi_group
        return self._group.get(index)

    def _adopt_initial_clique(self) -> None:
        """If s0's observability atoms say "these agents see each other", treat them as a Φ."""
        sees = [fact for fact in self.initial if isinstance(fact, Sees)]
        seeing = {(f.observer, f.observed) for f in sees if f.observer != f.observed}
        clique = frozenset(agent for pair in seeing for agent in pair)
        if seeing and len(seeing) == len(clique) * (len(clique) - 1):
            self._phi_group = 0
            self._phi = sum(1 << self._index(agent) for agent in clique)  # type: ignore[misc]
            self._phi_names = clique  # type: ignore[assignment]

    def _mask(self, agents: Iterable[str]) -> int:
        return sum(1 << self._index(agent) for agent in agents)

    def _index(self, agent: str) -> int:
        if agent not in self._bit:
            self.add_agent(agent)
        return self._bit[agent]

    def _note(self, atom: Atom) -> None:
        for position, constant in enumerate(atom.args):
            self._occurs.setdefault((atom.predicate, position), set()).add(constant)  # type: ignore[arg-type]
