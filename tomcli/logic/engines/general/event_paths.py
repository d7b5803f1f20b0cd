"""The events on the path a belief chain follows through the general engine's worlds (for Why).

`B_i1 … B_ik φ` goes from the actual world w_0 to each `B_i`'s most plausible worlds;
`histories.deciding_path` picks w_0 … w_k, and each world's record (`histories`) says which
event of each action model made it.  Contraction keeps one record for a class of bisimilar
worlds, and those may have come about differently (a move to where the object already was, or
none; a move seen, or missed and then believed from a telling).  So the events are re-derived
along the path as Definition 3 (edge-conditioned) gives them — w_j has an action's event iff
w_{j-1} has it and i_j observed it there — and a telling's from w_j's record, made true by a
missed change or not, whichever gives w_j's label (where things are); a world for which
neither does keeps its record as it is.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from itertools import product

from tomcli.logic.actions import (
    Action,
    Assignment,
    GeneralSpec,
    PresenceChange,
    Tell,
    WatchAction,
    Witnessed,
    obs,
    sight_set,
)
from tomcli.logic.engines.general.histories import Done, Event, Said, deciding_path, events
from tomcli.logic.formulas import Atom, Formula, GroundAtom, Sees
from tomcli.logic.plausibility import PlausibilityModel

MAX_FLIPS = 8  # tellings on a path whose "made true" may be re-decided (2**8 tries at most)
Taken = dict[int, Event]  # a world's events by step; a step missing is one where nothing happened


class Steps:
    """A story's actions, indexed once for an explanation: what each changes, who sees whom."""

    def __init__(self, actions: Sequence[GeneralSpec], agents: Iterable[str], initial: Iterable[GroundAtom]):
        self.actions = actions
        self.agents = frozenset(agents)
        self.initial = frozenset(initial)
        self.watched_from: dict[tuple[str, str], int] = {}  # each watched pair, from its first watch
        for step, spec in enumerate(actions):
            if isinstance(spec, WatchAction):
                for a in spec.action.assignments:
                    if isinstance(a.atom, Sees):
                        self.watched_from.setdefault((a.atom.observer, a.atom.observed), step)
        self._logs: dict[Sees[str], list[int]] = {}

    def actor(self, step: int) -> str | None:
        spec = self.actions[step]
        if isinstance(spec, WatchAction):
            return spec.action.actor
        if isinstance(spec, Tell):
            return spec.speaker
        return spec.actor if isinstance(spec, (Action, PresenceChange)) else None

    def places(self, step: int, event: Event | None) -> Iterable[Assignment]:
        """The assignments to where things are that the event a world took at `step` made there."""
        if isinstance(event, Said):
            return event.repair if event.hidden else ()
        spec = self.actions[step]
        if not isinstance(event, Done) or not isinstance(spec, (Action, Witnessed)):
            return ()
        return (a for a in spec.assignments if isinstance(a.atom, Atom))

    def assigns(self, step: int, atom: GroundAtom) -> bool:
        """Whether the action's "it happened" event assigns the atom."""
        spec = self.actions[step]
        return isinstance(spec, (Action, Witnessed)) and any(a.atom == atom for a in spec.assignments)

    def sight(self, step: int, atom: Sees[str]) -> bool | None:
        """The value the action's "it happened" event gives `i ◁ j` (None: it leaves it alone)."""
        return sight_set(self.actions[step], atom)

    def last_sight(self, atom: Sees[str], before: int, taken: Taken) -> tuple[int, bool] | None:
        """The last step before `before` that a world (its events `taken`) took and that set `atom`."""
        log = self._sight_log(atom)
        for step in reversed(log[: bisect_left(log, before)]):
            if step in taken:
                value = self.sight(step, atom)
                assert value is not None
                return step, value
        return None

    def sight_since(self, atom: Sees[str], before: int, taken: Taken) -> tuple[int, bool] | None:
        """As `last_sight`, but the first of the last run of steps that set `atom` to that value: the one
        that changed it (a presence change sets every pair again, so the last is seldom the one)."""
        found: tuple[int, bool] | None = None
        log = self._sight_log(atom)
        for step in reversed(log[: bisect_left(log, before)]):
            if step in taken:
                value = self.sight(step, atom)
                assert value is not None
                if found is not None and value != found[1]:
                    break
                found = step, value
        return found

    def _sight_log(self, atom: Sees[str]) -> list[int]:
        """The steps that set `atom`, in order (worked out once per atom)."""
        log = self._logs.get(atom)
        if log is None:
            log = self._logs[atom] = [s for s in range(len(self.actions)) if self.sight(s, atom) is not None]
        return log

    def watched(self, step: int, agent: str, actor: str | None) -> bool:
        """Whether `agent ◁ actor` was edge-conditioned (set by a watch) when `step` was made."""
        return actor is not None and self.watched_from.get((agent, actor), step) < step

    def observers_fixed(self, step: int, agent: str) -> bool | None:
        """Whether `agent` observes `step` whatever it sees (True), never (False), or by sight (None)."""
        spec = self.actions[step]
        if isinstance(spec, Witnessed):
            return agent in spec.observers
        actor = self.actor(step)
        if agent == actor:
            return True
        if isinstance(spec, WatchAction) and spec.secret:
            return False
        if isinstance(spec, PresenceChange):  # obs(X): everyone, unless nobody is left in the room
            return True if spec.present else None
        if isinstance(spec, Action) and agent in obs(spec.assignments):
            return True
        return None


@dataclass
class EventPath:
    """The worlds w_0 … w_k a chain follows, each with its events, and what made them."""

    steps: Steps
    believers: tuple[str, ...]
    taken: list[Taken]  # per world w_0 … w_k

    def deciding(self, step: int, j: int) -> int:
        """The world whose sight decides whether i_j observed `step` at w_{j-1}: w_{j-1} for a watched
        pair (edge-conditioned), else the actual world (Definition 3)."""
        watched = self.steps.watched(step, self.believers[j - 1], self.steps.actor(step))
        return j - 1 if watched else 0

    def observes(self, step: int, j: int) -> bool:
        """Whether i_j observes the action at `step` in w_{j-1}."""
        agent = self.believers[j - 1]
        fixed = self.steps.observers_fixed(step, agent)
        actor = self.steps.actor(step)
        if fixed is not None or actor is None:
            return bool(fixed)
        sight = Sees(agent, actor)
        found = self.steps.last_sight(sight, step, self.taken[self.deciding(step, j)])
        return found[1] if found else sight in self.steps.initial

    def first_to_miss(self, step: int) -> int:
        """The first j with the event at w_{j-1} and not at w_j: i_j missed it, as w_{j-1} has it."""
        return next(
            j for j in range(1, len(self.taken)) if step in self.taken[j - 1] and step not in self.taken[j]
        )

    def rederive(self, places: Sequence[frozenset[GroundAtom]]) -> None:
        """The events of w_1 … w_k as Definition 3 gives them, checked against where things are there."""
        for j in range(1, len(self.taken)):
            recorded = self.taken[j]
            derived: Taken = {}
            for step, spec in enumerate(self.steps.actions):
                if isinstance(spec, Tell):
                    if step in recorded:
                        derived[step] = recorded[step]
                elif step in self.taken[j - 1] and self.observes(step, j):
                    derived[step] = self.taken[j - 1][step]
            if self._places(derived) == places[j]:
                self.taken[j] = derived
                continue
            tellings = [s for s, event in derived.items() if isinstance(event, Said) and event.repair]
            if len(tellings) > MAX_FLIPS:
                continue
            for flips in product((False, True), repeat=len(tellings)):
                candidate = dict(derived)
                for step, flip in zip(tellings, flips, strict=True):
                    said = derived[step]
                    assert isinstance(said, Said)
                    candidate[step] = replace(said, hidden=said.hidden != flip)
                if self._places(candidate) == places[j]:
                    self.taken[j] = candidate
                    break

    def _places(self, taken: Taken) -> frozenset[GroundAtom]:
        """Where things are after s0 changed by these events, in order."""
        atoms: set[GroundAtom] = {atom for atom in self.steps.initial if isinstance(atom, Atom)}
        for step in sorted(taken):
            for a in self.steps.places(step, taken[step]):
                if a.positive:
                    atoms.add(a.atom)
                else:
                    atoms.discard(a.atom)
        return frozenset(atoms)


def event_path(
    model: PlausibilityModel, actual: int, believers: Sequence[str], formula: Formula, steps: Steps
) -> EventPath:
    """The path `B_i1 … B_ik formula` follows from the actual world, with its events re-derived."""
    worlds = deciding_path(model, actual, believers, formula)
    path = EventPath(steps, tuple(believers), [events(model.labels[w]) for w in worlds])
    path.rederive([frozenset(a for a in model.labels[w] if isinstance(a, Atom)) for w in worlds])
    return path
