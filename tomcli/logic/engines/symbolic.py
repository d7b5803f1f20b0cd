"""`SymbolicEngine`: the paper's actions, and doubters, as knowledge structures on BDDs.

In the style of SMCDEL's knowledge structures (a set of variables, a law as a binary decision
diagram, what each agent observes), on the `dd` package.  Two facts make it small:

- Definition 3 decides an action's observers in the actual world, so a world the story can
  reach is fixed by which events happened in it, and `B_i` maps it to one world: the events i
  observed, kept, the others undone (the `ViewEngine`'s view).  A point of evaluation is a
  bitmask of events, and belief never branches.
- A doubter (`tomcli.logic.engines.general.edge_conditioned`) that missed event e considers
  every change e might have been (the event itself, or what `imagined` says), or none; its
  knowledge quantifies over those choices.  Each missed event gets a variable (a few bits: which
  change happened, 0 for none), the law says that a change the doubter considers leaves every
  object in one container at most (`one_place`), and `K_D φ` holds iff `law → φ` is valid, φ's
  atoms built as BDDs over the choices.  The explicit engines build every combination of those
  choices (k^m worlds for m missed placements among k places); here they are variables.

It takes `Action`, `PresenceChange` and `Witnessed`; watching and telling (`supports` says no)
go to the general engine, whose answers these equal (tests/logic/engines/test_symbolic.py).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any, Literal, cast

from tomcli.logic.actions import Action, Assignment, GeneralSpec, PresenceChange, Witnessed, obs
from tomcli.logic.engines import Together, UnsupportedAction, sight_facts
from tomcli.logic.formulas import (
    IN,
    And,
    Atom,
    Believes,
    Formula,
    GroundAtom,
    Iff,
    Implies,
    Not,
    Or,
    Sees,
    in_atom,
)
from tomcli.logic.semantics import holds

if TYPE_CHECKING:
    from tomcli.logic.models import EpistemicState

Mask = int  # a set of events (bit e: the e-th action applied)
Changes = tuple[frozenset[Assignment], ...]  # what an event did (first), and what else it may have done


class SymbolicEngine:
    """A `BeliefEngine` (and `DoubtingEngine`) for the paper's actions, with doubters symbolic."""

    def __init__(self, agents: Iterable[str], facts: Iterable[GroundAtom], together: Together = ()) -> None:
        self.agents: list[str] = list(dict.fromkeys(agents))
        self.initial = frozenset(facts) | frozenset(sight_facts(together))
        self.doubters: frozenset[str] = frozenset()
        self.all_seeing: frozenset[str] = frozenset()
        self.imagined: Callable[[Action | Witnessed], Changes] = lambda _event: ()
        self.max_worlds: int | None = None
        self.past_bound = None  # it builds no worlds, so it never passes the bound
        self._actual: set[GroundAtom] = set(self.initial)  # the actual world's label
        self._changes: list[Changes] = []  # per event
        self._observed: dict[str, Mask] = dict.fromkeys(self.agents, 0)  # the events each agent observed
        self._presence: Mask = 0  # the presence changes: an agent named late observed these
        self._labels: dict[Mask, frozenset[GroundAtom]] = {}
        self._knowing: dict[str, _Knowledge] = {}  # per doubter, until the next event

    # ------------------------------------------------------------------ the BeliefEngine protocol
    def supports(self, action: GeneralSpec) -> bool:
        """Whether the engine follows the action: the paper's, decided in the actual world."""
        return isinstance(action, Action | PresenceChange | Witnessed)

    def add_agent(self, agent: str) -> None:
        """Out of everyone's sight from the start: it observed the presence changes, nothing else."""
        if agent not in self._observed:
            self.agents.append(agent)
            self._observed[agent] = self._presence

    def apply(self, action: GeneralSpec) -> None:
        if not self.supports(action):
            raise UnsupportedAction(f"the symbolic engine does not follow {type(action).__name__} actions")
        presence = isinstance(action, PresenceChange)
        if isinstance(action, PresenceChange):
            action = action.expand(self.agents)
        assert isinstance(action, Action | Witnessed)
        observers = set(self.all_seeing) & set(self.agents)
        if isinstance(action, Witnessed):
            observers |= action.observers & set(self.agents)
        else:
            extra = obs(action.assignments) | {action.actor}
            observers |= {k for k in self.agents if k in extra or Sees(k, action.actor) in self._actual}
        missed = any(d in self._observed and d not in observers for d in self.doubters)
        done = action.assignments
        self._changes.append((done, *(c for c in self.imagined(action) if c != done)) if missed else (done,))
        bit = 1 << (len(self._changes) - 1)
        for agent in observers:
            self._observed[agent] |= bit
        if presence:
            self._presence |= bit
        self._actual = set(action.apply_to(frozenset(self._actual)))
        self._knowing.clear()

    def holds(self, formula: Formula) -> bool:
        return holds(self, (1 << len(self._changes)) - 1, formula)

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        atoms = [*self.initial, *_changed(self._changes)]
        return frozenset(
            atom.args[position]
            for atom in atoms
            if isinstance(atom, Atom) and atom.predicate == predicate and position < len(atom.args)
        )

    def explicit_state(self) -> EpistemicState:
        """The worlds belief reaches from the actual one: each agent's successor is one world."""
        from tomcli.logic.models import EpistemicModel, EpistemicState  # drawing only

        full = (1 << len(self._changes)) - 1
        worlds, queue = {full}, [full]
        while queue:
            mask = queue.pop()
            for agent in self.agents:
                seen = mask & self._observed[agent]
                if seen not in worlds:
                    worlds.add(seen)
                    queue.append(seen)
        points = tuple(sorted(worlds, reverse=True))
        relations = {
            agent: frozenset((w, w & self._observed[agent]) for w in points) for agent in self.agents
        }
        labels = {w: self._label(w) for w in points}
        return EpistemicState(EpistemicModel(points, relations, labels), full)

    # The Frame protocol of tomcli.logic.semantics: points are sets of events that happened.
    def successors(self, mask: Mask, agent: str) -> tuple[Mask]:
        return (mask & self._observed[agent],)

    def value(self, mask: Mask, atom: GroundAtom) -> bool:
        return atom in self._label(mask)

    def _label(self, mask: Mask) -> frozenset[GroundAtom]:
        label = self._labels.get(mask)
        if label is None:
            atoms = set(self.initial)
            for event, changes in enumerate(self._changes):
                if mask >> event & 1:
                    _apply(atoms, changes[0])
            label = self._labels[mask] = frozenset(atoms)
        return label

    # ------------------------------------------------------------------ a doubter's knowledge
    def knows(self, agent: str, formula: Formula) -> bool:
        """`K_a φ`: for a doubter, `law → φ` valid over the choices of the events it missed; for
        anyone else what it believes (its only possibilities are its most plausible ones)."""
        if agent not in self.doubters:
            return self.holds(Believes(agent, formula))
        knowledge = self._knowing.get(agent)
        if knowledge is None:
            knowledge = self._knowing[agent] = _Knowledge(self.initial, self._changes, self._observed, agent)
        return knowledge.knows(formula)


class _Knowledge:
    """A doubter's possibilities as a knowledge structure: a variable per event it missed (which
    change happened, 0 for none), the law, and formulas as BDDs over those variables.  It refers
    to the engine's records, not to the engine, so that its BDDs go before their manager."""

    def __init__(
        self, initial: frozenset[GroundAtom], changes: list[Changes], observed: dict[str, Mask], doubter: str
    ) -> None:
        from dd import bdd as diagrams  # imported when a doubter's knowledge is first asked; nodes are ints

        self.initial, self.changes, self.observed = initial, changes, observed
        self.bdd: Any = diagrams.BDD()  # type: ignore[abstract]  # (`dd` types it so)
        self.seen = observed[doubter]
        free = [e for e in range(len(changes)) if not self.seen >> e & 1]
        self.open = sum(1 << e for e in free)
        self.bits = {e: [f"e{e}_{b}" for b in range(len(changes[e]).bit_length())] for e in free}
        self.bdd.declare(*(name for names in self.bits.values() for name in names))
        self.values: dict[tuple[GroundAtom, Mask, Mask, int], Any] = {}
        self.chosen: dict[tuple[int, int], Any] = {}
        self.touching: dict[int, dict[GroundAtom, list[tuple[int, bool]]]] = {}
        self.law = self._law(free)

    def knows(self, formula: Formula) -> bool:
        """Is `law → φ` valid: no choice the law allows falsifies φ?"""
        bdd = self.bdd
        falsified = bdd.apply("and", self.law, bdd.apply("not", self.evaluate(formula, self.seen, self.open)))
        return bool(falsified == bdd.false)

    def _law(self, free: list[int]) -> Any:
        """Every choice names a change, and a change the doubter considers leaves every object in
        one container at most (`edge_conditioned.one_place`): a change moves only the objects it
        names, so for the others that is what held before it."""
        bdd = self.bdd
        placements = (*self.initial, *_changed(self.changes))
        atoms = [a for a in placements if isinstance(a, Atom) and a.predicate == IN]
        objects, places = sorted({a.args[0] for a in atoms}), sorted({a.args[1] for a in atoms})

        def one_place(where: dict[str, Any]) -> Any:
            """At most one of these places holds the object."""
            placed = bdd.true
            for i, p in enumerate(places):
                for q in places[i + 1 :]:
                    placed = bdd.apply("and", placed, bdd.apply("not", bdd.apply("and", where[p], where[q])))
            return placed

        law = bdd.true
        for event in free:
            changes = self.changes[event]
            for unused in range(len(changes) + 1, 1 << len(self.bits[event])):
                law = bdd.apply("and", law, bdd.apply("not", self.chose(event, unused)))
            before = {
                o: {p: self.value(in_atom(o, p), self.seen, self.open, event) for p in places}
                for o in objects
            }
            held = {o: one_place(before[o]) for o in objects}
            for choice, change in enumerate(changes, start=1):
                moved = {
                    a.atom.args[0] for a in change if isinstance(a.atom, Atom) and a.atom.predicate == IN
                }
                placed = bdd.true
                for o in objects:
                    if o not in moved:
                        placed = bdd.apply("and", placed, held[o])
                        continue
                    after = {}
                    for p in places:
                        assigned = _assigned(change, in_atom(o, p))
                        after[p] = before[o][p] if assigned is None else bdd.true if assigned else bdd.false
                    placed = bdd.apply("and", placed, one_place(after))
                law = bdd.apply("and", law, bdd.apply("->", self.chose(event, choice), placed))
        return law

    def chose(self, event: int, choice: int) -> Any:
        """`the event's choice is choice`."""
        key = (event, choice)
        found = self.chosen.get(key)
        if found is None:
            cube = {name: bool(choice >> b & 1) for b, name in enumerate(self.bits[event])}
            found = self.chosen[key] = self.bdd.cube(cube)
        return found

    def value(self, atom: GroundAtom, on: Mask, open_: Mask, upto: int) -> Any:
        """The atom after the events before `upto`: those of `on` as they happened, those of
        `open_` as their variables choose (from its value one event earlier, kept)."""
        key = (atom, on, open_, upto)
        found = self.values.get(key)
        if found is not None:
            return found
        bdd = self.bdd
        start = upto
        while start and (atom, on, open_, start) not in self.values:
            start -= 1
        found = self.values.get((atom, on, open_, start)) if start else None
        if found is None:
            found = bdd.true if atom in self.initial else bdd.false
        for event in range(start, upto):
            if on >> event & 1:
                assigned = _assigned(self.changes[event][0], atom)
                found = found if assigned is None else bdd.true if assigned else bdd.false
            elif open_ >> event & 1:
                for choice, made in self._touching(event).get(atom, ()):
                    found = bdd.ite(self.chose(event, choice), bdd.true if made else bdd.false, found)
            self.values[atom, on, open_, event + 1] = found
        return found

    def _touching(self, event: int) -> dict[GroundAtom, list[tuple[int, bool]]]:
        """Per atom, the choices of the event that assign it, and what they make it."""
        found = self.touching.get(event)
        if found is None:
            found = self.touching[event] = {}
            for choice, change in enumerate(self.changes[event], start=1):
                for atom in {a.atom for a in change}:
                    made = _assigned(change, atom)
                    assert made is not None
                    found.setdefault(atom, []).append((choice, made))
        return found

    def evaluate(self, formula: Formula, on: Mask, open_: Mask) -> Any:
        """The formula at the worlds whose events are `on`, and `open_` as chosen, as a BDD."""
        if isinstance(formula, Atom | Sees):
            return self.value(cast(GroundAtom, formula), on, open_, len(self.changes))
        if isinstance(formula, Believes):
            mask = self.observed[str(formula.agent)]
            return self.evaluate(formula.operand, on & mask, open_ & mask)
        if isinstance(formula, Not):
            return self.bdd.apply("not", self.evaluate(formula.operand, on, open_))
        if isinstance(formula, And | Or | Implies | Iff):
            left, right = self.evaluate(formula.left, on, open_), self.evaluate(formula.right, on, open_)
            return self.bdd.apply(_OPERATORS[type(formula)], left, right)
        raise TypeError(f"cannot evaluate {formula!r}")


_OPERATORS: dict[type, Literal["and", "or", "->", "<->"]] = {And: "and", Or: "or", Implies: "->", Iff: "<->"}


def _changed(changes: list[Changes]) -> list[GroundAtom]:
    """Every atom some change (done or imagined) assigns."""
    return [a.atom for options in changes for change in options for a in change]


def _assigned(change: frozenset[Assignment], atom: GroundAtom) -> bool | None:
    """What the change makes the atom, as `Assigning.apply_to` does (None: it leaves it as it is)."""
    made = {assignment.positive for assignment in change if assignment.atom == atom}
    return None if not made else False not in made


def _apply(atoms: set[GroundAtom], change: frozenset[Assignment]) -> None:
    atoms |= {a.atom for a in change if a.positive}
    atoms -= {a.atom for a in change if not a.positive}
