"""Why a sentence is refused: the reality checks of the story layer, in one place.

Each check reads the world as told (and whatever else it is given), changes nothing, and
either returns what it found or raises `TomError` pointing at the words at fault.  The
sentence handlers (`sentences.py`, `telling.py`) run them before they change anything,
so that a refused sentence leaves the story as it was; the perception bridge asks the
same questions of the events it turns into sentences.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.story.english import the
from tomcli.story.names import name_key
from tomcli.story.rooms import UNNAMED
from tomcli.story.world import World

# ---------------------------------------------------------------------- who is where


def is_present(world: World, agent: str) -> bool:
    """Is the agent (however spelled) in a room?"""
    return world.agents.get(agent) in world.present


def present(world: World, name: ast.Name, doing: str, also: str | None = None) -> None:
    """Refuse an action by an agent who is not in any room (`also`: another way to write it, for the hint)."""
    if world.agents.get(name.text) in world.present:  # `is_present`, without a call: every action asks
        return
    who = world.agents.get(name.text) or name.text
    named = sorted(world.rooms.known) if world.rooms.named else []
    where, room = ("any room", f"the {named[0]}") if named else ("the room", "the room")
    raise pointing_at(
        f"{who} is not in {where}, so cannot {doing}",
        name,
        expected=f"{who} in {where}",
        hint=f"write '{who} enters {room}.' first" + (f", or {also}" if also else ""),
    )


def introduced(world: World, name: ast.Name, doing: str) -> None:
    """Refuse a sentence about an agent no earlier sentence brought into the story: it would make
    up one who, never having missed anything, believes whatever is so."""
    if world.agents.get(name.text) is not None:
        return
    raise pointing_at(
        f"{name.text} is not in the story yet, so cannot {doing}",
        name,
        expected="an agent the story has brought in",
        hint=f"bring {name.text} in first: '{name.text} is in the room.' or '{name.text} enters the room.'",
    )


def outside(world: World, name: ast.Name, room: str) -> None:
    """Refuse entering a room one is already in."""
    agent = world.agents.get(name.text)
    if agent is None or agent not in world.present:
        return
    where = world.rooms.agent_room.get(agent, UNNAMED)
    if where == room:
        raise pointing_at(
            f"{agent} is already in the {where}",
            name,
            expected=f"{agent} outside the {where}",
            hint=f"{agent} must leave before entering again",
        )


def leaving(world: World, name: ast.Name, room: str) -> str:
    """The agent who leaves `room`, who must be in it."""
    agent = world.agents.get(name.text)
    if agent is not None and _in(world, agent, room):
        return agent
    who = agent or name.text
    here = world.rooms.agent_room.get(agent) if agent is not None else None
    elsewhere = f" (but in the {here})" if agent in world.present else ""
    raise pointing_at(
        f"{who} is not in the {room}{elsewhere}, so cannot leave it",
        name,
        expected=f"{who} in the {room}",
        hint=f"write '{who} enters the {room}.' first",
    )


def away(world: World, name: ast.Name, actor: str | None, sees_actor: Callable[[str], bool]) -> None:
    """Refuse `While Sally is away, …` where Sally is in a room and sees the actor (if any)."""
    agent = world.agents.get(name.text)
    if agent is None or agent not in world.present or not sees_actor(agent):
        return
    where = f"in the room with {actor}" if actor is not None else "in the room"
    raise pointing_at(
        f"{agent} is {where}, so not away",
        name,
        expected=f"{agent} out of {actor}'s sight" if actor is not None else f"{agent} in no room",
        hint=f"write '{agent} leaves.' before this sentence",
    )


def saw(world: World, name: ast.Name, actor: str, sees_actor: bool) -> None:
    """Refuse `Sally saw Anne put …` where Sally does not see Anne."""
    if sees_actor:
        return
    agent = world.agents.get(name.text) or name.text
    raise pointing_at(
        f"{agent} does not see {actor}, so cannot have seen that",
        name,
        expected=f"{agent} in the room with {actor}, or watching {actor}",
        hint=f"write '{agent} enters the room.' before this sentence, or tell the action alone",
    )


def staying(world: World, name: ast.Name, room: str) -> None:
    """Refuse an agent staying in a room it is not in."""
    agent = world.agents.get(name.text)
    if agent is None or not _in(world, agent, room):
        raise pointing_at(
            f"{agent or name.text} is not in the {room}",
            name,
            hint=f"write '{name.text} entered the {room}.' first",
        )


def _in(world: World, agent: str, room: str) -> bool:
    here = world.rooms.agent_room.get(agent) if room != UNNAMED else room
    return agent in world.present and here == room


# ---------------------------------------------------------------------- rooms


def room(world: World, name: ast.Name | None) -> str:
    """The room a sentence names: a story names its rooms throughout, or has the one room."""
    named = name is not None and name_key(name.text) != UNNAMED
    story_names_rooms = named if world.rooms.named is None else world.rooms.named
    if name is not None and named and not story_names_rooms:
        raise pointing_at(
            f"this story has one unnamed room, so not the '{name.text}'",
            name,
            hint="write 'the room' (or no room) throughout, or name every room",
        )
    if name is None or not named:
        if story_names_rooms:
            first = sorted(world.rooms.known)[0]
            raise pointing_at(
                "this story names its rooms: say which one", name, hint=f"e.g. '... the {first}.'"
            )
        return UNNAMED
    return world.room_names.get(name.text) or name.text


def reachable(world: World, agent_name: ast.Name, containers: Sequence[ast.Name | None]) -> None:
    """With named rooms, an agent uses only containers in its room (or not yet placed)."""
    if not world.rooms.named:
        return
    agent = world.agents.get(agent_name.text)
    here = world.rooms.agent_room.get(agent) if agent is not None else None
    for name in containers:
        if name is None:
            continue
        container = world.things.get(name.text)
        placed = world.rooms.container_room.get(container) if container is not None else None
        if placed is not None and placed != here:
            raise pointing_at(
                f"the {name.text} is in the {placed}, and {agent} is in the {here}",
                name,
                hint=f"write '{agent} exited the {here}.' and '{agent} entered the {placed}.' first",
            )


def placement(world: World, s: ast.Fact, room: str) -> None:
    """`The c is in the r.`: c must be a container, and containers do not move."""
    if world.things.get(s.obj.text) in world.objects:
        raise pointing_at(
            f"the {s.obj.text} is an object, not a container",
            s.obj,
            hint=f"say which container it is in: 'The {s.obj.text} is in the box.'",
        )
    container = world.things.get(s.obj.text) or s.obj.text
    placed = world.rooms.container_room.get(container)
    if room != UNNAMED and placed not in (None, room):
        raise pointing_at(f"the {container} is in the {placed}", s.container, hint="containers do not move")


# ---------------------------------------------------------------------- where things are


def setup(started: bool, name: ast.Name, what: str) -> None:
    """Refuse describing the initial state once the story has begun."""
    if started:
        raise pointing_at(
            "the initial state can only be described before the first event",
            name,
            expected="a story event: enters, leaves, puts, removes, takes, picks up, moves",
            hint=f"move {what} to the top of the story",
        )


def different_agents(names: Sequence[ast.Name]) -> None:
    """Refuse a list that names one agent twice (`A, A and B are in the room.`)."""
    seen: set[str] = set()
    for name in names:
        if name_key(name.text) in seen:
            raise pointing_at(f"{name.text} is named twice", name, hint="name each agent once")
        seen.add(name_key(name.text))


def distinct(obj: ast.Name, container: ast.Name) -> None:
    """Refuse putting something inside itself."""
    if name_key(obj.text) == name_key(container.text):
        raise pointing_at(f"the {obj.text} cannot go inside itself", container)


def acyclic(world: World, obj: ast.Name, container: ast.Name) -> None:
    """Refuse putting a thing into what is inside it: nothing ends up inside itself."""
    thing = world.things.get(obj.text)
    if thing is None:
        return
    chain = [world.things.get(container.text) or container.text]
    while chain[-1] in world.location and len(chain) <= len(world.location):
        chain.append(world.location[chain[-1]])
        if chain[-1] == thing:
            links = zip([thing, *chain], chain, strict=False)
            inside = ", ".join(f"{the(inner)} in {the(outer)}" for inner, outer in links)
            raise pointing_at(
                f"the {thing} would end up inside itself: {inside}",
                container,
                hint=f"take {the(chain[0])} out of {the(chain[1])} first",
            )


def not_a_room(world: World, name: ast.Name) -> None:
    """Refuse a room inside a container: rooms hold containers, never the other way round."""
    found = world.room_names.get(name.text)
    if found is not None:
        raise pointing_at(
            f"the {found} is a room, so it cannot go inside anything",
            name,
            hint=f"rooms hold agents and containers, e.g. 'The box is in the {found}.'",
        )


def into_a_container(world: World, obj: ast.Name, target: ast.Name) -> None:
    """Refuse carrying an object into a room (`Mira carried the pear into the pantry.`): she would
    take it and enter, but objects are only ever in containers (a room's name may also be a
    container's, so this is checked only where the sentence says `carried … into`)."""
    found = world.room_names.get(target.text)
    if found is not None:
        raise pointing_at(
            f"the {found} is a room, and an object goes into a container",
            target,
            expected="a container",
            hint=f"name the container in the {found} ('… the {obj.text} to the box.'), and the entering "
            "as a sentence of its own",
        )


def unplaced(world: World, s: ast.Put) -> None:
    """Refuse putting an object somewhere while it is in a container."""
    obj = world.things.get(s.obj.text)
    if obj is None or obj not in world.location:
        return
    where = world.location[obj]
    raise pointing_at(
        f"the {obj} is already in {the(where)}",
        s.obj,
        expected=f"an object in no container (the {obj} is in {the(where)})",
        hint=f"to take it elsewhere, write '{s.agent.text} moves the {obj} to {the(s.container.text)}.'",
    )


# Words that, after a name, say how something was done, not which thing: `the pear over to the box`.
MANNER = re.compile(r"[a-z]+ly|over|along|across|around|down|up|alone|together")


# Names whose last word looks like a word of manner but is a thing: `the water lily`.
_NOUNS_IN_LY = {"lily", "family", "jelly", "belly", "fly", "butterfly", "dragonfly", "firefly", "holly"}
_NOUNS_IN_LY |= {"assembly", "rally", "ally", "bully", "anomaly", "supply", "reply", "monopoly", "trolly"}


def whole_name(world: World, name: ast.Name | None, room: bool = False) -> None:
    """Refuse a new name that ends in a word of manner (`moved the pear quickly to the box`,
    `entered the pantry alone`), which would otherwise be a new object `pear quickly` or a new
    room: the writer meant the pear, the pantry (a known one, or a new one)."""
    if name is None or world.knows(name.text):
        return
    known, _, rest = name.text.rpartition(" ")
    if not known or not MANNER.fullmatch(rest.lower()) or rest.lower() in _NOUNS_IN_LY:
        return
    if known in (world.room_names if room else world.things):
        raise pointing_at(
            f"'{rest}' after the {known} is not a word this story language reads there",
            name,
            expected=f"the {known}",
            hint=f"leave '{rest}' out: '... the {known} ...'",
        )
    raise pointing_at(
        f"'{rest}' after '{known}' says how it was done, which this story language does not read",
        name,
        expected=f"the {known}",
        hint=f"leave '{rest}' out ('... the {known} ...'); if it is part of the name, join the words: "
        f"'the {known.replace(' ', '_')}_{rest}'",
    )


def located(world: World, obj: str, container: ast.Name) -> None:
    """Refuse taking an object out of a container it is not in."""
    here = world.things.get(container.text)
    where = world.location.get(obj)
    if where != here:
        now = f"it is in {the(where)}" if where else "it is not in any container"
        raise pointing_at(
            f"the {obj} is not in {the(container.text)}: {now}",
            container,
            expected=f"the container the {obj} is in" + (f": {where}" if where else " (it is in none)"),
            hint="check the earlier sentences, or name the right container",
        )


def initially(world: World, s: ast.Fact) -> None:
    """Refuse a setup fact that puts an object in a second container."""
    obj = world.things.get(s.obj.text)
    if (
        obj is not None
        and obj in world.location
        and world.location[obj] != world.things.get(s.container.text)
    ):
        raise pointing_at(
            f"the {obj} is already said to be in {the(world.location[obj])}",
            s.obj,
            hint="an object is in one container at a time",
        )


def narration(world: World, s: ast.Fact) -> None:
    """Refuse a fact told mid-story that contradicts where the object really is."""
    obj, where = world.things.get(s.obj.text), world.things.get(s.container.text)
    if obj is not None and obj in world.location and world.location[obj] != where:
        raise pointing_at(
            f"the {obj} is in {the(world.location[obj])}, not {the(s.container.text)}",
            s.container,
            hint=f"to tell of a move, name the mover: 'Sally moves the {obj} to the {s.container.text}.'",
        )
    if obj in world.objects and obj not in world.location:
        raise pointing_at(
            f"the {obj} was taken out and is in no container now",
            s.obj,
            hint=f"say who put it there: 'Sally puts the {obj} in {the(s.container.text)}.'",
        )
    distinct(s.obj, s.container)


# ---------------------------------------------------------------------- watching and telling


def watch(world: World, s: ast.Watch) -> None:
    """Refuse watching oneself, someone one already sees in the same room, or anyone the story
    has not brought in."""
    if s.watcher.text == s.watched.text:
        raise pointing_at(f"{s.watcher.text} cannot watch themself", s.watched)
    introduced(world, s.watcher, f"watch {s.watched.text}")
    introduced(world, s.watched, "be watched")
    watcher, watched = world.agents.get(s.watcher.text), world.agents.get(s.watched.text)
    here = world.room_of(watcher) if watcher is not None else None
    if here is not None and watched is not None and here == world.room_of(watched):
        raise pointing_at(
            f"{watcher} is in the {here} with {watched} and already sees them",
            s.watcher,
            hint=f"watching through a window is for an agent outside: '{watcher} leaves.' first",
        )


def watched(
    world: World, watches: Mapping[str, Mapping[str, bool]], s: ast.StopWatching
) -> tuple[str, list[str]]:
    """The watcher who stops, and whom it stops watching: it must be watching them."""
    watcher = world.agents.get(s.watcher.text)
    watching = watches.get(watcher, {}) if watcher is not None else {}
    if watcher is None or not watching:
        raise pointing_at(
            f"{watcher or s.watcher.text} is not watching anyone",
            s.watcher,
            hint=f"write '{s.watcher.text} watches … through the window' or '{s.watcher.text} secretly "
            "watches …' first",
        )
    if s.watched is None:
        return watcher, sorted(watching)
    chosen = world.agents.get(s.watched.text)
    if chosen is None or chosen not in watching:
        raise pointing_at(
            f"{watcher} is not watching {s.watched.text}",
            s.watched,
            hint=f"{watcher} is watching {', '.join(sorted(watching))}",
        )
    return watcher, [chosen]


def within_earshot(world: World, s: ast.Tell) -> None:
    """Refuse a telling face to face by a teller who is in no room, or to a hearer not in the
    teller's room; refuse an announcement by a teller in no room (it is heard by whoever sees the
    teller, so no one would hear it: accepted, it would be a sentence that changes nothing)."""
    if not s.listeners:
        _announcing(world, s.speaker)
        return
    speaker = world.agents.get(s.speaker.text) or s.speaker.text
    here = world.room_of(speaker)
    if here is None:
        present(world, s.speaker, "tell anyone anything", also=_apart(speaker, s.listeners[0].text))
    for name in s.listeners:
        heard = world.agents.get(name.text) or name.text
        if world.room_of(heard) != here:
            room = "the room" if here == UNNAMED else f"the {here}"
            raise pointing_at(
                f"{heard} is not in {room} with {speaker}, so cannot hear {speaker} tell anything",
                name,
                expected=f"{heard} in {room}",
                hint=f"write '{heard} enters {room}.' first, or {_apart(speaker, heard)}",
            )


def _announcing(world: World, name: ast.Name) -> None:
    """Refuse an announcement by an agent who is in no room, with how to bring them in."""
    speaker = world.agents.get(name.text)
    if speaker in world.present:
        return
    who = speaker or name.text
    named = sorted(world.rooms.known) if world.rooms.named else []
    where, room = ("any room", f"the {named[0]}") if named else ("the room", "the room")
    hearer = next((agent for agent in sorted(world.present) if agent != who), "someone")
    raise pointing_at(
        f"{who} is not in {where}, so no one can hear {who} announce anything",
        name,
        expected=f"{who} in {where}",
        hint=f"bring {who} in first: '{who} enters {room}.'; or, to tell one agent apart, "
        f"'{who} phones {hearer} and tells them that …'",
    )


def _apart(speaker: str, hearer: str) -> str:
    """A telling that needs no meeting, as a hint writes it."""
    phoned = f"'{speaker} phones {hearer} and tells them that …'"
    return f"say how they talk: {phoned} or '{speaker} writes to {hearer} that …'"


def claim(s: ast.Tell) -> ast.InProp:
    """What is told, which must be where something is (not who sees whom)."""
    if isinstance(s.claim, ast.SeesProp):
        raise pointing_at(
            "only where things are can be told",
            s.claim.observer,
            hint="e.g. 'Anne tells Sally that the marble is in the box.'",
        )
    for listener in s.listeners:
        if name_key(listener.text) == name_key(s.speaker.text):
            raise pointing_at(f"{s.speaker.text} cannot tell themself", listener)
    different_agents(s.listeners)
    if name_key(s.claim.obj.text) == name_key(s.claim.container.text):
        raise pointing_at(f"the {s.claim.obj.text} cannot be inside itself", s.claim.container)
    return s.claim
