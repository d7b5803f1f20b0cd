"""Held-out-style stories: ToMi- and Hi-ToM-like plots in wordings of our own, with the oracle.

The benchmarks' shared copies use a few templates (`X entered the R.`, `X moved the O to the
C.`, `X exited the R.`); other generators and other hands write the same plots otherwise.  This
module plans a story against `tests.support.reference` (the paper's semantics written without
tomcli) and writes each event in a wording drawn from its own catalogue below, none of them
copied from the shared files: other verbs and tenses, `went out`, `walked into`, distractors,
private and public tellings and lies, containers with adjectives (`the green drawer`, `the
red_box`), 2-5 agents, and questions of belief order 0-4 in several phrasings.

Tellings are beyond the reference, so it is told nothing of them; an answer is compared only
where no telling can reach it: the reality and the beginning, and chains whose first believer
saw no telling (Definition 3: an agent who does not observe an action keeps the copy of the
state where it did not happen, and everything it believes about the others is read there).

`tell(story)` feeds a planned story to tomcli as `tom eval` does (open containers) and sorts
each wording into read, refused or misread.
"""

from __future__ import annotations

import random
import re
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import cast

from tests.support.reference import Story
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.story.session import Session

NAMES = ("Mira", "Tomas", "Priya", "Jonah", "Ingrid", "Kofi", "Lena", "Ravi")
ROOMS = ("pantry", "sunroom", "laundry_room", "workshop")
HUES = ("green", "red", "yellow", "wooden", "small")
VESSELS = ("drawer", "box", "basket", "tin", "suitcase", "cupboard")
OBJECTS = ("scarf", "pear", "key", "spoon", "mitten", "coin", "silver coin", "blue_mitten")
ASIDES = ("pear", "weather", "cat", "coffee")

# Each wording: a name for the report and a template over the event's fields.  `{a}` the actor,
# `{b}` a hearer, `{o}` the object, `{c}` the target container, `{s}` the source, `{r}` the room.
ENTER = {
    "entered the R": "{a} entered the {r}.",
    "walked into the R": "{a} walked into the {r}.",
    "went into the R": "{a} went into the {r}.",
    "came into the R": "{a} came into the {r}.",
    "stepped into the R": "{a} stepped into the {r}.",
    "walks into the R": "{a} walks into the {r}.",
    "arrived in the R": "{a} arrived in the {r}.",
    "went back into the R": "{a} went back into the {r}.",
    "returned to the R": "{a} returned to the {r}.",
    "has entered the R": "{a} has entered the {r}.",
    "made her way into the R": "{a} made their way into the {r}.",
}
GROUP_ENTER = {
    "A and B entered the R": "{a} entered the {r}.",
    "A and B walked into the R": "{a} walked into the {r}.",
    "A and B are in the R": "{a} are in the {r}.",
}
LEAVE = {
    "exited the R": "{a} exited the {r}.",
    "left the R": "{a} left the {r}.",
    "left the room": "{a} left the room.",
    "went out": "{a} went out.",
    "exited": "{a} exited.",
    "walked out of the R": "{a} walked out of the {r}.",
    "went out of the R": "{a} went out of the {r}.",
    "leaves the R": "{a} leaves the {r}.",
    "made her way out of the R": "{a} made their way out of the {r}.",
}
GROUP_LEAVE = {
    "A and B left the R": "{a} left the {r}.",
    "A and B walked out of the R": "{a} walked out of the {r}.",
}
ROOM_TO_ROOM = {  # `{t}` the room gone to
    "left the R and went into the S": "{a} left the {r} and went into the {t}.",
    "went from the R to the S": "{a} went from the {r} to the {t}.",
    "left the R, then entered the S": "{a} left the {r}, then entered the {t}.",
}
MOVE_LEAVE = {
    "moved O to C and left the R": "{a} moved the {o} to the {c} and left the {r}.",
    "put O in C and then exited the R": "{a} put the {o} in the {c} and then exited the {r}.",
}
MOVE = {
    "moved O to C": "{a} moved the {o} to the {c}.",
    "moved O into C": "{a} moved the {o} into the {c}.",
    "moved O from S to C": "{a} moved the {o} from the {s} to the {c}.",
    "placed O in C": "{a} placed the {o} in the {c}.",
    "put O in C": "{a} put the {o} in the {c}.",
    "put O into C": "{a} put the {o} into the {c}.",
    "transferred O to C": "{a} transferred the {o} to the {c}.",
    "relocated O to C": "{a} relocated the {o} to the {c}.",
    "put away O in C": "{a} put away the {o} in the {c}.",
    "put O away in C": "{a} put the {o} away in the {c}.",
    "took O out of S and put it in C": "{a} took the {o} out of the {s} and put it in the {c}.",
    "takes O out of S and puts it into C": "{a} takes the {o} out of the {s} and puts it into the {c}.",
    "moves O to C": "{a} moves the {o} to the {c}.",
    "has moved O to C": "{a} has moved the {o} to the {c}.",
    "is moving O to C": "{a} is moving the {o} to the {c}.",
    "is putting O in C": "{a} is putting the {o} in the {c}.",
    "moved O to C in the R": "{a} moved the {o} to the {c} in the {r}.",
    "carried O into C": "{a} carried the {o} into the {c}.",
    "shifted O to C": "{a} shifted the {o} to the {c}.",
}
NARRATE = {
    "The O is in the C": "The {o} is in the {c}.",
    "The O is inside the C": "The {o} is inside the {c}.",
    "There is a O in the C": "There is a {o} in the {c}.",
    "The C contains the O": "The {c} contains the {o}.",
    "The O is in the C, which is in the R": "The {o} is in the {c}, which is also located in the {r}.",
}
DISTRACT = {
    "likes": "{a} likes the {x}.",
    "dislikes": "{a} dislikes the {x}.",
    "loves": "{a} loves the {x}.",
    "is fond of": "{a} is fond of the {x}.",
    "spent 2 minutes in the R": "{a} spent 2 minutes in the {r}.",
    "saw a mouse": "{a} saw a mouse.",
    "The phone rang": "The phone rang.",
    "stayed in the R": "{a} stayed in the {r}.",
    "sneezed": "{a} sneezed.",
    "yawned": "{a} yawned.",
    "looked around": "{a} looked around.",
    "is hungry": "{a} is hungry.",
    "smiled at B": "{a} smiled at {b}.",
}
PLACE = {  # where a container stands, before anyone acts on it
    "The C is in the R": "The {c} is in the {r}.",
    "There is a C in the R": "There is a {c} in the {r}.",
}
TELL = {
    "privately told B that": "{a} privately told {b} that the {o} is in the {c}.",
    "told B privately that": "{a} told {b} privately that the {o} is in the {c}.",
    "whispered to B that": "{a} whispered to {b} that the {o} is in the {c}.",
    "told B that": "{a} told {b} that the {o} is in the {c}.",
    "told everyone that": "{a} told everyone that the {o} is in the {c}.",
    "publicly told everyone that": "{a} publicly told everyone that the {o} is in the {c}.",
    "lied to B that": "{a} lied to {b} that the {o} is in the {c}.",
    "falsely told B that": "{a} falsely told {b} that the {o} is in the {c}.",
    "lied that": "{a} lied that the {o} is in the {c}.",
}
REALITY = {
    "Where is the O really?": "Where is the {o} really?",
    "Where is the O now?": "Where is the {o} now?",
    "Where is the O?": "Where is the {o}?",
    "Which container is the O in?": "Which container is the {o} in?",
    "In which container is the O?": "In which container is the {o}?",
    "Where did the O end up?": "Where did the {o} end up?",
    "Where is the O at the end?": "Where is the {o} at the end?",
    "Where is the O located now?": "Where is the {o} located now?",
}
BEGINNING = {
    "Where was the O at the beginning?": "Where was the {o} at the beginning?",
    "Where was the O originally?": "Where was the {o} originally?",
    "Where was the O at first?": "Where was the {o} at first?",
    "Where did the O start?": "Where did the {o} start?",
}


def _believing(chain: list[str], verb: str) -> str:
    """`A think B thinks C thinks`: the first believer's verb bare (after `does`), the others' with -s."""
    bare, joint = verb.split(" ", 1) if " " in verb else (verb, "")
    said = [f"{chain[0]} {bare}", *(f"{b} {bare}s" for b in chain[1:])]
    return (f" {joint} " if joint else " ").join(said)


def _looking(chain: list[str], verb: str, obj: str) -> str:
    """`Where does A think B thinks D looks for the O?`; order 1: `Where does A look for the O?`."""
    *believing, look = verb.split(" ")  # "think look", "think that search"
    if len(chain) == 1:
        return f"Where does {chain[0]} {look} for the {obj}?"
    looks = "searches" if look == "search" else f"{look}s"
    joint = " that " if "that" in believing else " "
    believers = _believing(chain[:-1], " ".join(believing))
    return f"Where does {believers}{joint}{chain[-1]} {looks} for the {obj}?"


def _will_look(
    chain: list[str], obj: str, asked: str = "Where", verb: str = "will", look: str = "look"
) -> str:
    """`Where will A look for the O?`; `Where does A think … D will look for the O?`."""
    if len(chain) == 1:
        return f"{asked} {verb} {chain[0]} {look} for the {obj}?"
    return f"{asked} does {_believing(chain[:-1], 'think')} {chain[-1]} will look for the {obj}?"


def _according(chain: list[str], obj: str) -> str:
    """`According to A, where is the O?`; `According to A, where does B think … the O is?`."""
    if len(chain) == 1:
        return f"According to {chain[0]}, where is the {obj}?"
    return f"According to {chain[0]}, where does {_believing(chain[1:], 'think')} the {obj} is?"


# Questions of a chain of believers about an object.
BELIEF: dict[str, Callable[[list[str], str], str]] = {
    "does A think B thinks … the O is": lambda c, o: f"Where does {_believing(c, 'think')} the {o} is?",
    "does A think that B thinks that … the O is": lambda c, o: (
        f"Where does {_believing(c, 'think that')} the {o} is?"
    ),
    "does A believe B believes … the O is": lambda c, o: f"Where does {_believing(c, 'believe')} the {o} is?",
    "does A expect the O to be / does A think … D expects the O to be": lambda c, o: (
        f"Where does {c[0]} expect the {o} to be?"
        if len(c) == 1
        else f"Where does {_believing(c[:-1], 'think')} {c[-1]} expects the {o} to be?"
    ),
    "does A think … D looks for the O": lambda c, o: _looking(c, "think look", o),
    "does A think that … D searches for the O": lambda c, o: _looking(c, "think that search", o),
    "will A look for the O / does A think … D will look for": _will_look,
    "would A search for the O / … D will look for": lambda c, o: _will_look(
        c, o, verb="would", look="search"
    ),
    "In which container will A look for the O / …": lambda c, o: _will_look(c, o, asked="In which container"),
    "According to A, where is the O / … B thinks": _according,
    "does A think … the O is now": lambda c, o: f"Where does {_believing(c, 'think')} the {o} is now?",
    "In which container does A think … the O is": lambda c, o: (
        f"In which container does {_believing(c, 'think')} the {o} is?"
    ),
    "does A expect … D expects to find the O": lambda c, o: (
        f"Where does {_believing(c, 'expect')} to find the {o}?"
        if len(c) == 1
        else f"Where does {_believing(c[:-1], 'think')} {c[-1]} expects to find the {o}?"
    ),
}


# Questions answered yes or no, or with the objects in a container: `{c}` a container of the
# object's room (chain of one: `{a}` the believer).
WHETHER = {
    "Is the O in the C?": "Is the {o} in the {c}?",
    "Does A know where the O is?": "Does {a} know where the {o} is?",
}
WHAT_IN = {
    "What does A think is in the C?": "What does {a} think is in the {c}?",
    "What is in the C?": "What is in the {c}?",
}


OPENINGS = ("Then ", "After that, ", "Later, ", "Meanwhile, ", "Next, ")  # before a sentence
PRONOUNS = {"Mira": "She", "Priya": "She", "Ingrid": "She", "Lena": "She"}  # the others: "He"


@dataclass(frozen=True)
class Sentence:
    text: str
    wording: str  # "kind: wording", as the report counts it
    kinds: tuple[str, ...]  # the parsed items' class names that read it as meant
    also: tuple[str, ...] = ()  # other wordings it holds: an opening, a pronoun


@dataclass(frozen=True)
class Asked:
    text: str
    wording: str
    want: frozenset[str]  # the places; or the objects (`What is in …?`); or {"yes"} or {"no"}
    chain: tuple[str, ...] = ()  # the believers, in order
    where: bool = True  # a `Where …?` question, which the benchmarks' files can hold


@dataclass
class HeldOut:
    """A planned story: its sentences, the reference told its events, and its questions."""

    family: str  # "tomi" (one or two rooms, one by one) or "hitom" (rooms in turn, groups, tellings)
    reference: Story
    sentences: list[Sentence] = field(default_factory=list)
    questions: list[Asked] = field(default_factory=list)
    named: list[str] = field(default_factory=list)
    told: set[str] = field(default_factory=set)  # agents who saw a telling (beyond the reference)


def _listed(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


class _Planner:
    """Plans one story from a seed: events valid where they stand, each in a drawn wording."""

    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)
        rng = self.rng
        self.family = rng.choice(("tomi", "hitom"))
        agents = tuple(rng.sample(NAMES, rng.randint(2, 5)))
        rooms = rng.sample(ROOMS, 1 if self.family == "tomi" and rng.random() < 0.5 else rng.randint(2, 3))
        self.containers: dict[str, list[str]] = {}
        for room in rooms:
            self.containers[room] = self._containers()
        self.rooms = rooms
        self.story = HeldOut(self.family, Story(agents, open_containers=True))
        self.objects = rng.sample(OBJECTS, rng.randint(1, 2))
        self.placed: list[str] = []
        self.last: tuple[str, ...] = ()  # the agents the last sentence named
        self.begun = False  # has an event been told (so that `A and B are in the R.` is one)?

    def _containers(self) -> list[str]:
        """Three containers of a room, written with an adjective (`green drawer`, `red_box`) or without."""
        names: list[str] = []
        while len(names) < 3:
            vessel, hue = self.rng.choice(VESSELS), self.rng.choice(HUES)
            name = self.rng.choice((f"{hue} {vessel}", f"{hue}_{vessel}", vessel))
            taken = [*names, *(n for room in self.containers.values() for n in room)]
            if name.replace("_", " ") not in {n.replace("_", " ") for n in taken}:
                names.append(name)
        return names

    def say(
        self,
        catalogue: dict[str, str],
        kind: str,
        kinds: tuple[str, ...],
        named: tuple[str, ...] = (),
        **slots: str,
    ) -> None:
        """One sentence in a wording drawn from `catalogue`; `named`, the agents it names (its
        first its subject, which may be said as a pronoun after a sentence naming only them)."""
        wording = self.rng.choice(list(catalogue))
        if "{a}" not in catalogue[wording]:
            named = ()
        elif "{b}" not in catalogue[wording] and "b" in slots:
            named = named[:1]
        also: list[str] = []
        if named and self.last == named[:1] and len(named) == 1 and self.rng.random() < 0.3:
            slots["a"] = PRONOUNS.get(named[0], "He")
            also.append(f"pronoun: {slots['a']}")
        text = catalogue[wording].format(**slots)
        if named and self.rng.random() < 0.15:
            opening = self.rng.choice(OPENINGS)
            text = opening + (text if text[:2] not in ("He", "Sh") else text[0].lower() + text[1:])
            also.append(f"opening: {opening.strip()}")
        self.story.sentences.append(Sentence(text, f"{kind}: {wording}", kinds, tuple(also)))
        self.last = named

    @property
    def ref(self) -> Story:
        return self.story.reference

    def here(self, room: str) -> list[str]:
        return [a for a in self.ref.agents if self.ref.room.get(a) == room]

    def name(self, *agents: str) -> None:
        self.story.named.extend(a for a in agents if a not in self.story.named)

    def enter(self, room: str) -> None:
        outside = [a for a in self.ref.agents if self.ref.room.get(a) != room]
        nowhere = [a for a in outside if a not in self.ref.room]
        if self.family == "hitom" and len(nowhere) > 1 and self.rng.random() < 0.5:
            group = nowhere[: self.rng.randint(2, len(nowhere))]
            # `A and B are in the R.` before the first event is the set-up, whose facts all agents
            # know (the paper's s0, as `Story.begin` has it, even an agent named later): kept for
            # when the story has begun.
            wordings = {k: v for k, v in GROUP_ENTER.items() if self.begun or " are " not in v}
            self.say(
                wordings, "enter", ("Enter", "Presence", "Together"), (*group,), a=_listed(group), r=room
            )
        else:
            group = [self.rng.choice(outside)]
            self.say(ENTER, "enter", ("Enter",), (group[0],), a=group[0], r=room)
        self.name(*group)
        self.begun = True
        for agent in group:
            self.ref.enter(agent, room)

    def leave(self, agent: str, room: str) -> None:
        """One agent leaves, or a group, or one goes on to another room of the story."""
        inside, elsewhere = self.here(room), [r for r in self.rooms if r != room]
        draw = self.rng.random()
        if draw < 0.2 and len(inside) > 1:
            group = self.rng.sample(inside, 2)
            self.say(GROUP_LEAVE, "leave", ("Together",), (*group,), a=_listed(group), r=room)
            for leaving in group:
                self.ref.leave(leaving)
        elif draw < 0.4 and elsewhere:
            there = self.rng.choice(elsewhere)
            self.say(ROOM_TO_ROOM, "leave", ("Together",), (agent,), a=agent, r=room, t=there)
            self.ref.enter(agent, there)
        else:
            self.say(LEAVE, "leave", ("Leave",), (agent,), a=agent, r=room)
            self.ref.leave(agent)

    def narrate(self, room: str) -> None:
        obj = next(o for o in self.objects if o not in self.placed)
        container = self.rng.choice(self.containers[room])
        if container not in self.ref.home and self.ref.entered[-1:] != [room]:
            self.place(room, container)  # else a reader takes it to stand where someone last went
        self.ref.home.setdefault(container, room)
        self.say(NARRATE, "fact", ("Fact", "Together"), o=obj, c=container, r=room)
        self.placed.append(obj)
        self.ref.narrate(obj, container)

    def move(self, agent: str, obj: str, room: str) -> None:
        source = self.ref.where[obj]
        target = self.rng.choice([c for c in self.containers[room] if c != source])
        if self.rng.random() < 0.15:
            self.say(MOVE_LEAVE, "move", ("Together",), (agent,), a=agent, o=obj, c=target, r=room)
            self.ref.move(agent, obj, target)
            self.ref.leave(agent)
            return
        self.say(
            MOVE, "move", ("Move", "Put", "Together"), (agent,), a=agent, o=obj, s=source, c=target, r=room
        )
        self.ref.move(agent, obj, target)

    def distract(self, agent: str, room: str) -> None:
        others = [a for a in self.here(room) if a != agent]
        wordings = {k: v for k, v in DISTRACT.items() if others or "{b}" not in v}
        other = self.rng.choice(others or [agent])
        thing = self.rng.choice(ASIDES)
        named = (agent, other) if other != agent else (agent,)
        self.say(wordings, "aside", ("Aside", "Stay"), named, a=agent, b=other, r=room, x=thing)

    def place(self, room: str, container: str | None = None) -> None:
        """`The C is in the R.`: tomcli and the reference learn the container's room for good."""
        container = container or self.rng.choice(self.containers[room])
        self.say(PLACE, "place", ("Fact",), c=container, r=room)
        self.ref.home.setdefault(container, room)

    def notice(self, obj: str) -> None:
        """The truth narrated mid-story: the reference's `narrate` (seen by those in its room)."""
        where = self.ref.where[obj]
        self.say(NARRATE, "fact", ("Fact", "Together"), o=obj, c=where, r=self.ref.home[where])
        self.ref.narrate(obj, self.ref.where[obj])

    def tell(self, agent: str, room: str) -> None:
        others = [a for a in self.here(room) if a != agent]
        obj = self.rng.choice(self.placed)
        claim = self.rng.choice(self.containers[room])  # true or a lie, as it falls
        hearer = self.rng.choice(others)
        self.say(TELL, "tell", ("Tell",), (agent, hearer), a=agent, b=hearer, o=obj, c=claim)
        self.story.told.update(self.here(room))

    def step(self, room: str) -> None:
        inside = self.here(room)
        if not inside or (len(inside) < len(self.ref.agents) and self.rng.random() < 0.2):
            self.enter(room)
            return
        agent = self.rng.choice(inside)
        movable = [o for o in self.placed if self.ref.home.get(self.ref.where.get(o, "")) == room]
        draw = self.rng.random()
        if len(self.placed) < len(self.objects) and (not self.placed or draw < 0.15):
            self.narrate(room)
        elif draw < 0.5 and movable:
            self.move(agent, self.rng.choice(movable), room)
        elif draw < 0.65:
            self.leave(agent, room)
        elif draw < 0.7 and movable:
            self.notice(self.rng.choice(movable))
        elif draw < 0.8 and self.family == "hitom" and len(inside) > 1 and self.placed:
            self.tell(agent, room)
        else:
            self.distract(agent, room)

    def plan(self) -> HeldOut:
        for room in self.rooms:
            if self.rng.random() < 0.3:
                self.place(room)
            for _ in range(self.rng.randint(4, 9)):
                self.step(room)
        self.ask()
        return self.story

    def ask(self) -> None:
        """Questions at the end, of order 0-4, where the reference's answer stands (see above)."""
        for _ in range(6):
            if not self.placed:
                return
            obj = self.rng.choice(self.placed)
            order = self.rng.randint(0, 4)
            if order == 0 or not self.story.named:
                if self.rng.random() < 0.25:
                    self._ask_other(obj, [])
                else:
                    self._ask_reality(obj)
                continue
            chain = [self.rng.choice(self.story.named)]
            while len(chain) < order:
                chain.append(self.rng.choice([a for a in self.story.named if a != chain[-1]] or chain))
            if chain[0] in self.story.told:
                continue
            if order == 1 and self.rng.random() < 0.25:
                self._ask_other(obj, chain)
                continue
            wording = self.rng.choice(list(BELIEF))
            text = BELIEF[wording](chain, obj)
            want = frozenset(self.ref.where_believed(tuple(chain), obj))
            self.story.questions.append(Asked(text, f"order {order}: {wording}", want, tuple(chain)))

    def _ask_other(self, obj: str, chain: list[str]) -> None:
        """A yes/no or `What is in …?` question of reality or of one believer's beliefs."""
        ref, believer = self.ref, tuple(chain[:1])
        told = "\n".join(sentence.text for sentence in self.story.sentences)
        named = [
            c
            for c in self.containers[ref.home[ref.where[obj]]]
            if re.search(rf"\b(the|a) {c}\b", told, re.IGNORECASE)
        ]
        container = self.rng.choice(named)
        if self.rng.random() < 0.5:
            wording = list(WHETHER)[1 if believer else 0]
            if believer:
                held = ref.where_believed(believer, obj) == ref.where_believed((), obj)
            else:
                held = ref.believes_in((), obj, container)
            text, want = WHETHER[wording], frozenset({"yes" if held else "no"})
        else:
            wording = list(WHAT_IN)[0 if believer else 1]
            text = WHAT_IN[wording]
            want = frozenset(o for o in self.placed if ref.believes_in(believer, o, container))
        asked = text.format(a=believer[0] if believer else "", o=obj, c=container)
        order = len(believer)
        self.story.questions.append(Asked(asked, f"order {order}: {wording}", want, believer, where=False))

    def _ask_reality(self, obj: str) -> None:
        if self.rng.random() < 0.3:
            wording = self.rng.choice(list(BEGINNING))
            want = frozenset({self.ref.first[obj]})
            self.story.questions.append(Asked(BEGINNING[wording].format(o=obj), f"order 0: {wording}", want))
        else:
            wording = self.rng.choice(list(REALITY))
            want = frozenset(self.ref.where_believed((), obj))
            self.story.questions.append(Asked(REALITY[wording].format(o=obj), f"order 0: {wording}", want))


def planned(seed: int) -> HeldOut:
    """The story of that seed."""
    return _Planner(seed).plan()


@dataclass
class Tally:
    """Per wording: sentences read as meant, refused, misread; questions answered right or wrong."""

    read: Counter[str] = field(default_factory=Counter)
    refused: Counter[str] = field(default_factory=Counter)
    misread: Counter[str] = field(default_factory=Counter)
    examples: dict[str, str] = field(default_factory=dict)  # a misread or refused example per wording

    def note(self, outcome: str, wording: str, example: str) -> None:
        getattr(self, outcome)[wording] += 1
        if outcome != "read":
            self.examples.setdefault(wording, example)

    def wordings(self) -> list[str]:
        return sorted({*self.read, *self.refused, *self.misread})


def tell(story: HeldOut, tally: Tally) -> None:
    """Tell tomcli the story as `tom eval` does; a refused sentence ends it (the rest untold).

    A sentence is misread if tomcli takes it as another kind of sentence, and a story's answers
    that differ from the reference's count as misreadings of the question's wording and of the
    story's (a disagreement is the story's, wherever it arose)."""
    session = Session("<heldout>", open_containers=True)
    for number, sentence in enumerate(story.sentences, start=1):
        try:
            session.feed(sentence.text, number)
        except TomError as error:
            for wording in (sentence.wording, *sentence.also):
                tally.note("refused", wording, f"{sentence.text}  ({error.message})")
            return
        items = _parsed(sentence.text)
        meant = all(kind in sentence.kinds for kind in items)
        for wording in (sentence.wording, *sentence.also):
            tally.note("read" if meant else "misread", wording, f"{sentence.text} -> {items}")
    lines = "\n".join(s.text for s in story.sentences)
    wrong = False
    for asked in story.questions:
        try:
            (reply,) = session.feed(asked.text)
        except TomError as error:
            tally.note("refused", asked.wording, f"{asked.text}  ({error.message})")
            continue
        right = _said(reply.answer.value) == asked.want
        wrong |= not right
        example = f"{lines}\n{asked.text} -> {reply.answer.value}, reference {sorted(asked.want)}"
        tally.note("read" if right else "misread", asked.wording, example)
    tally.note("misread" if wrong else "read", "story: " + story.family, lines)


def _said(value: object) -> set[str]:
    """An answer as the reference gives it: the places or objects, or `yes` / `no`."""
    if isinstance(value, bool):
        return {"yes" if value else "no"}
    return set(cast("tuple[str, ...]", value))


def _parsed(text: str) -> list[str]:
    # A sentence with a pronoun (`She left the pantry.`) is the sentence it refers within.
    return [
        type(item.statement if isinstance(item, ast.Referring) else item).__name__
        for item in parse_line(text)
    ]


# Wordings that cannot be read exactly, each refused with a hint: `before` says not before which
# event, and carrying an object into a room would be taking it and entering, with the object in
# no container (as the story language has objects only in containers).
REFUSED = {
    "Where was the O before?": "Where was the {o} before?",
    "carried O into the R": "{a} carried the {o} into the {r}.",
}


def refused(story: HeldOut, tally: Tally) -> None:
    """Tell the story, then each of `REFUSED` at its end: counted refused if tomcli refuses it with a
    hint and the story's answers stand, misread if it is accepted."""
    session = Session("<heldout>", open_containers=True)
    try:
        for number, sentence in enumerate(story.sentences, start=1):
            session.feed(sentence.text, number)
    except TomError:
        return  # a story refused already: `tell` counts it
    reference = story.reference
    where = reference.where
    obj = next((o for o in where if where[o] in reference.home), None)
    if obj is None or not story.named:
        return
    room = reference.home[where[obj]]
    inside = [a for a in story.named if reference.room.get(a) == room]
    agent = (inside or story.named)[0]
    asked = f"Where is the {obj}?"
    for wording, template in REFUSED.items():
        text = template.format(a=agent, o=obj, r=room)
        try:
            session.feed(text)
        except TomError as error:
            (reply,) = session.feed(asked)
            kept = set(cast("tuple[str, ...]", reply.answer.value)) == {where[obj]}
            tally.note("refused" if error.hint and kept else "misread", f"refused: {wording}", error.message)
            continue
        tally.note("misread", f"refused: {wording}", f"{text} was accepted")


def gold(want: frozenset[str]) -> str:
    """An answer as the benchmarks' files write it: the places, or `nowhere`."""
    return ", ".join(sorted(want)) or "nowhere"


def as_tomi(stories: list[HeldOut]) -> str:
    """The stories in ToMi's file format: numbered lines, each `Where …?` question after its story's
    lines (the file's answers are places)."""
    blocks = []
    for story in stories:
        lines = [f"{n} {s.text}" for n, s in enumerate(story.sentences, start=1)]
        after = len(lines) + 1
        asked = [q for q in story.questions if q.where]
        blocks += ["\n".join([*lines, f"{after} {q.text}\t{gold(q.want)}\t1"]) for q in asked]
    return "\n".join(blocks) + "\n"


def as_hitom(stories: list[HeldOut]) -> dict[str, list[dict[str, object]]]:
    """The stories as Hi-ToM's JSON rows, one per `Where …?` question (`deception`: the story tells)."""
    return {
        "data": [
            {
                "story": "\n".join(f"{n} {s.text}" for n, s in enumerate(story.sentences, start=1)),
                "question": q.text,
                "answer": gold(q.want),
                "question_order": len(q.chain),
                "deception": bool(story.told),
                "prompting_type": "CoTP",
            }
            for story in stories
            for q in story.questions
            if q.where
        ]
    }
