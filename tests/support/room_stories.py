"""Random stories with named rooms and their actions worked out by hand, applied to the
literal Definition 3 of `tests.support.literal_del` (differential tests of rooms and of Why)."""

from __future__ import annotations

from hypothesis import strategies as st

from tests.support.literal_del import State, sees

ROOMS = ("hall", "den")
AGENTS = ("A", "B", "C")
OBJECTS = ("cube", "ball")
PLACED = {"box": "hall", "bin": "hall", "jar": "den"}
SETUP = [
    "The cube is in the box.",
    "The ball is in the jar.",
    "The box is in the hall.",
    "The bin is in the hall.",
    "The jar is in the den.",
]


class Literal:
    """The same story, with its actions worked out here and applied by tests/literal_del.py."""

    def __init__(self, open_containers: bool) -> None:
        facts = frozenset({("In", "cube", "box"), ("In", "ball", "jar")})
        self.state = State.single(AGENTS, facts)
        self.open = open_containers
        self.room: dict[str, str] = {}
        self.location = {"cube": "box", "ball": "jar"}

    def here(self, room: str) -> list[str]:
        return [k for k, r in self.room.items() if r == room]

    def enter(self, agent: str, room: str) -> None:
        self.room[agent] = room
        present = self.here(room)
        changes = {(True, sees(j, k)) for j in present for k in present if j != k}
        self.state = self.state.update(agent, frozenset(changes))
        if self.open:
            self.look(agent, [c for c, r in PLACED.items() if r == room])

    def leave(self, agent: str) -> None:
        others = [k for k in self.here(self.room.pop(agent)) if k != agent]
        changes = {(False, sees(agent, k)) for k in others} | {(False, sees(k, agent)) for k in others}
        self.state = self.state.update(agent, frozenset(changes))

    def look(self, agent: str, containers: list[str]) -> None:
        changes = {(self.location.get(o) == c, ("In", o, c)) for o in OBJECTS for c in containers}
        for o in OBJECTS:
            if self.location.get(o) in containers:
                changes |= {(False, ("In", o, x)) for x in PLACED if x != self.location[o]}
        if changes:
            self.state = self.state.update(agent, frozenset(changes))

    def move(self, agent: str, obj: str, target: str) -> None:
        self.state = self.state.update(agent, frozenset({(False, ("In", obj, x)) for x in PLACED}))
        self.state = self.state.update(agent, frozenset({(True, ("In", obj, target))}))
        self.location[obj] = target


events = st.lists(st.tuples(st.integers(0, 2), st.integers(0, 5), st.integers(0, 5)), max_size=14)


def plan(draws, literal: Literal) -> list[str]:
    """Sentences the story accepts, applied to the literal model as they are planned."""
    lines = []
    for who, what, which in draws:
        agent = AGENTS[who]
        room = literal.room.get(agent)
        if room is None:
            room = ROOMS[what % 2]
            lines.append(f"{agent} entered the {room}.")
            literal.enter(agent, room)
            continue
        here = [c for c, r in PLACED.items() if r == room]
        movable = [o for o in OBJECTS if literal.location.get(o) in here]
        if what < 2:
            lines.append(f"{agent} exited the {room}.")
            literal.leave(agent)
        elif what == 5:
            elsewhere = ROOMS[1 - ROOMS.index(room)]
            lines.append(f"{agent} entered the {elsewhere}.")
            literal.leave(agent)
            literal.enter(agent, elsewhere)
        elif what < 4 and movable:
            obj = movable[which % len(movable)]
            target = here[which % len(here)]
            lines.append(f"{agent} moved the {obj} to the {target}.")
            literal.move(agent, obj, target)
        else:
            container = here[which % len(here)]
            lines.append(f"{agent} looked in the {container}.")
            literal.look(agent, [container])
    return lines


CHAINS = [(), ("A",), ("B",), ("A", "B"), ("B", "C"), ("C", "A", "B"), ("A", "C", "B", "A")]
