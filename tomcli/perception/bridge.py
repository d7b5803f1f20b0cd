"""Events become story statements (Section 5.1), told to the same `Story` as typed stories.

`appear`/`disappear` of an agent change the set Φ of tracked persons: they are the story's
`Enter`/`Leave`, whose action is the observability action for Φ.  `put(i, c, b)` is `Put`
(`i: +In(c, b)`), `pickup(i, c)` is `Remove` with no container (the core's removal,
`i: {-In(c, x) | every container x}`).  There is no second translation to DEL here.

Entities are told apart by an `entities` line, a `kind` on `appear`, or first use.  An
entity that appears before anything says what it is is taken for a person (Appear(i) of
Section 5.1); if it then turns out to be a cube or a box, the story is retold without its
entering and leaving, which changed nothing but who sees whom.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.perception.events import DECLARED, Event, Notice, Warn
from tomcli.story import checks
from tomcli.story.announcements import announce, announce_reach
from tomcli.story.english import the
from tomcli.story.names import name_key
from tomcli.story.questions import Answer, ask
from tomcli.story.render import show
from tomcli.story.session import Reply
from tomcli.story.story import Story

Respond = Callable[[Reply], None]
IGNORED = "ignored"  # what an appearance is when it cannot be used
SILENCE = "(silence)"


def agent_display(text: str) -> str:
    """Trackers write `sally`; the story's agents are capitalised, as in `Sally enters.`"""
    key = name_key(text)
    return key[:1].upper() + key[1:]


@dataclass
class Bridge:
    """Holds the story a stream tells, and the robot's view of who holds which cube."""

    warn: Warn
    respond: Respond
    story: Story = field(default_factory=Story)
    kinds: dict[str, str] = field(default_factory=dict)  # name key -> agent | object | container
    closed: set[str] = field(default_factory=set)  # kinds an entities line listed completely
    holder: dict[str, str] = field(default_factory=dict)  # object -> the agent holding it
    assumed: set[str] = field(default_factory=set)  # entities taken for agents on sight only
    checks: list[Check] = field(default_factory=list)  # events' `expect` fields, and what came
    events: int = 0

    # ------------------------------------------------------------------ events
    def handle(self, event: Event) -> None:
        """Apply one (cleaned) event; anything that cannot be applied is a warning."""
        self.events += 1
        getattr(self, f"_{event.kind}")(event)

    def _entities(self, event: Event) -> None:
        for listed, kind in DECLARED.items():
            for name in event.names(listed):
                self._learn(event, name, kind)
            if listed in event.data:
                self.closed.add(kind)

    def _appear(self, event: Event) -> None:
        kind = self._kind_on_sight(event)
        if kind == "agent":
            agent = agent_display(event["entity"])
            if self._tracked(agent):
                self.warn(Notice.about(event, f"{event.describe()}: {agent} is already tracked; ignored"))
                return
            self._tell(event, ast.Enter(ast.Name(agent), None))

    def _disappear(self, event: Event) -> None:
        kind = self._kind_on_sight(event)
        if kind == "agent":
            agent = agent_display(event["entity"])
            if not self._tracked(agent):
                self.warn(Notice.about(event, f"{event.describe()}: {agent} was not tracked; ignored"))
                return
            self._tell(event, ast.Leave(ast.Name(agent), None))

    def _pickup(self, event: Event) -> None:
        agent, obj = self._acting(event, "picks up"), self._role(event, "object", "object")
        if agent is None or obj is None:
            return
        if self.holder.get(obj) == agent:
            self.warn(Notice.about(event, f"{event.describe()}: {agent} already holds the {obj}; ignored"))
            return
        if self._tell(event, ast.Remove(ast.Name(agent), ast.Name(obj), None)):
            self.holder[obj] = agent

    def _put(self, event: Event) -> None:
        agent = self._acting(event, "puts")
        obj, container = self._role(event, "object", "object"), self._role(event, "container", "container")
        if agent is None or obj is None or container is None:
            return
        if self._tell(event, ast.Put(ast.Name(agent), ast.Name(obj), ast.Name(container))):
            self.holder.pop(obj, None)

    def _reach(self, event: Event) -> None:
        agent, container = self._acting(event, "reaches"), self._role(event, "container", "container")
        if agent is None or container is None:
            return
        # Nothing was ever put into a box the story has not heard of: no false belief about it.
        answers = (
            announce_reach(self.story, agent, container) if container in self.story.world.containers else []
        )
        self._speak(event, f"{agent} reaches for {the(container)}", answers)

    def _say(self, event: Event) -> None:
        """What a person says: an intent (Section 6.3) is announced on, a question answered."""
        speaker = self._role(event, "speaker", "agent")
        item = self._parse(event, event["text"], (ast.Intent, ast.Asked)) if speaker else None
        if isinstance(item, ast.Asked):
            self._ask(event)
        elif isinstance(item, ast.Intent):
            try:
                answers = announce(self.story, item, speaker)
            except TomError as error:
                self.warn(Notice.about(event, f"{event.describe()}: {error.message}", error.hint))
                return
            self._speak(event, f"{speaker}: {event['text']}", answers)

    def _ask(self, event: Event) -> None:
        text = event["text"]
        line = text if "expect" not in event.data else f"{text} => {show(expect_value(event.data['expect']))}"
        asked = self._parse(event, line, (ast.Asked,))
        if not isinstance(asked, ast.Asked):
            return
        expected = None if asked.expected is None else show(asked.expected)
        try:
            answer = ask(self.story, asked.question)
        except TomError as error:
            self.warn(
                Notice(
                    error.message,
                    event.source,
                    event.line,
                    error.hint,
                    error.at(event.source, event.line, text),
                )
            )
            if expected is not None:
                self.checks.append(Check(event, expected, f"no answer: {error.message}", False))
            return
        except RecursionError:
            self.warn(Notice.about(event, f"{event.describe()}: the question nests too deeply to answer"))
            return
        reply = Reply(event.source, event.line or 0, text, answer, asked.expected)
        if expected is not None:
            self.checks.append(Check(event, expected, answer.say, bool(reply.passed)))
        self.respond(reply)

    def _parse(self, event: Event, line: str, kinds: tuple[type, ...]) -> ast.Item | None:
        """The one item of the story language a question or an utterance holds, or a warning."""
        try:
            items = parse_line(line)
            if len(items) != 1 or not isinstance(items[0], kinds):
                raise TomError(
                    f"{'an ask event' if event.kind == 'ask' else 'this'} should hold one "
                    f"{' or '.join(k.__name__.lower() for k in kinds)}",
                    column=1,
                    hint="story sentences come as their own events: appear, pickup, put",
                )
        except TomError as error:
            self.warn(
                Notice(
                    error.message,
                    event.source,
                    event.line,
                    error.hint,
                    error.at(event.source, event.line, line),
                )
            )
            return None
        return items[0]

    def _speak(self, event: Event, what: str, answers: list[Answer]) -> None:
        """Announcements go out like answers; an `expect` field is the sentence to be said."""
        if "expect" in event.data:
            expected, said = expectation_sentence(event.data["expect"]), " ".join(a.say for a in answers)
            self.checks.append(Check(event, expected or SILENCE, said or SILENCE, said == expected))
        for answer in answers:
            self.respond(Reply(event.source, event.line or 0, what, answer))

    # ------------------------------------------------------------------ telling
    def _tell(self, event: Event, statement: ast.Statement) -> bool:
        """Tell the story a sentence; a refused one is a warning and changes nothing."""
        try:
            self.story.tell(statement)
        except TomError as error:
            self.warn(Notice.about(event, f"{event.describe()} skipped: {error.message}"))
            return False
        return True

    def _tracked(self, agent: str) -> bool:
        return checks.is_present(self.story.world, agent)

    def _acting(self, event: Event, doing: str) -> str | None:
        """The agent of an action, who must be tracked (in the room) to act."""
        agent = self._role(event, "agent", "agent")
        if agent is not None and not self._tracked(agent):
            self.warn(
                Notice.about(
                    event,
                    f"{event.describe()} skipped: {agent} {doing} but is not tracked",
                    hint=f"an appear event for {event['agent']} must come first",
                )
            )
            return None
        return agent

    # ------------------------------------------------------------------ kinds
    def _role(self, event: Event, key: str, kind: str) -> str | None:
        """The entity an event names in a role, learning its kind on first use."""
        name = event[key]
        return self._display(name, kind) if self._learn(event, name, kind) else None

    def _kind_on_sight(self, event: Event) -> str:
        """What an appearing or disappearing entity is: given, known, or assumed for now."""
        name, key = event["entity"], name_key(event["entity"])
        if "kind" in event.data:
            given = event["kind"]
            return given if self._learn(event, name, given) else IGNORED
        if key in self.kinds or key in self.assumed:
            return self.kinds.get(key, "agent")
        if self.closed >= set(DECLARED.values()):
            self.warn(
                Notice.about(
                    event,
                    f"{event.describe()}: '{name}' is not declared; ignored",
                    hint="list it in the entities line",
                )
            )
            return IGNORED
        if "agent" in self.closed:
            return IGNORED  # every agent was declared: a thing, whose sightings change nobody's beliefs
        self.assumed.add(key)
        return "agent"

    def _learn(self, event: Event, name: str, kind: str) -> bool:
        """Record that `name` is of `kind`; warn and refuse if it clashes or was not declared."""
        key = name_key(name)
        known = self.kinds.get(key)
        if known == kind or (kind == "agent" and key in self.assumed):
            self.assumed.discard(key)
            self.kinds[key] = kind
            return True
        if known is not None:
            self.warn(
                Notice.about(event, f"{event.describe()} skipped: '{name}' is {_a(known)}, not {_a(kind)}")
            )
            return False
        if kind in self.closed:
            self.warn(
                Notice.about(
                    event,
                    f"{event.describe()} skipped: unknown {kind} '{name}'",
                    hint=f"the entities line lists every {kind}; add '{name}' there",
                )
            )
            return False
        if key in self.assumed:
            self.assumed.discard(key)
            self._retell_without(event, name)
        self.kinds[key] = kind
        return True

    def _retell_without(self, event: Event, name: str) -> None:
        """`name` was taken for an agent when it appeared, but is a thing: tell the story
        again without its entering and leaving (it never did anything else)."""
        key = name_key(name)
        story = Story(self.story.engines)
        for statement in self.story.statements:
            if not (isinstance(statement, ast.Enter | ast.Leave) and name_key(statement.agent.text) == key):
                story.tell(statement)
        self.story = story
        self.warn(
            Notice.about(
                event,
                f"'{name}' was taken for a person when it appeared: the story was retold without it",
                hint="declare things in an entities line, or give appear events a kind",
            )
        )

    def _display(self, name: str, kind: str) -> str:
        if kind == "agent":
            return self.story.world.agents.get(name) or agent_display(name)
        return self.story.world.things.get(name) or name_key(name)


@dataclass(frozen=True)
class Check:
    """An expectation written into a stream, and what the robot answered or announced."""

    event: Event
    expected: str
    got: str
    passed: bool


def _a(kind: str) -> str:
    return f"an {kind}" if kind[0] in "aeiou" else f"a {kind}"


def expect_value(expect: object) -> bool | list[str]:
    """An `expect` field (yes/no, a name, or names) as a value to show in `=> …` syntax."""
    if isinstance(expect, bool | list):
        return expect
    return [str(expect)]


def expectation_sentence(expect: object) -> str:
    """An announcement's `expect`: the sentences to be said ("" or [] for silence)."""
    return " ".join(expect) if isinstance(expect, list) else "" if expect is False else str(expect)
