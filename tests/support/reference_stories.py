"""Random stories told three ways (the story language, ToMi's wording, Hi-ToM's) and to the
independent reference of `tests.support.reference`, with questions of belief depth 0-4.

A story is planned from hypothesis-drawn integers against a simulation of reality (who is in
which room, where each object is), so that every sentence is one a benchmark writer could
write; the reference is told the same events as the paper's actions while they are planned.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hypothesis import strategies as st

from tests.support.reference import Story

AGENTS = ("Ava", "Ben", "Cleo", "Dan")
OBJECTS = ("apple", "lime")
CONTAINERS = {"garage": ("red_box", "blue_crate", "green_bin"), "cellar": ("red_jar", "blue_tub")}
DISTRACTIONS = ("{agent} likes the {thing}.", "{agent} hates the {thing}.")


@dataclass
class Planned:
    """A story planned: its sentences in one wording, the reference told it, and who was named."""

    wording: str  # "story" (the story language's one room), "tomi" or "hitom" (named rooms)
    reference: Story
    lines: list[str] = field(default_factory=list)
    named: list[str] = field(default_factory=list)  # agents, in the order the story names them
    objects: list[str] = field(default_factory=list)  # objects placed so far

    def room_of(self, agent: str) -> str | None:
        return self.reference.room.get(agent)

    def here(self, room: str) -> list[str]:
        return [a for a in AGENTS if self.reference.room.get(a) == room]

    def _name(self, *agents: str) -> None:
        self.named.extend(a for a in agents if a not in self.named)

    def enter(self, agents: list[str], room: str) -> None:
        self._name(*agents)
        if self.wording == "story":
            self.lines += [f"{a} enters the room." for a in agents]
        else:
            self.lines.append(f"{_listed(agents)} entered the {room}.")
        for agent in agents:
            self.reference.enter(agent, room)

    def leave(self, agent: str) -> None:
        room = self.reference.room[agent]
        self.lines.append(
            f"{agent} leaves the room." if self.wording == "story" else f"{agent} exited the {room}."
        )
        self.reference.leave(agent)

    def place(self, agent: str, obj: str, container: str) -> None:
        """A new object: put by the agent (the story language) or narrated (the benchmarks)."""
        self.objects.append(obj)
        if self.wording == "story":
            self.lines.append(f"{agent} puts the {obj} in the {container}.")
            self.reference.put(agent, obj, container)
        else:
            self.lines.append(f"The {obj} is in the {container}.")
            self.reference.narrate(obj, container)

    def move(self, agent: str, obj: str, container: str) -> None:
        verb = "moves" if self.wording == "story" else "moved"
        self.lines.append(f"{agent} {verb} the {obj} to the {container}.")
        self.reference.move(agent, obj, container)

    def idle(self, agent: str, which: int) -> None:
        """A sentence that changes no belief, in the benchmark's own words."""
        if self.wording == "hitom" and which % 2:
            self.lines.append(
                f"{agent} made no movements and stayed in the {self.room_of(agent)} for 1 minute."
            )
        elif self.wording != "story":
            thing = (*OBJECTS, "tangerine")[which % 3]
            self.lines.append(DISTRACTIONS[which % 2].format(agent=agent, thing=thing))


def _listed(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def plan(wording: str, open_containers: bool, draws: list[tuple[int, int, int]]) -> Planned:
    """The events the draws pick, each valid where it stands (a draw with nothing to do is skipped).

    ToMi's and the story language's stories keep to one room; Hi-ToM's go from room to room,
    everyone who was in a room moving to the next one together, as its chapters do.
    """
    story = Planned(wording, Story(AGENTS, open_containers))
    rooms = ["garage", "cellar"] if wording == "hitom" else ["garage"]
    room = rooms[0]
    for kind, first, second in draws:
        inside, outside = story.here(room), [a for a in AGENTS if story.room_of(a) != room]
        if kind == 0 or not inside:
            if outside:
                many = wording == "hitom" and first % 3 == 0
                story.enter(outside if many else [outside[first % len(outside)]], room)
            continue
        actor = inside[first % len(inside)]
        boxes = CONTAINERS[room]
        placed = [o for o in story.objects if story.reference.home[story.reference.where[o]] == room]
        if kind == 1:
            story.leave(actor)
        elif kind == 2 and len(story.objects) < len(OBJECTS):
            story.place(actor, next(o for o in OBJECTS if o not in story.objects), boxes[second % len(boxes)])
        elif kind == 3 and placed:
            obj = placed[second % len(placed)]
            targets = [b for b in boxes if b != story.reference.where[obj]]
            story.move(actor, obj, targets[second % len(targets)])
        elif kind == 4:
            story.idle(actor, second)
        elif kind == 5 and len(rooms) > 1:  # Hi-ToM's next chapter: those in the room go on together
            room = rooms[1 - rooms.index(room)]
            story.enter(inside, room)
    return story


draws = st.lists(st.tuples(st.integers(0, 5), st.integers(0, 9), st.integers(0, 9)), min_size=3, max_size=18)
chains = st.lists(st.integers(0, 9), max_size=4)


@dataclass(frozen=True)
class Question:
    """A question in one wording, the chain of believers it asks about, and what it asks."""

    text: str
    chain: tuple[str, ...]
    obj: str
    container: str = ""  # a yes/no question's container
    first: bool = False  # `Where was the O at the beginning?`


def question(wording: str, story: Planned, picks: list[int], which: int) -> Question | None:
    """A depth-`len(picks)` question about a chain of named agents and a placed object, or None."""
    if not story.objects or (picks and not story.named):
        return None
    chain = tuple(story.named[k % len(story.named)] for k in picks)
    obj = story.objects[which % len(story.objects)]
    if not chain and which % 4 == 3:
        return Question(f"Where was the {obj} at the beginning?", chain, obj, first=True)
    if wording == "story" and which % 3 == 2:
        container = sorted(story.reference.home)[which % len(story.reference.home)]
        if not chain:
            return Question(f"Is the {obj} in the {container}?", chain, obj, container)
        text = f"Does {_thinking(chain, 'think', ' that ')} the {obj} is in the {container}?"
        return Question(text, chain, obj, container)
    return Question(_where(wording, chain, obj, which), chain, obj)


def _thinking(chain: tuple[str, ...], verb: str, joint: str) -> str:
    """`A think that B thinks that C thinks`: the first believer's verb is `verb`."""
    return joint.join(f"{a} {verb if i == 0 else 'thinks'}" for i, a in enumerate(chain))


def _where(wording: str, chain: tuple[str, ...], obj: str, which: int) -> str:
    """`Where …?` as the wording asks it: ToMi's looking and searching, Hi-ToM's thinking."""
    if not chain:
        return f"Where is the {obj}{' really' if wording != 'story' else ''}?"
    if wording == "tomi" and len(chain) == 1 and which % 2:
        return f"Where will {chain[0]} look for the {obj}?"
    if wording == "tomi" and len(chain) == 2 and which % 2:
        return f"Where does {chain[0]} think that {chain[1]} searches for the {obj}?"
    if wording == "hitom":
        verb = "really think" if len(chain) == 1 else "think"
        return f"Where does {_thinking(chain, verb, ' ')} the {obj} is?"
    return f"Where does {_thinking(chain, 'think', ' that ')} the {obj} is?"


def expected(story: Planned, asked: Question) -> bool | set[str]:
    """The reference's answer: yes/no, or the set of containers."""
    if asked.first:
        return {story.reference.first[asked.obj]}
    if asked.container:
        return story.reference.believes_in(asked.chain, asked.obj, asked.container)
    return story.reference.where_believed(asked.chain, asked.obj)
