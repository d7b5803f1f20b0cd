"""How each world of the general engine came about: the events of the action models on its path.

The product update (Definition 3, and its generalisations in `edge_conditioned.py`) makes
each new world a pair (w, e) of an old world w and an event e of the action model.  The
general engine keeps that pair on the new world's label, the atoms true there, as a linked
`Record`: the step (the action's index among the story's actions), the event, and w's
record.  "Nothing happened" is not recorded, so a world that missed an action keeps its
record as it was, and a step a world's record lacks is one that world missed.

A `Traced` label is a frozenset: equal to and hashed as its atoms, whatever its record, so
bisimulation contraction, which keeps one world of each class of bisimilar worlds, is
untouched and keeps that world's record.  That record is one way the world came about,
exactly (its label is s0 changed by the assignments of the events on it), and bisimilar
worlds satisfy the same formulas: any member's record explains the class's answers.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from tomcli.logic.actions import Assignment
from tomcli.logic.formulas import Formula, GroundAtom
from tomcli.logic.models import Label, World
from tomcli.logic.plausibility import PlausibilityModel
from tomcli.logic.semantics import holds


@dataclass(frozen=True, slots=True)
class Done:
    """The event "it happened" of `i:X`, a presence change, a watch or a narrated fact (Definition 3's c2)."""


DONE = Done()


@dataclass(frozen=True, slots=True)
class Said:
    """An event of a telling's action model: `claim` was said and `accepting` believed it; if
    `hidden`, a change the hearers missed (`repair`) made it true."""

    claim: Formula
    repair: frozenset[Assignment]
    accepting: frozenset[str]
    hidden: bool


Event = Done | Said


@dataclass(frozen=True, slots=True)
class Happening:
    """The event of the `step`-th action that some worlds took (one for all the worlds of a copy)."""

    step: int
    event: Event


Record = tuple[Happening, "Record | None"]  # a world's last happening, and the record of the world before


class Traced(frozenset[GroundAtom]):
    """A label that also keeps its world's `Record` (None: nothing recorded happened there)."""

    __slots__ = ("record",)
    record: Record | None


def copies(
    labels: Iterable[Label], step: int, event: Event, change: Iterable[Assignment] = ()
) -> list[Label]:
    """The labels of the worlds (w, event) made at `step` from worlds w so labelled: each changed by
    the event's assignments (`Action.apply_to`), as a `Traced` that records the event."""
    added = {a.atom for a in change if a.positive}
    removed = {a.atom for a in change if not a.positive}
    happening = Happening(step, event)
    made: list[Label] = []
    for label in labels:
        atoms = set(label)
        atoms |= added
        atoms -= removed
        copy = Traced(atoms)
        copy.record = (happening, label.record if isinstance(label, Traced) else None)
        made.append(copy)
    return made


def record_of(label: Label) -> Record | None:
    return label.record if isinstance(label, Traced) else None


def events(label: Label) -> dict[int, Event]:
    """The events on a world's path by step; a step missing is one where nothing happened there."""
    found: dict[int, Event] = {}
    record = record_of(label)
    while record is not None:
        happening, record = record
        found[happening.step] = happening.event
    return found


def deciding_path(
    model: PlausibilityModel, actual: World, believers: Sequence[str], formula: Formula
) -> tuple[World, ...]:
    """The worlds `B_i1 … B_ik formula` passes through, from the actual world to one it is asked at.

    Each `B_i` goes to i's most plausible worlds.  The world chosen at the end decides the
    answer: one where `formula` fails if there is one (the answer is no), else the first found.
    """
    levels: list[dict[World, World]] = [{actual: actual}]  # per level: each world and one world before it
    for agent in believers:
        level: dict[World, World] = {}
        for world in levels[-1]:
            for successor in model.successors(world, agent):
                level.setdefault(successor, world)
        levels.append(level)
    ends = list(levels[-1])
    world = next((w for w in ends if not holds(model, w, formula)), ends[0])
    path = [world]
    for level in reversed(levels[1:]):
        world = level[world]
        path.append(world)
    return tuple(reversed(path))
