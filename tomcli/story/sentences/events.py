"""The story's events as DEL actions (Section 5.1), one handler per kind of sentence.

- `i enters` / `i leaves` (the one room) change the set Φ of present agents: a public
  `PresenceChange`.  With named rooms they are i's own actions on who sees whom in that
  room (`tomcli.story.rooms`); entering a room while in another is leaving it first.
- `i puts c in b` is `put(i, c, b)` = `i: +In(c, b)`; `i hides c in b` moves c to b, observed
  by i alone; `i takes c (out of b)` is
  `pickup(i, c)` = `i: {-In(c, x) | every container x}`, which names no container;
  `i moves c to b` is the pickup followed by the put.
- Before the first event, `A and B are in the room.` and `The c is in the b.` describe
  the initial state s0 (the agents present see each other); after it, a fact is narrated
  (`tomcli.story.rooms.narrated`) and, with named rooms, `A is in the r.` is exactly
  `A enters the r.` unless A is there.  `The b is in the r.` places a container in a room.
- `X looked in the C.` and, with open containers, entering a room show the true `In`
  facts of those containers.

Every handler checks reality first (`tomcli.story.checks`) and only then changes the
world and acts.  Each registers, with it, what explanations say of its sentences
(`tomcli.story.handlers.Explained`).
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.logic.actions import Action, Assignment
from tomcli.logic.formulas import Sees, in_atom
from tomcli.memo import CACHE_SIZE
from tomcli.story import checks, english
from tomcli.story.handlers import Event, Explained, Naming, StoryContext, event_of, handles
from tomcli.story.names import name_key
from tomcli.story.rooms import UNNAMED, entering, leaving, narrated, seeing
from tomcli.story.sentences import contents
from tomcli.story.world import World


# Put and removal actions, made once: stories repeat them (no new object per event), and an
# engine recognises the very same X again (its hash is kept) without comparing assignments.
@lru_cache(maxsize=CACHE_SIZE)
def put_assignments(obj: str, container: str) -> frozenset[Assignment]:
    """`put(i, c, b)` is `i: +In(c, b)` (Section 5.1)."""
    return frozenset({Assignment(in_atom(obj, container), True)})


@lru_cache(maxsize=CACHE_SIZE)
def removal_assignments(obj: str, containers: frozenset[str]) -> frozenset[Assignment]:
    """`pickup(i, c)` names no container: `i: {-In(c, x) | every container x}`."""
    return frozenset(Assignment(in_atom(obj, x), False) for x in containers)


@lru_cache(maxsize=CACHE_SIZE)
def put_action(agent: str, obj: str, container: str) -> Action:
    return Action(agent, put_assignments(obj, container))


@lru_cache(maxsize=CACHE_SIZE)
def removal_action(agent: str, obj: str, containers: frozenset[str]) -> Action:
    return Action(agent, removal_assignments(obj, containers))


# ---------------------------------------------------------------------- comings and goings


def _entering(agents: Sequence[ast.Name], container: str, name: Naming) -> Event:
    """Open containers: entering shows what is inside them."""
    who = english.listing(name(agent) for agent in agents)
    return who, f"come in and see inside {container}", f"came in and saw inside {container}"


def _acting_agent(s: ast.Enter | ast.Put | ast.Remove | ast.Move | ast.Look) -> str:
    """Who acts in a sentence of one agent, as written."""
    return s.agent.text


def _the_room(room: ast.Name | None) -> str:
    """A sentence's room in words: `the kitchen`, or `the room` where it names none."""
    return english.the(room.text) if room else "the room"


def _entered(s: ast.Enter) -> tuple[ast.Name, str]:
    """`Sally entered the kitchen`, as a coming or a change of sight; `came back` where the
    sentence named no room but its coming back."""
    return s.agent, "came back" if s.back and s.room is None else f"entered {_the_room(s.room)}"


def _left(s: ast.Leave) -> tuple[ast.Name, str]:
    """`Sally left the room`, as a going or a change of sight."""
    return s.agent, f"left {_the_room(s.room)}"


ENTERING = Explained(
    event=lambda s, _obj, container, _text, name: _entering((s.agent,), container, name),
    actor=_acting_agent,
    outing=lambda s: (s.agent, None if s.room is None else f"was in {english.the(s.room.text)}"),
    presence=lambda s: ((s.agent,), _entered(s)[1]),
    sight=_entered,
    shows=lambda s, world: (
        frozenset(world.containers_in(checks.room(world, s.room))) if world.open_containers else frozenset()
    ),
)
LEAVING = Explained(
    outing=lambda s: (s.agent, f"had left {_the_room(s.room)}"),
    presence=lambda s: ((s.agent,), _left(s)[1]),
    sight=_left,
)


@handles(ast.Enter, explained=ENTERING)
def enter(story: StoryContext, s: ast.Enter) -> None:
    world = story.world
    checks.whole_name(world, s.room, room=True)
    room = _returning_to(world, s) or checks.room(world, s.room)
    checks.outside(world, s.agent, room)
    _new_room(story, s.room, room)
    world.add_room(room)
    agent = story.agent(s.agent)
    if agent in world.present:  # in another room (Hi-ToM): leaving it is part of going
        where = world.rooms.agent_room.get(agent, UNNAMED)
        story.act(leaving(agent, world.rooms.occupants(where)))
    world.arrive(agent, room)
    if room == UNNAMED:
        story.act(world.presence_change(agent))
    else:
        story.act(entering(agent, world.rooms.occupants(room)))
    if world.open_containers:
        look(story, agent, world.containers_in(room))


@handles(ast.Leave, explained=LEAVING)
def leave(story: StoryContext, s: ast.Leave) -> None:
    """`i leaves [the r]`; going out of the story (`Maxi goes home.`), or leaving with no room
    named (`Ravi went out.`, `Ravi left the room.`), with named rooms, the room i is in: there is
    only one it can leave."""
    world = story.world
    checks.whole_name(world, s.room, room=True)
    unsaid = s.room is None or name_key(s.room.text) == UNNAMED  # `left the room`, `went out`
    if unsaid and world.rooms.named:
        checks.present(world, s.agent, "leave a room")
    here = world.rooms.agent_room.get(world.agents.get(s.agent.text) or "") if s.out or unsaid else None
    room = here if here is not None and world.rooms.named else checks.room(world, s.room)
    agent = checks.leaving(world, s.agent, room)
    if room == UNNAMED:
        world.depart(agent)
        story.act(world.presence_change(agent))
    else:
        occupants = world.rooms.occupants(room)  # before i left
        world.depart(agent)
        story.act(leaving(agent, occupants))


def _gone_to(s: ast.GoTo) -> str:
    return f"went to {english.the(s.place.text)}"


GOING = Explained(
    event=lambda s, _obj, container, _text, name: _entering((s.agent,), container, name),
    actor=lambda s: s.agent.text,
    outing=lambda s: (s.agent, f"had gone to {english.the(s.place.text)}"),
    presence=lambda s: ((s.agent,), _gone_to(s)),
    sight=lambda s: (s.agent, _gone_to(s)),
    shows=lambda s, world: _shown_going(s, world),
)


def _shown_going(s: ast.GoTo, world: World) -> frozenset[str]:
    """Going to a named room shows its containers as entering it does; leaving the one room, none."""
    entering_shows = ENTERING.shows
    if not world.rooms.named or entering_shows is None:
        return frozenset()
    return entering_shows(ast.Enter(s.agent, s.place), world)


@handles(ast.GoTo, explained=GOING)
def go_to(story: StoryContext, s: ast.GoTo) -> None:
    """`Maxi goes to the playground.`: entering it where the story names its rooms; in the paper's
    one room (`the room`, no other named), a place elsewhere, so Maxi leaves the room."""
    elsewhere = story.world.rooms.named is False and name_key(s.place.text) != UNNAMED
    story.tell_part(
        ast.Leave(s.agent, None, s.span, out=True) if elsewhere else ast.Enter(s.agent, s.place, s.span)
    )


def _together_event(s: ast.Together, obj: str, container: str, text: str, name: Naming) -> Event:
    """`… puts the marble in the basket and leaves`, `While Sally is away, …`: the action is the
    event; several coming in together see inside open containers."""
    first = s.statements[0]
    if not isinstance(first, ast.Enter):
        return event_of(first, obj, container, text, name)
    return _entering([part.agent for part in s.statements if isinstance(part, ast.Enter)], container, name)


@handles(ast.Together, explained=Explained(event=_together_event))
def together(story: StoryContext, s: ast.Together) -> None:
    """`Liam, Jack and Hannah entered the pantry.`: one after another, as written."""
    for statement in s.statements:
        story.tell_part(statement)


@handles(ast.Away)
def away(story: StoryContext, s: ast.Away) -> None:
    """`While Sally is away, Anne …`: refused if Sally saw Anne do it."""
    actor = story.world.agents.get(s.actor.text) if s.actor is not None else None
    checks.away(story.world, s.agent, actor, lambda agent: actor is None or story.holds(Sees(agent, actor)))


@handles(ast.Saw)
def saw(story: StoryContext, s: ast.Saw) -> None:
    """`Sally saw Anne put …`: refused unless Sally sees Anne (she is in the room, or watching)."""
    actor = story.world.agents.get(s.actor.text) or s.actor.text
    checks.saw(
        story.world,
        s.agent,
        actor,
        story.holds(Sees(story.world.agents.get(s.agent.text) or s.agent.text, actor)),
    )


@handles(ast.Stay)
def stay(story: StoryContext, s: ast.Stay) -> None:
    checks.staying(story.world, s.agent, checks.room(story.world, s.room))


@handles(
    ast.Presence,
    explained=Explained(presence=lambda s: (s.agents, f"was in {_the_room(s.room)} from the start")),
)
def presence(story: StoryContext, s: ast.Presence) -> None:
    """Who is where before the first event; after it, with named rooms, narrated presence."""
    if story.started and story.world.rooms.named:
        _narrated_presence(story, s)
        return
    checks.setup(story.started, s.agents[0], "who is in the room")
    checks.different_agents(s.agents)
    room = checks.room(story.world, s.room)
    _new_room(story, s.room, room)
    story.world.add_room(room)
    for name in s.agents:
        story.world.start_in(story.agent(name), room)
    story.restart()


def _returning_to(world: World, s: ast.Enter) -> str | None:
    """`Sally comes back.` in a story with named rooms: the room she last left, if she left one."""
    agent = world.agents.get(s.agent.text)
    if s.room is not None or not s.back or not world.rooms.named or agent is None:
        return None
    return world.rooms.left.get(agent)


def _new_room(story: StoryContext, name: ast.Name | None, room: str) -> None:
    """A room a sentence names, as `checks.room` read it: a new one a slip from a known one is warned of."""
    if name is not None and room != UNNAMED:
        story.new_room(name)


def _narrated_presence(story: StoryContext, s: ast.Presence) -> None:
    """`Alexander is in the hall.` mid-story: exactly `Alexander entered the hall.` if he was not."""
    room = checks.room(story.world, s.room)
    for name in s.agents:
        agent = story.world.agents.get(name.text)
        if agent is None or story.world.room_of(agent) != room:
            story.tell_part(ast.Enter(name, s.room, s.span))


# ---------------------------------------------------------------------- objects


def _put_event(s: ast.Put, obj: str, _container: str, _text: str, name: Naming) -> Event:
    done = f"put {obj} {s.at.value} {english.the(s.container.text)}"  # `on the shelf`, as written
    return name(s.agent), done, done


@handles(
    ast.Put,
    explained=Explained(event=_put_event, actor=_acting_agent, placed=lambda s: (s.obj, s.container)),
)
def put(story: StoryContext, s: ast.Put) -> None:
    """`i puts c in b`; with named rooms, c in another container is moved (`Kofi placed the pear in
    the basket.`: taken from where it was, as the benchmarks' writers mean it)."""
    world = story.world
    checks.present(world, s.agent, "put anything anywhere")
    checks.whole_name(world, s.obj)
    checks.whole_name(world, s.container)
    if world.rooms.named and world.things.get(s.obj.text) in world.location:
        _move(story, s.agent, s.obj, s.container)
        world.said_at(story.container(s.container), s.at)
        return
    checks.unplaced(world, s)
    _placeable(world, s.obj, s.container)
    checks.reachable(world, s.agent, [s.container])
    use(story, s.agent, [s.container])
    agent, obj, container = story.agent(s.agent), story.obj(s.obj), story.container(s.container)
    story.act(put_action(agent, obj, container))
    world.said_at(container, s.at)


def _hide_event(s: ast.Hide, obj: str, _container: str, _text: str, name: Naming) -> Event:
    where = english.the(s.container.text)
    return name(s.agent), f"hide {obj} in {where}", f"hid {obj} in {where}"


@handles(
    ast.Hide,
    explained=Explained(
        event=_hide_event,
        actor=_acting_agent,
        placed=lambda s: (s.obj, s.container),
        witnessed=lambda s: ((s.agent,), True),  # as if it said `… and no one else saw it`
    ),
)
def hide(story: StoryContext, s: ast.Hide) -> None:
    """`i hides c in b`: `{+In(c, b)} ∪ {−In(c, x) | x ≠ b}` (taken from wherever it was, then
    put in b), observed by i alone: Definition 3 with the observers {i}.  Everyone else, present
    or not, moves to the copy where nothing happened, and i believes they all still believe
    what they did."""
    world = story.world
    checks.present(world, s.agent, "hide anything anywhere")
    _placeable(world, s.obj, s.container)
    used = [_source(story, s.obj), s.container] if world.rooms.named else [s.container]
    checks.reachable(world, s.agent, used)
    use(story, s.agent, used)
    agent, obj, container = story.agent(s.agent), story.obj(s.obj), story.container(s.container)
    story.act(narrated(obj, container, sorted(world.containers), frozenset({agent})))


def _placeable(world: World, obj: ast.Name, container: ast.Name) -> None:
    """Refuse putting an object in itself, in something inside it, or putting a room anywhere."""
    checks.distinct(obj, container)
    checks.not_a_room(world, obj)
    checks.acyclic(world, obj, container)


def _remove_event(s: ast.Remove, obj: str, _container: str, _text: str, name: Naming) -> Event:
    """As the sentence said it: the atom's container may be another."""
    if s.container is None:
        return name(s.agent), f"pick up {obj}", f"picked up {obj}"
    source = english.the(s.container.text)
    return name(s.agent), f"take {obj} out of {source}", f"took {obj} out of {source}"


@handles(ast.Remove, explained=Explained(event=_remove_event, actor=_acting_agent))
def remove(story: StoryContext, s: ast.Remove) -> None:
    world = story.world
    checks.present(world, s.agent, "take anything")
    checks.whole_name(world, s.obj)
    if s.container is not None:
        checks.located(world, world.resolve_thing(s.obj), s.container)
    if world.rooms.named:  # only named rooms put a container out of reach (`_source` costs a name)
        source = [_source(story, s.obj)]
        checks.reachable(world, s.agent, source)
        use(story, s.agent, source)
    agent, obj = story.agent(s.agent), story.obj(s.obj, supposed=True)  # taken from where it was
    story.act(removal_action(agent, obj, story.world.containers))


def _move_event(s: ast.Move, obj: str, _container: str, _text: str, name: Naming) -> Event:
    target = english.the(s.target.text)
    return name(s.agent), f"move {obj} to {target}", f"moved {obj} to {target}"


@handles(
    ast.Move,
    explained=Explained(event=_move_event, actor=_acting_agent, placed=lambda s: (s.obj, s.target)),
)
def move(story: StoryContext, s: ast.Move) -> None:
    world = story.world
    checks.present(world, s.agent, "move anything")
    checks.whole_name(world, s.obj)
    checks.whole_name(world, s.target)
    if s.source is not None:
        checks.located(world, world.resolve_thing(s.obj), s.source)
    if s.carried:
        checks.into_a_container(world, s.obj, s.target)
    _move(story, s.agent, s.obj, s.target)
    world.said_at(story.container(s.target), s.at)


def _move(story: StoryContext, agent_name: ast.Name, obj_name: ast.Name, target: ast.Name) -> None:
    """The pickup of the object from wherever it is, then its put into `target`."""
    world = story.world
    _placeable(world, obj_name, target)
    if world.rooms.named:  # as in `remove`
        used = [_source(story, obj_name), target]
        checks.reachable(world, agent_name, used)
        use(story, agent_name, used)
    agent, obj = story.agent(agent_name), story.obj(obj_name, supposed=True)  # moved from where it was
    container = story.container(target)
    story.act(removal_action(agent, obj, story.world.containers))
    story.act(put_action(agent, obj, container))


def fact_event(obj: ast.Name, container: ast.Name, at: ast.At = ast.At.inside) -> Event:
    """A fact narrated or noticed, as its sentence told it (`on the shelf`, too; the atom may be
    another container's, which the fact takes the object out of): no one did it."""
    was = english.be(obj.text, past=True)
    where = f"{english.the(obj.text)} {was} {at.value} {english.the(container.text)}"
    return None, f"that {where}", where


@handles(
    ast.Fact,
    explained=Explained(
        event=lambda s, *_: fact_event(s.obj, s.container, s.at), placed=lambda s: (s.obj, s.container)
    ),
)
def fact(story: StoryContext, s: ast.Fact) -> None:
    """Where a container is, where an object is at the start, a fact narrated mid-story, or what a
    container everyone believes to hold something else really holds (`contents.real_contents`)."""
    world = story.world
    if not (world.believed and contents.real_contents(story, s)):
        _fact(story, s)
    world.said_at(world.things.get(s.container.text), s.at)


def _fact(story: StoryContext, s: ast.Fact) -> None:
    world = story.world
    taken = world.read_as_room(s.container) and world.things.get(s.obj.text) not in world.objects
    named = (taken or s.container.text in world.room_names) and not _object_in_container(world, s)
    # `… the box in the kitchen` says the kitchen is a room, unless the story has read the box as an
    # object so far (`The box is in the kitchen.` before the kitchen was shown a room: re-read later)
    said = s.room and world.things.get(s.obj.text) not in world.objects
    names_a_room = named or said
    if names_a_room or world.things.get(s.obj.text) in world.containers:
        _placement(story, s)
    elif story.started:
        narrate(story, s)
    else:
        checks.initially(world, s)
        _placeable(world, s.obj, s.container)
        obj, container = story.obj(s.obj), story.container(s.container)
        world.locate(obj, container)
        story.restart()


def _object_in_container(world: World, s: ast.Fact) -> bool:
    """`The apple is in the pantry.` with a pantry that is a room and a container: the container
    (but `The pantry is in the pantry.` places the container pantry in the room); and so with a
    pantry that is only a room, once a later sentence showed the apple is an object (`Story` reads
    the story again then)."""
    if world.read_as_object(s.obj):
        return True
    obj, container = world.things.get(s.obj.text), world.things.get(s.container.text)
    return container in world.containers and obj not in world.containers


def _placement(story: StoryContext, s: ast.Fact) -> None:
    """`The green_bucket is in the front_yard.`: where a container is, for good."""
    room = checks.room(story.world, s.container)
    checks.placement(story.world, s, room)
    _new_room(story, s.container, room)
    story.world.add_room(room)
    container = story.placed_container(s.obj)
    if room != UNNAMED:
        story.place(container, room)


def narrate(story: StoryContext, s: ast.Fact, witnesses: frozenset[str] | None = None) -> None:
    """`The o is in the c.` mid-story: seen by `witnesses`, by default the agents where c is;
    refused if it contradicts reality."""
    checks.narration(story.world, s)
    checks.not_a_room(story.world, s.obj)
    checks.acyclic(story.world, s.obj, s.container)
    obj, container = story.obj(s.obj), story.container(s.container)
    every = sorted(story.world.containers)
    seen_by = _witnesses(story, container) if witnesses is None else witnesses
    story.act(narrated(obj, container, every, seen_by))


def _witnesses(story: StoryContext, container: str) -> frozenset[str]:
    """Who sees a narrated fact: the agents in the container's room (guessed if unknown)."""
    world = story.world
    if not world.rooms.named:
        return frozenset(world.present)
    room = world.rooms.room_of(container)
    if room is None:
        room = world.rooms.likely_room()
        if room is None:
            return frozenset()
        world.guess(container, room)
    return world.rooms.occupants(room)


# ---------------------------------------------------------------------- seeing


def _look_event(s: ast.Look, _obj: str, container: str, _text: str, name: Naming) -> Event:
    return name(s.agent), f"look in {container}", f"looked in {container}"


@handles(
    ast.Look,
    explained=Explained(
        event=_look_event,
        actor=_acting_agent,
        shows=lambda s, world: frozenset({world.things.get(s.container.text) or s.container.text}),
    ),
)
def looked(story: StoryContext, s: ast.Look) -> None:
    checks.present(story.world, s.agent, "look into anything")
    checks.reachable(story.world, s.agent, [s.container])
    use(story, s.agent, [s.container])
    agent, container = story.agent(s.agent), story.container(s.container, supposed=True)
    held = sorted(o for o, c in story.world.location.items() if c == container)
    if s.empty and held:
        raise pointing_at(
            f"{english.the(container)} is not empty: {english.listing(map(english.the, held))} "
            f"{english.be(held[0]) if len(held) == 1 else 'are'} in it",
            s.container,
            hint=f"to see what it holds: '{s.agent.text} looks in {english.the(container)}.'",
        )
    look(story, agent, [container])


def look(story: StoryContext, agent: str, containers: list[str]) -> None:
    """The look action of `tomcli.story.rooms`: the true `In` facts of these containers."""
    world = story.world
    assignments = seeing(containers, world.location, sorted(world.objects), sorted(world.containers))
    if assignments:
        story.act(Action(agent, assignments))


@handles(
    ast.Gaze,
    explained=Explained(
        outing=lambda s: (s.agent, "had looked away" if s.away else None),
        sight=lambda s: (s.agent, f"looked {'away' if s.away else 'back'}"),
    ),
)
def gaze(story: StoryContext, s: ast.Gaze) -> None:
    """`i looks away` is `i: {−i◁k | k ∈ Φ_r − {i}}`, `i looks back` the same with `+`.

    By Definition 3 it is observed by whoever sees i (the room's agents: they still see her)
    and by i, since obs(X) = {i}; after it, i observes none of their actions.  A later coming
    or going makes everyone present see each other again (Section 5.1's public presence).
    """
    world = story.world
    checks.present(world, s.agent, "look away" if s.away else "look back")
    agent = story.agent(s.agent)
    room = world.room_of(agent)
    others = world.present if room == UNNAMED else world.rooms.occupants(room or UNNAMED)
    assignments = frozenset(Assignment(Sees(agent, k), not s.away) for k in others if k != agent)
    if assignments:
        story.act(Action(agent, assignments))


@handles(ast.Setting)
def setting(story: StoryContext, s: ast.Setting) -> None:
    checks.setup(story.started, s.name, "'The containers are open.'")
    story.world.set_open_containers(s.open_containers)


ATTITUDES = {"liking": True, "disliking": False}  # the asides that tell how someone feels about a thing


@handles(ast.Aside)
def aside(story: StoryContext, s: ast.Aside) -> None:
    """A sentence that changes no belief: recognised, and kept out of the engine (the things it
    names are introduced, for a later `Sally takes the marble.`); a liking or a disliking is
    remembered (`Does Anne like the apple?`)."""
    story.world.mention(s.mentioned_things)
    likes = ATTITUDES.get(s.kind)
    if likes is not None and s.mentioned_agents and s.mentioned_things:
        story.world.feel(s.mentioned_agents[0].text, s.mentioned_things[0].text, likes)


# ---------------------------------------------------------------------- using containers


def use(story: StoryContext, agent_name: ast.Name, containers: Sequence[ast.Name | None]) -> None:
    """With named rooms, the first use of a container places it in the agent's room
    (`checks.reachable` has made sure the others are there)."""
    if not story.world.rooms.named:
        return
    here = story.world.rooms.agent_room[story.agent(agent_name)]
    for name in containers:
        if name is not None:
            story.place(story.container(name), here)


def _source(story: StoryContext, obj: ast.Name) -> ast.Name | None:
    """The container an object really is in, as a name (to check it is within reach)."""
    thing = story.world.things.get(obj.text)
    where = story.world.location.get(thing) if thing is not None else None
    return ast.Name(where, obj.span) if where else None
