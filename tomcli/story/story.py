"""The story: events in the story language become DEL actions on a belief engine.

`Story` checks each sentence against reality (who is in the room, where each object
is) before it changes anything, so a refused sentence leaves the story as it was.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.actions import Action, ActionSpec, Assignment, PresenceChange
from tomcli.logic.engines import BeliefEngine, ViewEngine
from tomcli.logic.formulas import Atom, Sees, in_atom
from tomcli.story.names import NameTable, name_key

EngineFactory = Callable[[Iterable[str], Iterable[Atom | Sees]], BeliefEngine]
THE_ROOM = "room"


def _error(message: str, name: ast.Name | None = None, hint: str | None = None, **extra) -> TomError:
    column, width = (name.span[0], name.span[1] - name.span[0]) if name and name.span[0] else (None, 1)
    return TomError(message, column=column, width=max(1, width), hint=hint, **extra)


def the(name: str) -> str:
    """`box 1` reads well bare; `basket` wants an article."""
    return name if name.split()[-1].isdigit() else f"the {name}"


class Story:
    """Entities, who is present, where things really are, and the belief engine."""

    def __init__(self, engine: EngineFactory = ViewEngine) -> None:
        self.engine_factory = engine
        self.agents = NameTable()
        self.things = NameTable()  # objects, containers and rooms share one namespace
        self.objects: set[str] = set()
        self.containers: set[str] = set()
        self.present: set[str] = set()
        self.location: dict[str, str] = {}  # reality: object -> container
        self.started = False
        self.events = 0
        self._initial_present: list[str] = []
        self.engine: BeliefEngine = engine([], [])

    # ------------------------------------------------------------------ telling
    def tell(self, statement: ast.Statement) -> None:
        """Apply one story sentence, or raise `TomError` and change nothing."""
        handler = {
            ast.Enter: self._enter,
            ast.Leave: self._leave,
            ast.Put: self._put,
            ast.Remove: self._remove,
            ast.Move: self._move,
            ast.Fact: self._fact,
            ast.Presence: self._presence,
        }[type(statement)]
        handler(statement)

    def _enter(self, s: ast.Enter) -> None:
        self._check_room(s.room)
        agent = self.agents.get(s.agent.text)
        if agent in self.present:
            raise _error(
                f"{agent} is already in the room", s.agent, hint=f"{agent} must leave before entering again"
            )
        agent = self._agent(s.agent)
        self.present.add(agent)
        self._act(PresenceChange(agent, frozenset(self.present)))

    def _leave(self, s: ast.Leave) -> None:
        self._check_room(s.room)
        agent = self.agents.get(s.agent.text)
        if agent not in self.present:
            who = agent or s.agent.text
            raise _error(
                f"{who} is not in the room, so cannot leave it",
                s.agent,
                hint=f"write '{who} enters the room.' first",
            )
        self.present.discard(agent)
        self._act(PresenceChange(agent, frozenset(self.present)))

    def _put(self, s: ast.Put) -> None:
        self._check_present(s.agent, "put anything anywhere")
        obj = self.things.get(s.obj.text)
        if obj in self.location:
            where = self.location[obj]
            raise _error(
                f"the {obj} is already in {the(where)}",
                s.obj,
                hint=f"to take it elsewhere, write '{s.agent.text} moves the {obj} "
                f"to {the(s.container.text)}.'",
            )
        self._check_distinct(s.obj, s.container)
        agent, obj, container = self._agent(s.agent), self._object(s.obj), self._container(s.container)
        self._act(self._put_action(agent, obj, container))

    def _remove(self, s: ast.Remove) -> None:
        self._check_present(s.agent, "take anything")
        if s.container is not None:
            self._check_location(self.resolve_thing(s.obj), s.obj, s.container)
        agent, obj = self._agent(s.agent), self._object(s.obj)
        self._act(self._removal(agent, obj))

    def _move(self, s: ast.Move) -> None:
        self._check_present(s.agent, "move anything")
        if s.source is not None:
            self._check_location(self.resolve_thing(s.obj), s.obj, s.source)
        self._check_distinct(s.obj, s.target)
        agent, obj = self._agent(s.agent), self._object(s.obj)
        container = self._container(s.target)
        self._act(self._removal(agent, obj))
        self._act(self._put_action(agent, obj, container))

    def _fact(self, s: ast.Fact) -> None:
        self._check_setup(s.obj, f"'The {s.obj.text} is in {the(s.container.text)}.'")
        obj = self.things.get(s.obj.text)
        if obj in self.location and self.location[obj] != self.things.get(s.container.text):
            raise _error(
                f"the {obj} is already said to be in {the(self.location[obj])}",
                s.obj,
                hint="an object is in one container at a time",
            )
        obj, container = self._object(s.obj), self._container(s.container)
        self.location[obj] = container
        self._restart()

    def _presence(self, s: ast.Presence) -> None:
        self._check_setup(s.agents[0], "who is in the room")
        self._check_room(s.room)
        for name in s.agents:
            agent = self._agent(name)
            self.present.add(agent)
            if agent not in self._initial_present:
                self._initial_present.append(agent)
        self._restart()

    # ------------------------------------------------------------------ checks
    def _check_room(self, room: ast.Name | None) -> None:
        if room is not None and room.text.lower() != THE_ROOM:
            raise _error(
                f"there is only one room in this story, not '{room.text}'",
                room,
                hint="write 'the room', or leave the room out: 'Sally enters.'",
            )

    def _check_present(self, name: ast.Name, doing: str) -> None:
        agent = self.agents.get(name.text)
        if agent not in self.present:
            who = agent or name.text
            raise _error(
                f"{who} is not in the room, so cannot {doing}",
                name,
                hint=f"write '{who} enters the room.' first",
            )

    def _check_distinct(self, obj: ast.Name, container: ast.Name) -> None:
        if name_key(obj.text) == name_key(container.text):
            raise _error(f"the {obj.text} cannot go inside itself", container)

    def _check_setup(self, name: ast.Name, what: str) -> None:
        if self.started:
            raise _error(
                "the initial state can only be described before the first event",
                name,
                hint=f"move {what} to the top of the story",
            )

    def _check_location(self, obj: str, obj_name: ast.Name, container: ast.Name) -> None:
        here = self.things.get(container.text)
        where = self.location.get(obj)
        if where != here:
            now = f"it is in {the(where)}" if where else "it is not in any container"
            raise _error(
                f"the {obj} is not in {the(container.text)}: {now}",
                container,
                hint="check the earlier sentences, or name the right container",
            )

    # ------------------------------------------------------------------ naming
    def resolve_agent(self, name: ast.Name) -> str:
        """An agent a question names: it must have been mentioned."""
        agent = self.agents.get(name.text)
        if agent is None:
            raise self._unknown(name, "agent", self.agents)
        return agent

    def resolve_thing(self, name: ast.Name) -> str:
        """An object or container a question names: it must have been mentioned."""
        thing = self.things.get(name.text)
        if thing is None:
            raise self._unknown(name, "object or container", self.things)
        return thing

    def _unknown(self, name: ast.Name, kind: str, table: NameTable) -> TomError:
        close = table.closest(name.text)
        hint = f"did you mean '{close}'?" if close else f"no {kind} has been mentioned yet"
        return _error(f"no {kind} called '{name.text}' in the story", name, hint=hint)

    def _agent(self, name: ast.Name) -> str:
        if name.text in self.agents:
            return self.agents.get(name.text)  # type: ignore[return-value]
        agent = self.agents.add(name.text)
        self.engine.add_agent(agent)
        return agent

    def _object(self, name: ast.Name) -> str:
        obj = self.things.add(name.text)
        self.objects.add(obj)
        return obj

    def _container(self, name: ast.Name) -> str:
        container = self.things.add(name.text)
        self.containers.add(container)
        return container

    # ------------------------------------------------------------------ actions
    def _put_action(self, agent: str, obj: str, container: str) -> Action:
        """`put(i, c, b)` is `i: +In(c, b)` (Section 5.1)."""
        return Action(agent, frozenset({Assignment(in_atom(obj, container), True)}))

    def _removal(self, agent: str, obj: str) -> Action:
        """`pickup(i, c)` names no container: `i: {-In(c, x) | every container x}`."""
        return Action(agent, frozenset(Assignment(in_atom(obj, x), False) for x in sorted(self.containers)))

    def _act(self, action: ActionSpec) -> None:
        self.started = True
        self.events += 1
        if isinstance(action, Action):
            for a in action.assignments:
                obj, container = a.atom.args  # type: ignore[union-attr]
                if a.positive:
                    self.location[obj] = container
                elif self.location.get(obj) == container:
                    del self.location[obj]
        self.engine.apply(action)

    def _restart(self) -> None:
        """Rebuild the initial state s0 from the facts and presence stated so far."""
        seeing = [Sees(i, j) for i in self._initial_present for j in self._initial_present if i != j]
        facts = [in_atom(o, c) for o, c in self.location.items()]
        self.engine = self.engine_factory(list(self.agents), facts + seeing)
