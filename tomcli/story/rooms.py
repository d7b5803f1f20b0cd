"""Named rooms, who sees whom in them, and what an agent sees when containers are open.

The paper has one room, `the room`, whose changes of presence are public (Section 5.1,
`PresenceChange`).  A story that names its rooms (`Aria entered the front_yard.`) puts
each agent in at most one room, and agents in the same room see each other.  Entering or
leaving is then the agent's own action `i:X` in Definition 3's format, whose X assigns
only observability atoms of that room:

    i enters r    i: {+j◁k | j, k ∈ Φ_r}              (Φ_r: the agents in r, after i entered)
    i leaves r    i: {−i◁k, −k◁i | k ∈ Φ_r − {i}}     (Φ_r: the agents in r, before i left)
                     ∪ {+j◁k | j, k ∈ Φ_r − {i}}

Its observers `{k | s ⊨ k ◁ i} ∪ obs(X)` are exactly Φ_r: the agents in that room and i
itself.  Agents elsewhere do not observe it and keep believing that nothing happened.

Open containers (ToMi, ToM-bAbI, Hi-ToM): whoever enters a room sees where the objects
in it are.  That is the entering agent's action

    i: {±In(o, c) | c a container in r, o a known object, as reality has it}
       ∪ {−In(o, x) | o seen in a container of r, x any other container}

whose assignments re-assert the true `In` facts, observed (by Definition 3) by whoever
sees i.  `X looked in the C.` is the same action for the one container C.  A narrated
fact mid-story is `Witnessed` by the agents in the room where its container is.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from tomcli.logic.actions import Action, Assignment, Witnessed
from tomcli.logic.formulas import Sees, in_atom

UNNAMED = "room"  # `the room`, or no room at all: the paper's single room


def entering(agent: str, occupants: Iterable[str]) -> Action:
    """`i: {+j◁k | j, k ∈ Φ_r}`: i and the room's agents start seeing each other.

    The pairs without i change nothing in the actual world, but i now sees that the
    others see each other: without them, where observers are decided world by world
    (`tomcli.logic.engines.general.edge_conditioned`), i would doubt that earlier arrivals see
    each other.
    """
    present = set(occupants) | {agent}
    return Action(agent, frozenset(Assignment(Sees(j, k), True) for j in present for k in present if j != k))


def leaving(agent: str, occupants: Iterable[str]) -> Action:
    """`i: {−i◁k, −k◁i | k ∈ Φ_r − {i}} ∪ {+j◁k | j, k ∈ Φ_r − {i}}`: i and the room's agents
    stop seeing each other, and those who stay see each other, as Section 5.1 has it for the
    new Φ_r: one who had looked away sees the others again, as after an entering."""
    others = [k for k in occupants if k != agent]
    assignments = {Assignment(Sees(agent, k), False) for k in others}
    assignments |= {Assignment(Sees(k, agent), False) for k in others}
    assignments |= {Assignment(Sees(j, k), True) for j in others for k in others if j != k}
    return Action(agent, frozenset(assignments))


def seeing(
    containers: Iterable[str],
    location: Mapping[str, str],
    objects: Iterable[str],
    every_container: Iterable[str],
) -> frozenset[Assignment]:
    """The true `In` facts one learns by looking into `containers` (see the module docstring)."""
    looked = set(containers)
    every = set(every_container) | looked
    assignments = {
        Assignment(in_atom(obj, container), location.get(obj) == container)
        for obj in objects
        for container in looked
    }
    for obj in objects:
        if location.get(obj) in looked:
            assignments |= {Assignment(in_atom(obj, x), False) for x in every if x != location[obj]}
    return frozenset(assignments)


def narrated(obj: str, container: str, every_container: Iterable[str], witnesses: Iterable[str]) -> Witnessed:
    """`The o is in the c.` mid-story: `{+In(o, c)} ∪ {−In(o, x) | x ≠ c}`, seen by `witnesses`."""
    assignments = {Assignment(in_atom(obj, container), True)}
    assignments |= {Assignment(in_atom(obj, x), False) for x in every_container if x != container}
    return Witnessed(frozenset(assignments), frozenset(witnesses))


@dataclass
class Rooms:
    """Where agents and containers are, in a story with named rooms.

    A container's room is fixed once the story shows it: `The c is in the r.`, or an
    agent in r using c.  A fact narrated about a container not yet placed is observed by
    the agents of a *guessed* room (the most recently entered room someone is still in);
    when a later sentence places the container elsewhere, `Story` re-reads the story
    with that knowledge, since containers do not move.
    """

    named: bool | None = None  # None until the story first speaks of a room
    known: set[str] = field(default_factory=set)  # room names, as the story spells them
    agent_room: dict[str, str] = field(default_factory=dict)
    container_room: dict[str, str] = field(default_factory=dict)  # placements the story showed
    guessed: dict[str, str] = field(default_factory=dict)  # placements only guessed
    entered: list[str] = field(default_factory=list)  # rooms, in the order agents entered them
    left: dict[str, str] = field(default_factory=dict)  # the room each agent last left: it comes back there

    def occupants(self, room: str) -> frozenset[str]:
        return frozenset(agent for agent, here in self.agent_room.items() if here == room)

    def room_of(self, container: str) -> str | None:
        return self.container_room.get(container) or self.guessed.get(container)

    def containers_in(self, room: str, containers: Iterable[str]) -> list[str]:
        return sorted(c for c in containers if self.room_of(c) == room)

    def enter(self, agent: str, room: str) -> None:
        self.leave(agent)
        self.agent_room[agent] = room
        self.entered.append(room)

    def leave(self, agent: str) -> None:
        if agent in self.agent_room:
            self.left[agent] = self.agent_room.pop(agent)

    def likely_room(self) -> str | None:
        """Where the story's attention is: the last room entered that someone is still in."""
        occupied = set(self.agent_room.values())
        for room in reversed(self.entered):
            if room in occupied:
                return room
        return self.entered[-1] if self.entered else None
