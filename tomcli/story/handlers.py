"""The table of sentence handlers and after-action hooks, and what a handler may use of a story.

A handler is a function registered for a sentence type; `Story.tell` looks the sentence's
type up here and calls the handler with the story, seen through `StoryContext`:

    @handles(ast.Look)
    def looked(story: StoryContext, s: ast.Look) -> None:
        checks.present(story.world, s.agent, "look into anything")   # refuse first …
        story.act(...)                                                # … then change

A sentence kind registers, with its handler, what explanations say of it (`Explained`: the
event in words, who acts, what an outing says of an absence, who a witness sentence names), so
`tomcli.story.explain` looks a sentence's words up here instead of switching on its kind.

A handler runs its checks (`tomcli.story.checks`) before it changes anything; should it
still raise `TomError` after a change, the story re-tells itself from its history, so a
refused sentence never leaves a trace.  A hook registered with `@after_action` runs after
every action the story applies (telling uses one to note exits and end watches).

This module is a leaf: it knows the AST, not the story, and the modules that define
handlers import it (`Story` imports those modules, so that their handlers are registered).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol, TypeVar

from tomcli.language import ast
from tomcli.logic.actions import GeneralSpec
from tomcli.logic.formulas import Formula

if TYPE_CHECKING:
    from tomcli.story.conversation import Conversation
    from tomcli.story.world import World


class StoryContext(Protocol):
    """The part of a story that sentence handlers and hooks see."""

    @property
    def world(self) -> World:
        """Reality as told so far (change it through its methods)."""

    @property
    def conversation(self) -> Conversation:
        """Watches, the trust policy, and who stayed where when (`tomcli.story.sentences.telling`)."""

    @property
    def started(self) -> bool:
        """Has the first event happened (so that the setup is over)?"""

    @property
    def all_seeing(self) -> frozenset[str]:
        """The agents that observe every event and hear every telling, unseen (a robot's own mind)."""

    @property
    def events(self) -> int:
        """How many actions the story has applied."""

    def holds(self, formula: Formula) -> bool:
        """Does the formula hold at the actual world of the belief state?"""

    def act(self, action: GeneralSpec) -> None:
        """Apply an action: reality, the belief engine (moving to one that supports it), hooks."""

    def agent(self, name: ast.Name) -> str:
        """The agent of that name, named now if it is new (out of sight of everyone)."""

    def obj(self, name: ast.Name, supposed: bool = False) -> str:
        """The object of that name, named now if it is new; `supposed`: the sentence takes it as known
        (`moves`, `takes`), so a new one is warned of (`--strict`: refused)."""

    def container(self, name: ast.Name, supposed: bool = False) -> str:
        """The container of that name, named now if it is new (and warned of if `supposed`, as `obj`)."""

    def new_room(self, name: ast.Name) -> None:
        """A sentence is about to name this room: a new one a slip from a known one is warned of."""

    def placed_container(self, name: ast.Name) -> str:
        """The container `The c is in the r.` names, named now if it is new (it may yet be an object)."""

    def place(self, container: str, room: str) -> None:
        """Fix a container's room; re-reads the story if a narrated fact had guessed another."""

    def restart(self) -> None:
        """The setup changed: start the belief state again from the initial state it describes."""

    def tell_part(self, statement: ast.Statement) -> None:
        """Handle one sentence of several told as one (`Liam, Jack and Hannah entered …`)."""


S = TypeVar("S")
Handler = Callable[[StoryContext, Any], None]
Handling = Callable[[StoryContext, S], None]  # a handler of sentences of type S
AfterAction = Callable[[StoryContext, "GeneralSpec"], None]

Naming = Callable[[ast.Name], str]  # an agent as an explanation says it: as written, or `you`
Event = tuple[str | None, str, str]  # who did it (None: a fact), after "saw" (`move …`), done (`moved …`)
EventWords = Callable[[Any, str, str, str, Naming], Event]  # (sentence, object, container, text, naming)


@dataclass(frozen=True)
class Explained:
    """What explanations say of a sentence kind; None where the kind has nothing to say of it.

    `event`: the sentence as an event about `In(obj, container)`, its agents said by the naming
    (with none, the sentence is quoted); `actor`: who acts in it, as written; `outing`: the agent
    it may take out of sight, and what it then says of them (`had left the room`, or None where
    it did not take them away); `witnessed`: the agents a witness sentence names, and whether
    those named saw it (rather than the others); `placed`: the object and the container it puts
    the object in; `presence`: the agents whose coming or going it tells, and what it says of them
    (`entered the kitchen`); `sight`: the agent whose sight it changes, and how (`looked away`);
    `shows`: the containers it shows the inside of, in the world as told (coming in with open
    containers, looking).
    """

    event: EventWords | None = None
    actor: Callable[[Any], str | None] | None = None
    outing: Callable[[Any], tuple[ast.Name, str | None]] | None = None
    witnessed: Callable[[Any], tuple[tuple[ast.Name, ...], bool]] | None = None
    placed: Callable[[Any], tuple[ast.Name, ast.Name]] | None = None
    presence: Callable[[Any], tuple[tuple[ast.Name, ...], str]] | None = None
    sight: Callable[[Any], tuple[ast.Name, str]] | None = None
    shows: Callable[[Any, World], frozenset[str]] | None = None


HANDLERS: dict[type, Handler] = {}
EXPLAINED: dict[type, Explained] = {}
AFTER_ACTION: list[AfterAction] = []
SAYS_NOTHING = Explained()


def handles(*kinds: type[S], explained: Explained = SAYS_NOTHING) -> Callable[[Handling[S]], Handling[S]]:
    """Register the decorated function as the handler of these sentence types, with their words."""

    def register(handler: Handling[S]) -> Handling[S]:
        for kind in kinds:
            if kind in HANDLERS:
                raise ValueError(f"two handlers for {kind.__name__}")
            HANDLERS[kind] = handler
            EXPLAINED[kind] = explained
        return handler

    return register


def after_action(hook: AfterAction) -> AfterAction:
    """Register the decorated function to run after every action a story applies."""
    AFTER_ACTION.append(hook)
    return hook


def handler_for(statement: ast.Statement) -> Handler:
    """The handler registered for the statement's type."""
    try:
        return HANDLERS[type(statement)]
    except KeyError:
        raise LookupError(f"no handler for {type(statement).__name__} sentences") from None


def event_of(statement: ast.Statement, obj: str, container: str, sentence: str, name: Naming) -> Event:
    """The sentence as an event about `In(obj, container)` (the sentence quoted, if its kind says none)."""
    words = EXPLAINED.get(type(statement), SAYS_NOTHING).event
    if words is None:
        return None, f'"{sentence}"', f'"{sentence}"'
    return words(statement, obj, container, sentence, name)


def actor_of(statement: ast.Statement) -> str | None:
    """Who acts in a sentence, as written (None for a narrated fact, or several agents)."""
    actor = EXPLAINED.get(type(statement), SAYS_NOTHING).actor
    return None if actor is None else actor(statement)


def outing_of(statement: ast.Statement) -> tuple[ast.Name, str | None] | None:
    """The agent a sentence may take out of sight and what it says of their absence, if it is an outing."""
    outing = EXPLAINED.get(type(statement), SAYS_NOTHING).outing
    return None if outing is None else outing(statement)


def witnessed_of(statement: ast.Statement) -> tuple[tuple[ast.Name, ...], bool] | None:
    """The witnesses a witness sentence names and whether they saw it; None for other sentences."""
    witnessed = EXPLAINED.get(type(statement), SAYS_NOTHING).witnessed
    return None if witnessed is None else witnessed(statement)


def placed_by(statement: ast.Statement) -> tuple[ast.Name, ast.Name] | None:
    """The object a sentence places and the container it places it in, if it places one."""
    placed = EXPLAINED.get(type(statement), SAYS_NOTHING).placed
    return None if placed is None else placed(statement)


def presence_of(statement: ast.Statement) -> tuple[tuple[ast.Name, ...], str] | None:
    """The agents whose coming or going a sentence tells, and what it says of them, if it tells one."""
    presence = EXPLAINED.get(type(statement), SAYS_NOTHING).presence
    return None if presence is None else presence(statement)


def sight_of(statement: ast.Statement) -> tuple[ast.Name, str] | None:
    """The agent whose sight a sentence changes and how (`looked away`), if it changes one's."""
    sight = EXPLAINED.get(type(statement), SAYS_NOTHING).sight
    return None if sight is None else sight(statement)


def shown_by(statement: ast.Statement, world: World) -> frozenset[str] | None:
    """The containers a sentence shows the inside of, if it shows any (of its parts, if several)."""
    parts = statement.statements if isinstance(statement, ast.Together) else (statement,)
    found = [shows(part, world) for part in parts if (shows := EXPLAINED.get(type(part), SAYS_NOTHING).shows)]
    return frozenset().union(*found) if found else None


def outing_kinds() -> frozenset[type]:
    """The sentence types that may take an agent out of sight."""
    return frozenset(kind for kind, explained in EXPLAINED.items() if explained.outing is not None)
