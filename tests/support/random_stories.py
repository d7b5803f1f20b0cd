"""Random valid stories and questions, told both in English and to the literal implementation.

A story is planned from hypothesis-drawn integers against a simulation of reality (who
is in the room, where each object is), so every sentence is one the story accepts.
Agents that are not in the room at the start are first named when they enter, mid-story;
the literal model names them all from the start, out of the room.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from hypothesis import strategies as st

from tests.support.literal_del import LiteralStory
from tomcli.logic.formulas import And, Atom, Believes, Formula, Not, Sees, Var, believes_chain

AGENTS = ("A", "B", "C", "Dee")
OBJECTS = ("red cube", "ball")
CONTAINERS = ("box 1", "box 2", "basket")
X, Y = Var("x"), Var("y")


@dataclass(frozen=True)
class Event:
    kind: str  # enter, leave, put, remove, move, hide
    agent: str
    obj: str = ""
    container: str = ""
    source: str = ""  # where a removed or moved object was, if the sentence says so

    def sentence(self) -> str:
        if self.kind == "enter":
            return f"{self.agent} enters the room."
        if self.kind == "leave":
            return f"{self.agent} leaves the room."
        if self.kind == "put":
            return f"{self.agent} puts the {self.obj} in the {self.container}."
        if self.kind == "hide":
            return f"{self.agent} hides the {self.obj} in the {self.container}."
        if self.kind == "remove":
            if self.source:
                return f"{self.agent} takes the {self.obj} out of the {self.source}."
            return f"{self.agent} picks up the {self.obj}."
        if self.source:
            return f"{self.agent} moves the {self.obj} from the {self.source} to the {self.container}."
        return f"{self.agent} moves the {self.obj} to the {self.container}."

    def tell(self, literal: LiteralStory) -> None:
        if self.kind in ("enter", "leave"):
            getattr(literal, self.kind)(self.agent)
        elif self.kind in ("put", "hide"):
            getattr(literal, self.kind)(self.agent, self.obj, self.container)
        elif self.kind == "remove":
            literal.remove(self.agent, self.obj)
        else:
            literal.move(self.agent, self.obj, self.container)


@dataclass
class Plan:
    """The set-up lines, the events, and who and what has been mentioned after each event."""

    present: tuple[str, ...]
    placed: dict[str, str]
    events: list[Event] = field(default_factory=list)
    mentioned: list[tuple[tuple[str, ...], tuple[str, ...]]] = field(default_factory=list)

    def setup_lines(self) -> list[str]:
        lines = [f"The {obj} is in the {container}." for obj, container in self.placed.items()]
        if self.present:
            names = list(self.present)
            group = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
            lines.append(f"{group} {'is' if len(names) == 1 else 'are'} in the room.")
        return lines

    def lines(self) -> list[str]:
        return self.setup_lines() + [event.sentence() for event in self.events]

    def literal(self) -> LiteralStory:
        """The literal story before any event (everyone named, all containers known)."""
        story = LiteralStory(AGENTS, CONTAINERS)
        story.present |= set(self.present)
        story.facts |= {("In", obj, container) for obj, container in self.placed.items()}
        story.begin()
        return story


def plan_story(
    present: set[str], placed: dict[str, str], steps: list[tuple[int, int, int, int]], stays: str = ""
) -> Plan:
    """Turn drawn integers into valid events (a step with nothing valid to do is skipped).

    The agent `stays`, if any, never leaves the room.
    """
    plan = Plan(tuple(a for a in AGENTS if a in present), dict(placed))
    inside, where = set(present), dict(placed)
    agents = [a for a in AGENTS if a in present]
    things = list(dict.fromkeys([*placed, *placed.values()]))
    plan.mentioned.append((tuple(agents), tuple(things)))
    for kind, first, second, third in steps:
        event = _event(kind, first, second, third, inside, where, stays)
        if event is None:
            continue
        if event.kind == "enter":
            inside.add(event.agent)
        elif event.kind == "leave":
            inside.discard(event.agent)
        elif event.kind in ("put", "move", "hide"):
            where[event.obj] = event.container
        else:
            where.pop(event.obj, None)
        plan.events.append(event)
        if event.agent not in agents:
            agents.append(event.agent)
        for thing in (event.obj, event.container):
            if thing and thing not in things:
                things.append(thing)
        plan.mentioned.append((tuple(agents), tuple(things)))
    return plan


def _event(kind: int, first: int, second: int, third: int, inside: set[str], where: dict, stays: str):
    outside = [a for a in AGENTS if a not in inside]
    present = [a for a in AGENTS if a in inside]
    if kind == 0 or not present:  # with nobody in the room, somebody enters
        return Event("enter", outside[first % len(outside)]) if outside else None
    actor = present[first % len(present)]
    if kind == 1:
        return Event("leave", actor) if actor != stays else None
    if kind == 2:
        free = [o for o in OBJECTS if o not in where]
        if not free:
            return None
        return Event("put", actor, free[second % len(free)], CONTAINERS[third % len(CONTAINERS)])
    obj = OBJECTS[second % len(OBJECTS)]
    source = where.get(obj, "") if third % 2 else ""
    if kind == 3:
        return Event("remove", actor, obj, source=source)
    if kind == 5:
        return Event("hide", actor, obj, CONTAINERS[third % len(CONTAINERS)])
    return Event("move", actor, obj, CONTAINERS[third % len(CONTAINERS)], source)


step = st.tuples(st.integers(0, 4), st.integers(0, 9), st.integers(0, 9), st.integers(0, 9))
steps = st.integers(2, 16).flatmap(lambda length: st.lists(step, min_size=length, max_size=length))
stories = st.builds(
    plan_story,
    st.sets(st.sampled_from(AGENTS[:3])),
    st.dictionaries(st.sampled_from(OBJECTS), st.sampled_from(CONTAINERS), max_size=2),
    steps,
)
hiding_step = st.tuples(st.integers(0, 5), st.integers(0, 9), st.integers(0, 9), st.integers(0, 9))
hiding_stories = st.builds(  # the story language's events and hidings (kind 5) among them
    plan_story,
    st.sets(st.sampled_from(AGENTS[:3])),
    st.dictionaries(st.sampled_from(OBJECTS), st.sampled_from(CONTAINERS), max_size=2),
    st.integers(2, 16).flatmap(lambda length: st.lists(hiding_step, min_size=length, max_size=length)),
)


@dataclass(frozen=True)
class Question:
    text: str
    formula: Formula  # the query the literal implementation answers, built independently


def make_question(kind: int, chain: list[int], a: int, b: int, agents, things) -> Question | None:
    """A question of depth len(chain) about named agents and mentioned things, or None.

    A kind that needs something not mentioned yet gives way to the next kind.
    """
    for offset in range(KINDS):
        question = _question((kind + offset) % KINDS, chain, a, b, agents, things)
        if question is not None:
            return question
    return None


KINDS = 9


def _question(kind: int, chain: list[int], a: int, b: int, agents, things) -> Question | None:
    objects = [t for t in things if t in OBJECTS]
    containers = [t for t in things if t in CONTAINERS]
    if not agents and chain:
        return None
    believers = [agents[k % len(agents)] for k in chain]
    english = " that ".join(f"{b_} believes" for b_ in believers)
    formal = " ".join(f"B_{b_}" for b_ in believers)
    if kind == 0 and objects:
        obj = objects[a % len(objects)]
        text = f"Where does {english} the {obj} is?" if believers else f"Where is the {obj}?"
        return Question(text, believes_chain(believers, Atom("In", (obj, X))))
    if kind in (1, 2) and objects and containers:
        obj, box = objects[a % len(objects)], containers[b % len(containers)]
        atom = Atom("In", (obj, box))
        if not believers:
            return Question(f"Is the {obj} in the {box}?", atom)
        negated = kind == 2
        text = f"Does {english} the {obj} is {'not ' if negated else ''}in the {box}?"
        return Question(text, believes_chain(believers, Not(atom) if negated else atom))
    if kind == 3 and containers:
        box = containers[a % len(containers)]
        text = f"What does {english} is in the {box}?" if believers else f"What is in the {box}?"
        return Question(text, believes_chain(believers, Atom("In", (X, box))))
    if kind == 4 and objects and containers and agents:
        obj, box = objects[a % len(objects)], containers[b % len(containers)]
        text = f"Who believes {'that ' + english + ' ' if believers else ''}the {obj} is in the {box}?"
        return Question(text, believes_chain([X, *believers], Atom("In", (obj, box))))
    if kind == 5 and agents:
        i, j = agents[a % len(agents)], agents[b % len(agents)]
        text = f"{formal} sees({i}, {j})".strip()
        return Question(text, believes_chain(believers, Sees(i, j)))
    if kind == 6 and objects:
        obj = objects[a % len(objects)]
        negated = believes_chain(believers, Not(Atom("In", (obj, X))))
        return Question(f"{formal} ~In({obj}, x)".strip(), negated)
    if kind == 7:
        return Question(f"{formal} In(x, y)".strip(), believes_chain(believers, Atom("In", (X, Y))))
    if kind == 8 and agents and objects:
        obj = objects[a % len(objects)]
        inner = believes_chain(believers, Atom("In", (obj, Y)))
        text = f"B_x {formal} In({obj}, y) & sees(x, {agents[b % len(agents)]})".replace("  ", " ")
        return Question(text, And(Believes(X, inner), Sees(X, agents[b % len(agents)])))
    return None


asked = st.lists(
    st.tuples(
        st.integers(0, 12),  # when: after this many events (taken modulo the story's length)
        st.integers(0, 8),
        st.lists(st.integers(0, 9), max_size=5),
        st.integers(0, 9),
        st.integers(0, 9),
    ),
    min_size=2,
    max_size=10,
)


def literal_value(literal: LiteralStory, formula: Formula, agents, things) -> set[tuple[str, ...]]:
    """Definition 4 over the constants the story has mentioned so far."""
    return literal.current().query(formula, sorted(set(agents) | set(things)))


def as_set(value) -> set[tuple[str, ...]]:
    """A reply's answer value in the shape of a query answer."""
    if isinstance(value, bool):
        return {()} if value else set()
    return {v if isinstance(v, tuple) else (v,) for v in value}
