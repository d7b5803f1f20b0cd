"""`ViewEngine`: exact and fast, because of a structural fact of Definition 3.

The observers of an action are fixed by the actual world, so from the actual world
`B_i1 … B_ik` always leads to one world, the initial state changed by exactly the actions
that every agent of {i1, …, ik} observed.  A point of evaluation is therefore a *view* (a
set of agents, as a bitmask), and an atom's value at a view is its last assignment among
the actions the whole view observed.
"""

from __future__ import annotations

from array import array
from bisect import bisect_left, bisect_right
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

from tomcli.logic.actions import Assigning, Assignment, GeneralSpec, PresenceChange, Witnessed, obs
from tomcli.logic.engines import ModelTooLarge, Together, UnsupportedAction, sight_facts
from tomcli.logic.formulas import Atom, Formula, GroundAtom, Not, Sees, is_ground, split_beliefs
from tomcli.logic.semantics import holds
from tomcli.memo import BoundedDict

if TYPE_CHECKING:
    from tomcli.logic.models import EpistemicState


class FastPathError(UnsupportedAction):
    """An action outside the fragment `ViewEngine` is exact for, refused before any change."""


View = int  # a set of agents, bit k standing for the k-th agent named
Plan = tuple[bool, int, list[tuple[array, bytearray, bool]]]  # assigns i ◁ j?, obs(X), (log, value)s


def _bits(mask: int) -> Sequence[int]:
    """The agents of a set, lowest first (a set of one, as after most presence changes: no loop)."""
    if not mask & (mask - 1):
        return (mask.bit_length() - 1,) if mask else ()
    bits = []
    while mask:
        low = mask & -mask
        bits.append(low.bit_length() - 1)
        mask ^= low
    return bits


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
      mixing them with public presence changes is not supported (`FastPathError`), and
      neither are watching and telling, whose observers differ between worlds.

    The value of an atom at a view is found by leapfrogging backwards over the atom's log
    and the view's agents' flips to the last assignment every agent of the view observed.
    """

    def __init__(self, agents: Iterable[str], facts: Iterable[GroundAtom], together: Together = ()) -> None:
        self.agents: list[str] = []
        self._bit: dict[str, int] = {}
        self._flips: list[array] = []
        self.initial = frozenset(facts)
        self._initial_room: dict[str, int] = {}  # agent -> its group of `together`, seeing each other
        self._logs: dict[GroundAtom, tuple[array, bytearray]] = {}
        self._occurs: dict[tuple[str, int], set[str]] = {}
        # How many actions `i:X` (or `Witnessed` X) have been applied: the next one's time (explanations
        # read it after every sentence, so it is a plain attribute; only `apply` sets it).
        self.time = 0
        self._watching = 0  # observers of the last ontic action
        self._phi = 0  # Φ of the last presence change with someone present
        self._phi_group: int | None = None
        self._phi_was: PresenceChange | frozenset[str] = frozenset()  # that Φ
        self._group: dict[int, int | None] = {}  # agent bit -> the last Φ it was in, if not the current one
        self._changes = 0
        self._local_sight = False  # some action assigned `i ◁ j` (named rooms): no public Φ then
        self._plans: BoundedDict[frozenset[Assignment], Plan] = BoundedDict()
        self.max_worlds: int | None = None  # never reached: views are worked out, not built
        self.past_bound: ModelTooLarge | None = None
        for agent in agents:
            self.add_agent(agent)
        groups = [group for group in together if len(group) > 1]
        if any(isinstance(fact, Sees) for fact in self.initial):
            self.initial |= frozenset(sight_facts(groups))
            groups = []
        for fact in self.initial:
            if isinstance(fact, Atom):
                self._note(fact)
        self._adopt_initial_clique()
        self._adopt_initial_groups(groups)

    # ---------------------------------------------------------------- updates
    def add_agent(self, agent: str) -> None:
        if agent not in self._bit:
            self._bit[agent] = len(self.agents)
            self.agents.append(agent)
            self._flips.append(array("l"))

    def apply(self, action: GeneralSpec) -> None:
        if not isinstance(action, Assigning):
            if not isinstance(action, PresenceChange):
                raise FastPathError(f"observers differ between worlds: {action}")
            self._presence(action)
            return
        plan = self._plans.get(action.assignments) or self._plan(action.assignments)
        sight, affected, entries = plan
        if sight and not self._local_sight:
            self._assigned_sight()
        if isinstance(action, Witnessed):
            watching = self._mask(action.observers)
        else:
            index = self._bit.get(action.actor)
            if index is not None and self._phi >> index & 1 and not self._local_sight:
                watching = self._phi | affected  # as `_observers` has it, without the call: most actions
            else:
                watching = self._observers(action.actor) | affected
        time = self.time
        if watching != self._watching:
            for agent in _bits(watching ^ self._watching):
                self._flips[agent].append(time)
            self._watching = watching
        for times, values, value in entries:
            times.append(time)
            values.append(value)
        self.time = time + 1

    def _assigned_sight(self) -> None:
        """An action assigns `i ◁ j`: then no public presence change may have happened."""
        if self._changes:
            raise FastPathError("observability assigned by an action after public presence changes")
        self._local_sight = True

    def _presence(self, change: PresenceChange) -> None:
        """Φ's agents see each other and nobody outside; pairs outside Φ are untouched."""
        if not change.anyone:
            return  # X is empty: no world's labels change
        if self._local_sight:
            raise FastPathError("a public presence change after observability assigned by actions")
        phi = self._phi
        for agent in change.changed_since(self._phi_was):
            index = self._bit.get(agent)
            phi ^= 1 << (self._index(agent) if index is None else index)
        dropped = self._phi & ~phi
        if dropped:
            for index in _bits(dropped):
                self._group[index] = self._phi_group
        self._changes += 1
        self._phi, self._phi_group, self._phi_was = phi, self._changes, change

    def _plan(self, assignments: frozenset[Assignment]) -> Plan:
        """What X does, worked out once per distinct X (stories repeat their actions):
        whether it assigns `i ◁ j` atoms (named rooms, `tomcli.story.rooms`), obs(X) as a
        bitmask, and its net assignments as the logs to append to."""
        net: dict[GroundAtom, bool] = {}
        for assignment in assignments:
            # `(L ∪ {p | +p ∈ X}) − {p | -p ∈ X}`: -p wins over +p.
            net[assignment.atom] = net.get(assignment.atom, True) and assignment.positive
        sight = any(isinstance(atom, Sees) for atom in net)
        if sight:
            self._assigned_sight()  # refuse before any log is made
        entries: list[tuple[array[int], bytearray, bool]] = []
        for atom, value in net.items():
            log = self._logs.get(atom)
            if log is None:
                log = self._logs[atom] = (array("l"), bytearray())
                if isinstance(atom, Atom):
                    self._note(atom)
            entries.append((log[0], log[1], value))
        plan = (sight, self._mask(obs(assignments)), entries)
        self._plans[assignments] = plan
        return plan

    def _observers(self, actor: str) -> int:
        """`{k | s ⊨ k ◁ i} ∪ {i}` as a bitmask."""
        index = self._bit.get(actor)
        if index is None:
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
        names = [agent for agent in agents if isinstance(agent, str)]
        if not isinstance(literal, (Atom, Sees)) or not is_ground(literal) or len(names) < len(agents):
            return holds(self, 0, formula)
        view = 0
        for agent in names:
            view |= 1 << self._index(agent)
        reflexive = isinstance(literal, Sees) and literal.observer == literal.observed
        return (reflexive or self.value(view, literal)) != negated

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        return frozenset(self._occurs.get((predicate, position), ()))

    def explicit_state(self) -> EpistemicState:
        """Views as worlds, 2^n of them for n agents: from view v, agent k's one successor is
        v ∪ {k}, and v's label holds the atoms true at v.  Small stories only."""
        from tomcli.logic.models import EpistemicModel, EpistemicState  # drawing only: start-up stays short

        views = tuple(range(1 << len(self.agents)))
        sight = (Sees(i, j) for i in self.agents for j in self.agents if i != j)
        atoms = {*self.initial, *self._logs, *sight}
        labels = {view: frozenset(atom for atom in atoms if self.value(view, atom)) for view in views}
        relations = {
            agent: frozenset((view, view | 1 << k) for view in views) for k, agent in enumerate(self.agents)
        }
        return EpistemicState(EpistemicModel(views, relations, labels), 0)

    # The Frame protocol of tomcli.logic.semantics: points are views.
    def successors(self, view: View, agent: str) -> tuple[View]:
        return (view | 1 << self._index(agent),)

    def value(self, view: View, atom: GroundAtom) -> bool:
        log = self._logs.get(atom)
        if log is None or not log[0]:  # never assigned yet (`_plan` makes a log before its first entry)
            if isinstance(atom, Sees):
                return self._sees(atom.observer, atom.observed)
            return self._initially(atom)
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
                        return self._initially(atom)
                    earliest = changes[count - 1] - 1
            if earliest == time:
                return bool(values[entry])
            entry = bisect_right(times, earliest) - 1
            if entry < 0:
                return self._initially(atom)
            time = times[entry]

    # ---------------------------------------------------------------- records (for explanations)
    def unobserved(
        self, atom: GroundAtom, agents: Sequence[str]
    ) -> tuple[list[tuple[int, int]], tuple[int, bool] | None]:
        """The atom's assignments that some of `agents` did not observe, newest first, down to the
        last one they all observed: each as its time and who missed it (bit j: `agents[j]`), and
        that last one's time and value (None if there is none: the atom is as in s0 for them).

        Between two of its flips an agent observes all or nothing, so the assignments since the
        latest flip of any of the agents share who missed them and are taken together, a bisection
        of the log for each such stretch.
        """
        times, values = self._logs.get(atom) or ((), b"")
        flips = [self._flips[self._bit[agent]] if agent in self._bit else () for agent in agents]
        missed: list[tuple[int, int]] = []
        entry = len(times) - 1
        while entry >= 0:
            time = times[entry]
            missing = since = 0  # who missed it, and the time since which that has been so
            for position, changes in enumerate(flips):
                count = bisect_right(changes, time)
                if not count & 1:
                    missing |= 1 << position
                if count and changes[count - 1] > since:
                    since = changes[count - 1]
            if not missing:
                return missed, (time, bool(values[entry]))
            first = bisect_left(times, since, 0, entry)
            if first == entry:  # a stretch of one (the agents' flips are as frequent as the atom's log)
                missed.append((time, missing))
            else:
                missed += [(times[stretch], missing) for stretch in range(entry, first - 1, -1)]
            entry = first - 1
        return missed, None

    # ---------------------------------------------------------------- observability
    def _sees(self, observer: str, observed: str) -> bool:
        if observer == observed:
            return True
        mine, theirs = self._group_of(observer), self._group_of(observed)
        if mine is None and theirs is None:
            return self._initially(Sees(observer, observed))
        return mine == theirs

    def _initially(self, atom: GroundAtom) -> bool:
        """Is the atom true in s0?"""
        if atom in self.initial:
            return True
        if not isinstance(atom, Sees) or atom.observer == atom.observed:
            return False
        room = self._initial_room.get(atom.observer)
        return room is not None and room == self._initial_room.get(atom.observed)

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
            self._phi = sum(1 << self._index(agent) for agent in clique)
            self._phi_was = clique

    def _adopt_initial_groups(self, groups: list[tuple[str, ...]]) -> None:
        """Groups seeing each other in s0, without their `i ◁ j` facts: one is a Φ, as a clique
        of facts is; several (named rooms) are groups -1, -2, … that presence has not changed."""
        for number, group in enumerate(groups, start=1):
            for agent in group:
                self._initial_room[agent] = number
                self._group[self._index(agent)] = -number
        if len(groups) == 1:
            self._group.clear()
            self._phi_group, self._phi, self._phi_was = 0, self._mask(groups[0]), frozenset(groups[0])

    def _mask(self, agents: Iterable[str]) -> int:
        return sum(1 << self._index(agent) for agent in agents)

    def _index(self, agent: str) -> int:
        if agent not in self._bit:
            self.add_agent(agent)
        return self._bit[agent]

    def _note(self, atom: Atom[str]) -> None:
        for position, constant in enumerate(atom.args):
            self._occurs.setdefault((atom.predicate, position), set()).add(constant)
