"""The table of sentence handlers and after-action hooks, and what a handler may use of a story.

A handler is a function registered for a sentence type; `Story.tell` looks the sentence's
type up here and calls the handler with the story, seen through `StoryContext`:

    @handles(ast.Look)
    def looked(story: StoryContext, s: ast.Look) -> None:
        checks.present(story.world, s.agent, "look into anything")   # refuse first …
        story.act(...)                                                # … then change

A handler runs its checks (`tomcli.story.checks`) before it changes anything; should it
still raise `TomError` after a change, the story re-tells itself from its history, so a
refused sentence never leaves a trace.  A hook registered with `@after_action` runs after
every action the story applies (telling uses one to note exits and end watches).

This module is a leaf: it knows the AST, not the story, and the modules that define
handlers import it (`Story` imports those modules, so that their handlers are registered).
"""

from __future__ import annotations

from collections.abc import Callable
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
        """Watches, the trust policy, and who stayed where when (`tomcli.story.telling`)."""

    @property
    def started(self) -> bool:
        """Has the first event happened (so that the setup is over)?"""

    @property
    def events(self) -> int:
        """How many actions the story has applied."""

    def holds(self, formula: Formula) -> bool:
        """Does the formula hold at the actual world of the belief state?"""

    def act(self, action: GeneralSpec) -> None:
        """Apply an action: reality, the belief engine (moving to one that supports it), hooks."""

    def agent(self, name: ast.Name) -> str:
        """The agent of that name, named now if it is new (out of sight of everyone)."""

    def obj(self, name: ast.Name) -> str:
        """The object of that name, named now if it is new."""

    def container(self, name: ast.Name) -> str:
        """The container of that name, named now if it is new."""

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

HANDLERS: dict[type, Handler] = {}
AFTER_ACTION: list[AfterAction] = []


def handles(*kinds: type[S]) -> Callable[[Handling[S]], Handling[S]]:
    """Register the decorated function as the handler of these sentence types."""

    def register(handler: Handling[S]) -> Handling[S]:
        for kind in kinds:
            if kind in HANDLERS:
                raise ValueError(f"two handlers for {kind.__name__}")
            HANDLERS[kind] = handler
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
