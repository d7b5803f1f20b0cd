"""Watching, telling and trust in a story: the sentences the paper's semantics cannot take.

- `Sally secretly watches Anne.` is `Sally: +Sally◁Anne` observed by Sally alone;
  `Sally watches Anne through the window.` is the same action observed, as Definition 3
  says, by Sally and whoever sees Sally.  Either way the agents who did not notice
  keep believing Sally does not see Anne, so from then on who observes an action
  differs between worlds: only the general engine (`edge_conditioned.py`) supports such
  actions, and the story moves to it.
  A watch lasts until `Sally stops watching.` or Sally herself enters or leaves; a
  public presence change by someone else (Section 5.1) would end it in every world, so
  the watcher then resumes watching, unnoticed as before.
- `Anne tells Sally that …` (private: Sally hears it; whoever else sees Anne knows that
  she told Sally something about where the object is, not what; they must be together, as
  an actor must be present to act), `Anne secretly tells Sally that …` (no one else sees
  anything, as for a secret watch), `Anne phones Sally and tells her that …` / `Anne writes
  to Sally that …` (a private telling that needs no meeting), `Anne announces that …` /
  `Anne publicly claimed that …` (whoever sees Anne hears it): a `Tell` on plausibility
  models.  Whether a hearer believes the claim is the story's trust policy.
- `Agents trust everyone | nobody | those who left after them.` sets the policy for the
  tellings that follow (the CLI's `--trust` sets it for a whole story).

A story that uses none of these keeps the fast `ViewEngine` and the paper's semantics.
The action types come from `tomcli.logic.actions`; the general engine that applies them is
imported only when a story watches or tells, so that start-up does not pay for plausibility models.
"""

from __future__ import annotations

from collections.abc import Iterable

from tomcli.language import ast
from tomcli.logic.actions import Action, Assignment, Claim, GeneralSpec, PresenceChange, Tell, WatchAction
from tomcli.logic.formulas import Not, Sees, in_atom
from tomcli.story import checks
from tomcli.story.handlers import Explained, StoryContext, after_action, handles
from tomcli.story.rooms import UNNAMED


def claim_room(story: StoryContext, obj: str, speaker: str) -> str:
    """The room a claim is about: where the object really is, else where the speaker last was."""
    container = story.world.location.get(obj)
    room = story.world.rooms.room_of(container) if container else None
    if room is None:
        room = story.conversation.last_left(speaker) or story.world.room_of(speaker)
    return room or UNNAMED


def watch_action(watcher: str, watched: str, secret: bool, starts: bool = True) -> WatchAction:
    """`watcher: ±watcher◁watched`, noticed by nobody else if secret."""
    return WatchAction(Action(watcher, frozenset({Assignment(Sees(watcher, watched), starts)})), secret)


def location_claim(obj: str, container: str, negated: bool, containers: Iterable[str]) -> Claim:
    """`obj` is (not) in `container`, and the change that makes it so (a move there, or out)."""
    atom = in_atom(obj, container)
    if negated:
        return Claim(Not(atom), frozenset({Assignment(atom, False)}))
    return Claim(atom, frozenset(Assignment(in_atom(obj, x), x == container) for x in containers))


# ---------------------------------------------------------------------- the sentences


@handles(ast.Trust)
def trust(story: StoryContext, s: ast.Trust) -> None:
    story.conversation.set_policy(s.policy)


def _watched(s: ast.Watch) -> tuple[ast.Name, str]:
    return s.watcher, f"{'secretly ' if s.secret else ''}started watching {s.watched.text}"


def _stopped(s: ast.StopWatching) -> tuple[ast.Name, str]:
    return s.watcher, f"stopped watching{'' if s.watched is None else ' ' + s.watched.text}"


@handles(ast.Watch, explained=Explained(sight=_watched))
def watch(story: StoryContext, s: ast.Watch) -> None:
    checks.watch(story.world, s)
    watcher, watched = story.agent(s.watcher), story.agent(s.watched)
    story.conversation.start_watch(watcher, watched, s.secret)
    story.act(watch_action(watcher, watched, s.secret))


@handles(
    ast.StopWatching,
    explained=Explained(outing=lambda s: (s.watcher, "had stopped watching"), sight=_stopped),
)
def stop_watching(story: StoryContext, s: ast.StopWatching) -> None:
    watcher, chosen = checks.watched(story.world, story.conversation.watches, s)
    for watched in chosen:
        secret = story.conversation.stop_watch(watcher, watched)
        story.act(watch_action(watcher, watched, secret, starts=False))


@handles(ast.Tell)
def tell(story: StoryContext, s: ast.Tell) -> None:
    """A telling is checked like an action: the teller and the hearers must be where they can talk,
    unless the sentence says how they talk apart (`ast.Way.apart`)."""
    told = checks.claim(s)
    world, conversation = story.world, story.conversation
    if s.way != ast.Way.apart:
        checks.within_earshot(world, s)
    speaker = story.agent(s.speaker)
    told_to = frozenset(story.agent(name) for name in s.listeners)  # none: everyone who sees the speaker
    obj, container = story.obj(told.obj, supposed=True), story.container(told.container)
    claim = location_claim(obj, container, told.negated, world.containers)
    room = claim_room(story, obj, speaker)
    # What a bystander of a private telling cannot rule out: any claim that the object is, or
    # is not, in a container of its room.
    alternatives = tuple(
        location_claim(obj, x, negated, world.containers)
        for x in world.containers_in(room)
        for negated in (False, True)
    )
    if told_to:
        hearers = {speaker, *told_to}
    else:
        hearers = {k for k in world.agents if k == speaker or story.holds(Sees(k, speaker))}
    accepting = frozenset(h for h in hearers - {speaker} if conversation.trusts(h, speaker, room))
    # Who can tell whether a hearer believes the speaker: under Hi-ToM's rule, whoever saw the first
    # of them leave the room, and one that sees everything.
    known = frozenset(
        (h, k)
        for h in {*world.agents, *story.all_seeing}
        for k in hearers
        if h in story.all_seeing or conversation.knows_trust(h, k, speaker, room)
    )
    listeners = told_to or None
    secret = s.way == ast.Way.secretly
    story.act(Tell(speaker, listeners, claim.formula, claim.repair, accepting, known, alternatives, secret))


@after_action
def follow_watches(story: StoryContext, action: GeneralSpec) -> None:
    """After each event: note exits (Hi-ToM's trust rule), end or resume watches.

    A watch ends when the watcher changes rooms.  A change of who sees whom by anyone else
    that stops the watcher seeing the watched (Section 5.1 does, publicly) is followed by
    the watcher resuming, as unnoticed as it began.
    """
    conversation, world = story.conversation, story.world
    if not conversation.watches and world.moves == conversation.in_step and conversation.rooms:
        return  # most events: no watches, and nobody arrived or departed since `moved` last noted rooms
    conversation.moved(world, action, story.events)
    if not conversation.watches or not isinstance(action, (Action, PresenceChange)):
        return
    concrete = action.expand(list(story.world.agents)) if isinstance(action, PresenceChange) else action
    for watcher, watching in list(conversation.watches.items()):
        for watched, secret in watching.items():
            if Assignment(Sees(watcher, watched), False) in concrete.assignments:
                story.act(watch_action(watcher, watched, secret))
