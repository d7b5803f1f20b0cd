"""What a story remembers for watching, telling and trust (`tomcli.story.sentences.telling`).

Who watches whom, the trust policy, and when each agent entered and left each room (as
event numbers): Hi-ToM's trust rule believes a speaker who left a room after the listener.
"""

from __future__ import annotations

import math
from array import array
from dataclasses import dataclass, field

from tomcli.language import ast
from tomcli.logic.actions import Action, GeneralSpec, PresenceChange
from tomcli.story.world import World

_STILL_THERE = math.inf  # when an agent that is in a room left it


@dataclass
class Conversation:
    """What the story layer remembers for these sentences: the policy, watches, exits.

    Change it through its methods, which count `revision` (as `World` does).
    """

    policy: ast.TrustPolicy = ast.TrustPolicy.everyone
    watches: dict[str, dict[str, bool]] = field(default_factory=dict)  # watcher -> watched -> secret
    rooms: dict[str, str | None] = field(default_factory=dict)  # agent -> its room, as of the last event
    revision: int = 0
    unseen: dict[str, frozenset[str]] = field(default_factory=dict)  # agent -> containers it cannot see
    # `World.moves` when every agent's room here was last known to be the world's (`moved`)
    in_step: int = field(default=-1, init=False)
    # Each change of room as it is noted: who, from which room, to which, at which event, in four
    # flat columns (a story moves its agents all the time and tells seldom, so `stays` is worked out
    # from these when asked for; a tuple or list a change would keep the garbage collector busy)
    _movers: list[str] = field(default_factory=list, init=False)
    _left_rooms: list[str | None] = field(default_factory=list, init=False)
    _entered_rooms: list[str | None] = field(default_factory=list, init=False)
    _moved_at: array = field(default_factory=lambda: array("l"), init=False)
    _stays: dict[tuple[str, str], list[list[float]]] = field(default_factory=dict, init=False, compare=False)
    _read: int = field(default=0, init=False, compare=False)  # how many changes are in `_stays`

    @property
    def stays(self) -> dict[tuple[str, str], list[list[float]]]:
        """(agent, room) -> [entered, left] per stay, as event numbers (left is infinite while there)."""
        stays, read = self._stays, self._read
        columns = (self._movers, self._left_rooms, self._entered_rooms, self._moved_at)
        for agent, before, now, events in zip(*(column[read:] for column in columns), strict=True):
            if before is not None:
                stays[agent, before][-1][1] = events
            if now is not None:
                stays.setdefault((agent, now), []).append([events, _STILL_THERE])
        self._read = len(self._movers)
        return stays

    def trusts(self, listener: str, speaker: str, room: str) -> bool:
        """Does `listener` believe what `speaker` claims about something in `room`?"""
        if self.policy is ast.TrustPolicy.everyone:
            return True
        if self.policy is ast.TrustPolicy.nobody:
            return False
        # Hi-ToM: a listener believes a claim only if it left the room before the speaker
        # (who then saw more), or was never there.
        if (listener, room) not in self.stays:
            return True
        if (speaker, room) not in self.stays:
            return False
        return self._left(listener, room) < self._left(speaker, room)

    def knows_trust(self, hearer: str, listener: str, speaker: str, room: str) -> bool:
        """Can `hearer` tell whether `listener` trusts `speaker`?  Only Hi-ToM's rule hides it.

        Under it, whoever saw the first of listener and speaker leave knows who left first;
        that an agent was never in the room everyone knows.
        """
        if self.policy is not ast.TrustPolicy.hitom or hearer in (listener, speaker):
            return True
        if (listener, room) not in self.stays or (speaker, room) not in self.stays:
            return True
        first = min(self._left(listener, room), self._left(speaker, room))
        return any(entered <= first <= left for entered, left in self.stays.get((hearer, room), ()))

    def last_left(self, speaker: str) -> str | None:
        """The room the speaker left last, if it has left one."""
        left = [
            (visits[-1][1], room)
            for (agent, room), visits in self.stays.items()
            if agent == speaker and visits[-1][1] < _STILL_THERE
        ]
        return max(left)[1] if left else None

    def _left(self, agent: str, room: str) -> float:
        return self.stays[(agent, room)][-1][1]

    def set_unseen(self, agent: str, container: str, unseen: bool) -> None:
        """From now on the agent cannot see the container (`unseen`), or can again."""
        containers = self.unseen.get(agent, frozenset())
        containers = containers | {container} if unseen else containers - {container}
        if containers:
            self.unseen[agent] = containers
        else:
            self.unseen.pop(agent, None)
        self.revision += 1

    def set_policy(self, policy: ast.TrustPolicy) -> None:
        self.policy = policy
        self.revision += 1

    def start_watch(self, watcher: str, watched: str, secret: bool) -> None:
        self.watches.setdefault(watcher, {})[watched] = secret
        self.revision += 1

    def stop_watch(self, watcher: str, watched: str) -> bool:
        """End one watch; return whether it was secret."""
        self.revision += 1
        return self.watches[watcher].pop(watched)

    def moved(self, world: World, action: GeneralSpec, events: int) -> None:
        """Note who changed rooms at the latest event (and when they left).

        Only an action's own actor can have changed rooms by it, so after the first event
        (which records where the story's initial agents are) only the actor is looked at,
        and not even it while nobody has arrived or departed since every room here was right.
        Whoever moved stops watching.
        """
        if not self.rooms:
            for agent in list(world.agents):
                self._note_room(agent, world.room_of(agent), events)
            self.in_step = world.moves
            return
        moves = world.moves
        if moves == self.in_step:
            return
        actor = action.actor if isinstance(action, (Action, PresenceChange)) else None
        if actor is not None and world.agents.get(actor) is not None:
            self._note_room(actor, world.room_of(actor), events)
        if moves == self.in_step + 1 and world.last_moved == actor:  # the one move since: noted
            self.in_step = moves

    def _note_room(self, agent: str, now: str | None, events: int) -> None:
        """If the agent is in another room than at the last event: its stays, and it stops watching."""
        before = self.rooms.get(agent)
        if now != before:
            self._movers.append(agent)
            self._left_rooms.append(before)
            self._entered_rooms.append(now)
            self._moved_at.append(events)
            self.rooms[agent] = now
            self.watches.pop(agent, None)
            self.revision += 1
