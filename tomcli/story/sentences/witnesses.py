"""Witnesses named by the sentence, as benchmarks write them: an action or a fact seen by exactly those named.

In the paper's notation, with W the agents the sentence names and i the actor:

    i:X, and W witnessed it           X observed by {i} ∪ W
    i:X, but W did not witness it     X observed by ({k | s ⊨ k ◁ i} ∪ {i}) − W
    W noticed that c is in b          {+In(c, b)} ∪ {−In(c, x) | x ≠ b} observed by W

each a `Witnessed` action: Definition 3 with the observer set given instead of computed.
Observers move to the copy where X happened and everyone else to the copy where nothing
did; the set is the same in every world, so each observer also believes that the others
observed it.  Only `In` atoms change, so the fast `ViewEngine` supports them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.logic.actions import Action, GeneralSpec, Witnessed
from tomcli.logic.formulas import Formula, Sees
from tomcli.story import checks
from tomcli.story.handlers import Explained, StoryContext, actor_of, event_of, handler_for, handles
from tomcli.story.sentences import events

if TYPE_CHECKING:
    from tomcli.story.conversation import Conversation
    from tomcli.story.world import World


class _SeenBy:
    """The story as a handler sees it, except that each action it takes is seen by `observers` alone."""

    def __init__(self, story: StoryContext, observers: frozenset[str]) -> None:
        self._story = story
        self.observers = observers

    @property
    def world(self) -> World:
        return self._story.world

    @property
    def conversation(self) -> Conversation:
        return self._story.conversation

    @property
    def started(self) -> bool:
        return self._story.started

    @property
    def all_seeing(self) -> frozenset[str]:
        return self._story.all_seeing

    @property
    def events(self) -> int:
        return self._story.events

    def holds(self, formula: Formula) -> bool:
        return self._story.holds(formula)

    def act(self, action: GeneralSpec) -> None:
        if isinstance(action, Action):
            action = Witnessed(action.assignments, self.observers)
        self._story.act(action)

    def agent(self, name: ast.Name) -> str:
        return self._story.agent(name)

    def obj(self, name: ast.Name, supposed: bool = False) -> str:
        return self._story.obj(name, supposed)

    def container(self, name: ast.Name, supposed: bool = False) -> str:
        return self._story.container(name, supposed)

    def new_room(self, name: ast.Name) -> None:
        self._story.new_room(name)

    def placed_container(self, name: ast.Name) -> str:
        return self._story.placed_container(name)

    def place(self, container: str, room: str) -> None:
        self._story.place(container, room)

    def restart(self) -> None:
        self._story.restart()

    def tell_part(self, statement: ast.Statement) -> None:
        self._story.tell_part(statement)


def _named(story: StoryContext, witnesses: tuple[ast.Name, ...]) -> frozenset[str]:
    """The agents a sentence names as witnesses: the story must have mentioned them."""
    return frozenset(story.world.resolve_agent(name) for name in witnesses)


@handles(
    ast.Observed,
    explained=Explained(
        event=lambda s, *about: event_of(s.action, *about),
        actor=lambda s: actor_of(s.action),
        witnessed=lambda s: (s.witnesses, s.seen),
    ),
)
def observed(story: StoryContext, s: ast.Observed) -> None:
    checks.present(story.world, s.action.agent, "do anything")
    actor = story.world.resolve_agent(s.action.agent)
    named = _named(story, s.witnesses)
    if s.seen:
        observers = named | {actor}
    else:
        seeing = frozenset(k for k in story.world.agents if story.holds(Sees(k, actor)))
        observers = (seeing | {actor}) - named
    handler_for(s.action)(_SeenBy(story, observers), s.action)


@handles(
    ast.Noticed,
    explained=Explained(
        event=lambda s, *_: events.fact_event(s.fact.obj, s.fact.container),
        witnessed=lambda s: (s.witnesses, True),
    ),
)
def noticed(story: StoryContext, s: ast.Noticed) -> None:
    if s.fact.negated:
        raise pointing_at(
            "only where something is can be noticed",
            s.fact.obj,
            hint=f"e.g. 'Both {s.witnesses[0].text} and … noticed that the {s.fact.obj.text} is in the box.'",
        )
    named = _named(story, s.witnesses)
    events.narrate(story, ast.Fact(s.fact.obj, s.fact.container, s.span), named)
