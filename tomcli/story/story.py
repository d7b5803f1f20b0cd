"""The story: events in the story language become DEL actions on a belief engine.

`Story` checks each sentence against reality (who is in the room, where each object
is) before it changes anything, so a refused sentence leaves the story as it was.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from tomcli.errors import TomError, pointing_at
from tomcli.language import ast
from tomcli.logic.actions import Action, ActionSpec, Assignment, PresenceChange, Witnessed
from tomcli.logic.engines import BeliefEngine, ViewEngine
from tomcli.logic.formulas import Atom, Sees, in_atom
from tomcli.story import telling
from tomcli.story.names import name_key
from tomcli.story.rooms import UNNAMED, entering, leaving, narrated, seeing
from tomcli.story.world import World

EngineFactory = Callable[[Iterable[str], Iterable[Atom | Sees]], BeliefEngine]
THE_ROOM = "room"


def the(name: str) -> str:
    """`box 1` reads well bare; `basket` wants an article."""
    return name if name.split()[-1].isdigit() else f"the {name}"


class Story:
    """Entities, who is present, where things really are, and the belief engine."""

    def __init__(self, engine: EngineFactory = ViewEngine, open_containers: bool = False) -> None:
        self.engine_factory = engine
        self._open_by_default = open_containers
        self.world = World(open_containers)
        self._told: list[ast.Statement] = []  # to re-read the story when a container's room shows
        self.started = False
        self.events = 0
        self._initial_present: list[str] = []
        self.engine: BeliefEngine = engine([], [])
        self.initial_facts: list[Atom | Sees] = []
        self.history: list = []  # every action so far, to replay on a more general engine
        self.conversation = telling.Conversation()  # watching, telling and trust (issue 8)
        # X of put and removal actions, made once: stories repeat them, and an engine
        # recognises the very same X again (its hash is kept) without comparing assignments.
        self._puts: dict[tuple[str, str], frozenset[Assignment]] = {}
        self._removals: dict[tuple[str, frozenset[str]], frozenset[Assignment]] = {}
        self._handlers = {
            ast.Enter: self._enter,
            ast.Leave: self._leave,
            ast.Put: self._put,
            ast.Remove: self._remove,
            ast.Move: self._move,
            ast.Fact: self._fact,
            ast.Presence: self._presence,
            ast.Together: self._together,
            ast.Look: self._looked,
            ast.Setting: self._setting,
            ast.Aside: self._aside,
            ast.Stay: self._stay,
        }

    # ------------------------------------------------------------------ telling
    def tell(self, statement: ast.Statement) -> None:
        """Apply one story sentence, or raise `TomError` and change nothing."""
        self._tell(statement)
        self._told.append(statement)

    def _tell(self, statement: ast.Statement) -> None:
        if isinstance(statement, ast.Conversation):
            telling.handle(self, statement)
            return
        self._handlers[type(statement)](statement)

    def _enter(self, s: ast.Enter) -> None:
        room = self._room(s.room)
        agent = self.world.agents.get(s.agent.text)
        where = self.world.rooms.agent_room.get(agent, THE_ROOM)  # type: ignore[arg-type]
        if agent in self.world.present and where == room:
            raise pointing_at(
                f"{agent} is already in the {where}",
                s.agent,
                expected=f"{agent} outside the {where}",
                hint=f"{agent} must leave before entering again",
            )
        agent = self._agent(s.agent)
        if agent in self.world.present:  # in another room (Hi-ToM): leaving it is part of going
            self._act(leaving(agent, self.world.rooms.occupants(where)))
        self.world.present.add(agent)
        if room == UNNAMED:
            self._act(PresenceChange(agent, frozenset(self.world.present)))
        else:
            self.world.rooms.enter(agent, room)
            self._act(entering(agent, self.world.rooms.occupants(room)))
        if self.world.open_containers:
            self._look(agent, self._containers_in(room))

    def _leave(self, s: ast.Leave) -> None:
        room = self._room(s.room)
        agent = self.world.agents.get(s.agent.text)
        here = self.world.rooms.agent_room.get(agent) if room != UNNAMED else room  # type: ignore[arg-type]
        if agent not in self.world.present or here != room:
            who = agent or s.agent.text
            elsewhere = f" (but in the {here})" if agent in self.world.present else ""
            raise pointing_at(
                f"{who} is not in the {room}{elsewhere}, so cannot leave it",
                s.agent,
                expected=f"{who} in the {room}",
                hint=f"write '{who} enters the {room}.' first",
            )
        self.world.present.discard(agent)
        if room == UNNAMED:
            self._act(PresenceChange(agent, frozenset(self.world.present)))
        else:
            occupants = self.world.rooms.occupants(room)
            self.world.rooms.leave(agent)
            self._act(leaving(agent, occupants))

    def _put(self, s: ast.Put) -> None:
        self.check_present(s.agent, "put anything anywhere")
        obj = self.world.things.get(s.obj.text)
        if obj in self.world.location:
            where = self.world.location[obj]
            raise pointing_at(
                f"the {obj} is already in {the(where)}",
                s.obj,
                expected=f"an object in no container (the {obj} is in {the(where)})",
                hint=f"to take it elsewhere, write '{s.agent.text} moves the {obj} "
                f"to {the(s.container.text)}.'",
            )
        self._check_distinct(s.obj, s.container)
        self._reach(s.agent, [s.container])
        agent, obj, container = self._agent(s.agent), self._object(s.obj), self._container(s.container)
        self._act(self._put_action(agent, obj, container))

    def _remove(self, s: ast.Remove) -> None:
        self.check_present(s.agent, "take anything")
        if s.container is not None:
            self._check_location(self.world.resolve_thing(s.obj), s.container)
        self._reach(s.agent, [self._source(s.obj)])
        agent, obj = self._agent(s.agent), self._object(s.obj)
        self._act(self._removal(agent, obj))

    def _move(self, s: ast.Move) -> None:
        self.check_present(s.agent, "move anything")
        if s.source is not None:
            self._check_location(self.world.resolve_thing(s.obj), s.source)
        self._check_distinct(s.obj, s.target)
        self._reach(s.agent, [self._source(s.obj), s.target])
        agent, obj = self._agent(s.agent), self._object(s.obj)
        container = self._container(s.target)
        self._act(self._removal(agent, obj))
        self._act(self._put_action(agent, obj, container))

    def _fact(self, s: ast.Fact) -> None:
        if (
            self.world.things.get(s.container.text) in self.world.rooms.known
            or self.world.things.get(s.obj.text) in self.world.containers
        ):
            self._placement(s)
            return
        if self.started:
            self._narrate(s)
            return
        obj = self.world.things.get(s.obj.text)
        if obj in self.world.location and self.world.location[obj] != self.world.things.get(s.container.text):
            raise pointing_at(
                f"the {obj} is already said to be in {the(self.world.location[obj])}",
                s.obj,
                hint="an object is in one container at a time",
            )
        obj, container = self._object(s.obj), self._container(s.container)
        self.world.location[obj] = container
        self.world.first_location.setdefault(obj, container)
        self._restart()

    def _presence(self, s: ast.Presence) -> None:
        self._check_setup(s.agents[0], "who is in the room")
        room = self._room(s.room)
        for name in s.agents:
            agent = self._agent(name)
            self.world.present.add(agent)
            if room != UNNAMED:
                self.world.rooms.enter(agent, room)
            if agent not in self._initial_present:
                self._initial_present.append(agent)
        self._restart()

    # ------------------------------------------------------------------ rooms and seeing
    def _together(self, s: ast.Together) -> None:
        """`Liam, Jack and Hannah entered the pantry.`: one after another, as written."""
        for done, statement in enumerate(s.statements):
            try:
                self._tell(statement)
            except TomError:
                if done:
                    self._reread()  # undo the ones before: a refused sentence changes nothing
                raise

    def _looked(self, s: ast.Look) -> None:
        self.check_present(s.agent, "look into anything")
        self._reach(s.agent, [s.container])
        agent, container = self._agent(s.agent), self._container(s.container)
        self._look(agent, [container])

    def _setting(self, s: ast.Setting) -> None:
        self._check_setup(s.name, "'The containers are open.'")
        self.world.open_containers = s.open_containers

    def _aside(self, s: ast.Aside) -> None:
        """A sentence that changes no belief: recognised, and kept out of the engine."""

    def _stay(self, s: ast.Stay) -> None:
        room = self._room(s.room)
        agent = self.world.agents.get(s.agent.text)
        here = self.world.rooms.agent_room.get(agent) if room != UNNAMED else room  # type: ignore[arg-type]
        if agent not in self.world.present or here != room:
            raise pointing_at(
                f"{agent or s.agent.text} is not in the {room}",
                s.agent,
                hint=f"write '{s.agent.text} entered the {room}.' first",
            )

    def _look(self, agent: str, containers: list[str]) -> None:
        """The look action of `tomcli.story.rooms`: the true `In` facts of these containers."""
        assignments = seeing(
            containers, self.world.location, sorted(self.world.objects), sorted(self.world.containers)
        )
        if assignments:
            self._act(Action(agent, assignments))

    def _narrate(self, s: ast.Fact) -> None:
        """`The o is in the c.` mid-story: seen by the agents where c is; refused if it contradicts."""
        obj, where = self.world.things.get(s.obj.text), self.world.things.get(s.container.text)
        if obj in self.world.location and self.world.location[obj] != where:
            raise pointing_at(
                f"the {obj} is in {the(self.world.location[obj])}, not {the(s.container.text)}",
                s.container,
                hint=f"to tell of a move, name the mover: 'Sally moves the {obj} to the {s.container.text}.'",
            )
        if obj in self.world.objects and obj not in self.world.location:
            raise pointing_at(
                f"the {obj} was taken out and is in no container now",
                s.obj,
                hint=f"say who put it there: 'Sally puts the {obj} in {the(s.container.text)}.'",
            )
        self._check_distinct(s.obj, s.container)
        obj, container = self._object(s.obj), self._container(s.container)
        self._act(narrated(obj, container, sorted(self.world.containers), self._witnesses(container)))

    def _witnesses(self, container: str) -> frozenset[str]:
        """Who sees a narrated fact: the agents in the container's room (guessed if unknown)."""
        if not self.world.rooms.named:
            return frozenset(self.world.present)
        room = self.world.rooms.room_of(container)
        if room is None:
            room = self.world.rooms.likely_room()
            if room is None:
                return frozenset()
            self.world.rooms.guessed[container] = room
        return self.world.rooms.occupants(room)

    def _placement(self, s: ast.Fact) -> None:
        """`The green_bucket is in the front_yard.`: where a container is, for good."""
        room = self._room(s.container)
        if self.world.things.get(s.obj.text) in self.world.objects:
            raise pointing_at(
                f"the {s.obj.text} is an object, not a container",
                s.obj,
                hint=f"say which container it is in: 'The {s.obj.text} is in the box.'",
            )
        container = self._container(s.obj)
        placed = self.world.rooms.container_room.get(container)
        if room != UNNAMED and placed not in (None, room):
            raise pointing_at(
                f"the {container} is in the {placed}", s.container, hint="containers do not move"
            )
        if room != UNNAMED:
            self._place(container, room)

    def _room(self, name: ast.Name | None) -> str:
        """The room a sentence names: a story names its rooms throughout, or has the one room."""
        named = name is not None and name_key(name.text) != THE_ROOM
        if self.world.rooms.named is None:
            self.world.rooms.named = named
        if named and not self.world.rooms.named:
            raise pointing_at(
                f"this story has one unnamed room, so not the '{name.text}'",
                name,  # type: ignore[union-attr]
                hint="write 'the room' (or no room) throughout, or name every room",
            )
        if not named:
            if self.world.rooms.named:
                first = sorted(self.world.rooms.known)[0]
                raise pointing_at(
                    "this story names its rooms: say which one", name, hint=f"e.g. '... the {first}.'"
                )
            return UNNAMED
        room = self.world.things.add(name.text)  # type: ignore[union-attr]
        if room in self.world.objects or room in self.world.containers:
            raise pointing_at(f"the {room} is an object or container, not a room", name)
        self.world.rooms.known.add(room)
        return room

    def _containers_in(self, room: str) -> list[str]:
        if room == UNNAMED:
            return sorted(self.world.containers)
        return self.world.rooms.containers_in(room, self.world.containers)

    def _source(self, obj: ast.Name) -> ast.Name | None:
        """The container an object really is in, as a name (for `_reach`)."""
        where = self.world.location.get(self.world.things.get(obj.text))  # type: ignore[arg-type]
        return ast.Name(where, obj.span) if where else None

    def _reach(self, agent_name: ast.Name, containers: list[ast.Name | None]) -> None:
        """With named rooms, an agent uses only containers in its room; first use places one."""
        if not self.world.rooms.named:
            return
        agent = self.world.agents.get(agent_name.text)
        here = self.world.rooms.agent_room[agent]  # type: ignore[index]
        for name in containers:
            placed = self.world.rooms.container_room.get(self.world.things.get(name.text)) if name else None  # type: ignore[arg-type]
            if placed is not None and placed != here:
                raise pointing_at(
                    f"the {name.text} is in the {placed}, and {agent} is in the {here}",
                    name,  # type: ignore[union-attr]
                    hint=f"write '{agent} exited the {here}.' and '{agent} entered the {placed}.' first",
                )
        for name in containers:
            if name is not None:
                self._place(self._container(name), here)

    def _place(self, container: str, room: str) -> None:
        if container in self.world.rooms.container_room:
            return
        guess = self.world.rooms.guessed.pop(container, None)
        self.world.rooms.container_room[container] = room
        if guess is not None and guess != room:
            self._reread()

    def _reread(self) -> None:
        """Tell the story again from the start, now that a container's room is known.

        A fact narrated before its container was placed was seen by a guessed room;
        containers do not move, so the story is re-read as if that room had been known.
        """
        told, placed = self._told, dict(self.world.rooms.container_room)
        self.__init__(self.engine_factory, self._open_by_default)  # type: ignore[misc]
        self.world.rooms.container_room.update(placed)
        for statement in told:
            self.tell(statement)

    # ------------------------------------------------------------------ checks
    def check_present(self, name: ast.Name, doing: str) -> None:
        """Refuse an action by an agent who is not in any room, pointing at its name."""
        agent = self.world.agents.get(name.text)
        if agent not in self.world.present:
            who = agent or name.text
            named = sorted(self.world.rooms.known) if self.world.rooms.named else []
            where, room = ("any room", f"the {named[0]}") if named else ("the room", "the room")
            raise pointing_at(
                f"{who} is not in {where}, so cannot {doing}",
                name,
                expected=f"{who} in {where}",
                hint=f"write '{who} enters {room}.' first",
            )

    def _check_distinct(self, obj: ast.Name, container: ast.Name) -> None:
        if name_key(obj.text) == name_key(container.text):
            raise pointing_at(f"the {obj.text} cannot go inside itself", container)

    def _check_setup(self, name: ast.Name, what: str) -> None:
        if self.started:
            raise pointing_at(
                "the initial state can only be described before the first event",
                name,
                expected="a story event: enters, leaves, puts, removes, takes, picks up, moves",
                hint=f"move {what} to the top of the story",
            )

    def _check_location(self, obj: str, container: ast.Name) -> None:
        here = self.world.things.get(container.text)
        where = self.world.location.get(obj)
        if where != here:
            now = f"it is in {the(where)}" if where else "it is not in any container"
            raise pointing_at(
                f"the {obj} is not in {the(container.text)}: {now}",
                container,
                expected=f"the container the {obj} is in" + (f": {where}" if where else " (it is in none)"),
                hint="check the earlier sentences, or name the right container",
            )

    # ------------------------------------------------------------------ naming
    def _agent(self, name: ast.Name) -> str:
        if name.text in self.world.agents:
            return self.world.agents.get(name.text)  # type: ignore[return-value]
        agent = self.world.agents.add(name.text)
        self.engine.add_agent(agent)
        return agent

    def _object(self, name: ast.Name) -> str:
        obj = self.world.things.add(name.text)
        self.world.objects.add(obj)
        return obj

    def _container(self, name: ast.Name) -> str:
        container = self.world.things.add(name.text)
        self.world.containers.add(container)
        return container

    # ------------------------------------------------------------------ actions
    def _put_action(self, agent: str, obj: str, container: str) -> Action:
        """`put(i, c, b)` is `i: +In(c, b)` (Section 5.1)."""
        key = (obj, container)
        if key not in self._puts:
            self._puts[key] = frozenset({Assignment(in_atom(obj, container), True)})
        return Action(agent, self._puts[key])

    def _removal(self, agent: str, obj: str) -> Action:
        """`pickup(i, c)` names no container: `i: {-In(c, x) | every container x}`."""
        containers = frozenset(self.world.containers)
        key = (obj, containers)
        if key not in self._removals:
            self._removals[key] = frozenset(Assignment(in_atom(obj, x), False) for x in containers)
        return Action(agent, self._removals[key])

    def _act(self, action: ActionSpec) -> None:
        self.started = True
        self.events += 1
        if isinstance(action, (Action, Witnessed)):
            for a in action.assignments:
                if isinstance(a.atom, Sees):
                    continue
                obj, container = a.atom.args
                if a.positive:
                    self.world.location[obj] = container
                    self.world.first_location.setdefault(obj, container)
                elif self.world.location.get(obj) == container:
                    del self.world.location[obj]
        self.history.append(action)
        self.engine.apply(action)
        telling.after_action(self, action)

    def _restart(self) -> None:
        """Rebuild the initial state s0 from the facts and presence stated so far."""
        together = self.world.rooms.agent_room.get
        present = self._initial_present
        seeing = [Sees(i, j) for i in present for j in present if i != j and together(i) == together(j)]
        facts = [in_atom(o, c) for o, c in self.world.location.items()]
        self.initial_facts = facts + seeing
        self.engine = self.engine_factory(list(self.world.agents), self.initial_facts)
