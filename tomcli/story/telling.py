"""Watching, telling and trust in a story: the sentences the paper's semantics cannot take.

- `Sally secretly watches Anne.` is `Sally: +Sally◁Anne` observed by Sally alone;
  `Sally watches Anne through the window.` is the same action observed, as Definition 3
  says, by Sally and whoever sees Sally.  Either way the agents who did not notice
  keep believing Sally does not see Anne, so from then on who observes an action
  differs between worlds: the story moves to the general engine (`edge_conditioned.py`).
  A watch lasts until `Sally stops watching.` or Sally herself enters or leaves; a
  public presence change by someone else (Section 5.1) would end it in every world, so
  the watcher then resumes watching, unnoticed as before.
- `Anne tells Sally that …` (private: Sally hears it; whoever else sees Anne knows that
  she told Sally something about where the object is, not what), `Anne announces that …` /
  `Anne publicly claimed that …` (whoever sees Anne hears it): a `Tell` on plausibility
  models.  Whether a hearer believes the claim is the story's trust policy.
- `Agents trust everyone | nobody | those who left after them.` sets the policy for the
  tellings that follow (the CLI's `--trust` sets it for a whole story).

A story that uses none of these keeps the fast `ViewEngine` and the paper's semantics.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.logic.actions import Action, Assignment, PresenceChange
from tomcli.logic.edge_conditioned import Claim, GeneralEngine, Tell, WatchAction
from tomcli.logic.formulas import Not, Sees, in_atom
from tomcli.story.names import name_key
from tomcli.story.rooms import UNNAMED

if TYPE_CHECKING:
    from tomcli.story.story import Story

POLICY_SENTENCES = {
    "everyone": "Agents trust everyone.",
    "nobody": "Agents trust nobody.",
    "hitom": "Agents trust those who left after them.",
}


@dataclass
class Conversation:
    """What the story layer remembers for these sentences: the policy, watches, exits."""

    policy: ast.TrustPolicy = ast.TrustPolicy.everyone
    watches: dict[str, dict[str, bool]] = field(default_factory=dict)  # watcher -> watched -> secret
    rooms: dict[str, str | None] = field(default_factory=dict)  # agent -> its room, as of the last event
    stays: dict[tuple[str, str], list[list[float]]] = field(default_factory=dict)  # (agent, room) ->
    # [entered, left] per stay, as event numbers (left is infinite while it is there)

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

    def _left(self, agent: str, room: str) -> float:
        return self.stays[(agent, room)][-1][1]

    def moved(self, story: Story, action: object) -> list[str]:
        """Note who changed rooms at the latest event (and when they left); return them.

        Only an action's own actor can have changed rooms by it, so after the first event
        (which records where the story's initial agents are) only the actor is looked at.
        """
        actor = getattr(action, "actor", None)
        if not self.rooms:
            candidates = list(story.world.agents)
        else:
            candidates = [actor] if isinstance(actor, str) and actor in story.world.agents else []
        moved = []
        for agent in candidates:
            before, now = self.rooms.get(agent), room_of(story, agent)
            if now == before:
                continue
            moved.append(agent)
            if before is not None:
                self.stays[(agent, before)][-1][1] = story.events
            if now is not None:
                self.stays.setdefault((agent, now), []).append([story.events, math.inf])
            self.rooms[agent] = now
        return moved


def room_of(story: Story, agent: str) -> str | None:
    """The agent's room: a named one, the paper's single room, or None (outside)."""
    return story.world.rooms.agent_room.get(agent) or (UNNAMED if agent in story.world.present else None)


def claim_room(story: Story, obj: str, speaker: str) -> str:
    """The room a claim is about: where the object really is, else where the speaker last was."""
    container = story.world.location.get(obj)
    room = story.world.rooms.room_of(container) if container else None
    if room is None:
        stays = story.conversation.stays.items()
        left = [
            (visits[-1][1], r)
            for (agent, r), visits in stays
            if agent == speaker and visits[-1][1] < math.inf
        ]
        room = max(left)[1] if left else room_of(story, speaker)
    return room or UNNAMED


def handle(story: Story, statement: ast.Conversation) -> None:
    """Apply one watching, telling or trust sentence, or raise `TomError`."""
    if isinstance(statement, ast.Trust):
        story.conversation.policy = statement.policy
    elif isinstance(statement, ast.Watch):
        _watch(story, statement)
    elif isinstance(statement, ast.StopWatching):
        _stop_watching(story, statement)
    else:
        _tell(story, statement)


def use_general_engine(story: Story) -> None:
    """Switch the story to the general engine, replaying every action so far."""
    if isinstance(story.engine, GeneralEngine):
        return
    engine = GeneralEngine(list(story.world.agents), story.initial_facts)
    for action in story.history:
        engine.apply(action)
    story.engine = engine


def watch_action(watcher: str, watched: str, secret: bool, starts: bool = True) -> WatchAction:
    """`watcher: ±watcher◁watched`, noticed by nobody else if secret."""
    return WatchAction(Action(watcher, frozenset({Assignment(Sees(watcher, watched), starts)})), secret)


def _watch(story: Story, s: ast.Watch) -> None:
    if s.watcher.text == s.watched.text:
        raise pointing_at(f"{s.watcher.text} cannot watch themself", s.watched)
    watcher, watched = story.world.agents.get(s.watcher.text), story.world.agents.get(s.watched.text)
    here = room_of(story, watcher) if watcher else None
    if here is not None and here == room_of(story, watched):  # type: ignore[arg-type]
        raise pointing_at(
            f"{watcher} is in the {here} with {watched} and already sees them",
            s.watcher,
            hint=f"watching through a window is for an agent outside: '{watcher} leaves.' first",
        )
    watcher, watched = story._agent(s.watcher), story._agent(s.watched)
    use_general_engine(story)
    story.conversation.watches.setdefault(watcher, {})[watched] = s.secret
    story._act(watch_action(watcher, watched, s.secret))


def _stop_watching(story: Story, s: ast.StopWatching) -> None:
    watcher = story.world.agents.get(s.watcher.text)
    watching = story.conversation.watches.get(watcher or "", {})
    if not watching:
        raise pointing_at(
            f"{watcher or s.watcher.text} is not watching anyone",
            s.watcher,
            hint=f"write '{s.watcher.text} secretly watches …' first",
        )
    if s.watched is not None:
        watched = story.world.agents.get(s.watched.text)
        if watched not in watching:
            raise pointing_at(
                f"{watcher} is not watching {s.watched.text}",
                s.watched,
                hint=f"{watcher} is watching {', '.join(sorted(watching))}",
            )
        chosen = [watched]
    else:
        chosen = sorted(watching)
    for watched in chosen:
        secret = watching.pop(watched)
        story._act(watch_action(watcher, watched, secret, starts=False))  # type: ignore[arg-type]


def _tell(story: Story, s: ast.Tell) -> None:
    if isinstance(s.claim, ast.SeesProp):
        raise pointing_at(
            "only where things are can be told",
            s.claim.observer,
            hint="e.g. 'Anne tells Sally that the marble is in the box.'",
        )
    if s.listener is not None and s.listener.text == s.speaker.text:
        raise pointing_at(f"{s.speaker.text} cannot tell themself", s.listener)
    if name_key(s.claim.obj.text) == name_key(s.claim.container.text):
        raise pointing_at(f"the {s.claim.obj.text} cannot be inside itself", s.claim.container)
    speaker = story._agent(s.speaker)
    listener = story._agent(s.listener) if s.listener is not None else None
    obj, container = story._object(s.claim.obj), story._container(s.claim.container)
    claim = location_claim(obj, container, s.claim.negated, story.world.containers)
    conversation, room = story.conversation, claim_room(story, obj, speaker)
    # What a bystander of a private telling cannot rule out: any claim that the object is, or
    # is not, in a container of its room.
    alternatives = tuple(
        location_claim(obj, x, negated, story.world.containers)
        for x in story._containers_in(room)
        for negated in (False, True)
    )
    use_general_engine(story)
    if listener is not None:
        hearers = {speaker, listener}
    else:
        hearers = {k for k in story.world.agents if k == speaker or story.engine.holds(Sees(k, speaker))}
    accepting = frozenset(h for h in hearers - {speaker} if conversation.trusts(h, speaker, room))
    known = frozenset(
        (h, k) for h in story.world.agents for k in hearers if conversation.knows_trust(h, k, speaker, room)
    )
    listeners = None if listener is None else frozenset({listener})
    story._act(Tell(speaker, listeners, claim.formula, claim.repair, accepting, known, alternatives))


def location_claim(obj: str, container: str, negated: bool, containers: Iterable[str]) -> Claim:
    """`obj` is (not) in `container`, and the change that makes it so (a move there, or out)."""
    atom = in_atom(obj, container)
    if negated:
        return Claim(Not(atom), frozenset({Assignment(atom, False)}))
    return Claim(atom, frozenset(Assignment(in_atom(obj, x), x == container) for x in containers))


def after_action(story: Story, action: object) -> None:
    """After each event: note exits (Hi-ToM's trust rule), end or resume watches.

    A watch ends when the watcher changes rooms.  A change of who sees whom by anyone else
    that stops the watcher seeing the watched (Section 5.1 does, publicly) is followed by
    the watcher resuming, as unnoticed as it began.
    """
    conversation = story.conversation
    for agent in conversation.moved(story, action):
        conversation.watches.pop(agent, None)
    if not conversation.watches or not isinstance(action, Action | PresenceChange):
        return
    concrete = action.expand(list(story.world.agents)) if isinstance(action, PresenceChange) else action
    for watcher, watching in list(conversation.watches.items()):
        for watched, secret in watching.items():
            if Assignment(Sees(watcher, watched), False) in concrete.assignments:
                story._act(watch_action(watcher, watched, secret))
