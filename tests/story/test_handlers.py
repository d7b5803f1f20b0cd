"""The handler table: every sentence type has one handler and the words its explanations use, hooks
run after actions, and the story layer's modules reach into no other module's private names."""

from __future__ import annotations

import ast as python_ast
import typing

import pytest

from tests.support.storytelling import answer, tell
from tests.test_architecture import MODULES, imported_names, private_uses
from tomcli.language import ast
from tomcli.story import handlers
from tomcli.story.handlers import (
    AFTER_ACTION,
    EXPLAINED,
    HANDLERS,
    SAYS_NOTHING,
    StoryContext,
    actor_of,
    event_of,
    handler_for,
    handles,
    outing_kinds,
    outing_of,
    placed_by,
    presence_of,
    sight_of,
    witnessed_of,
)


def test_every_sentence_type_has_a_handler():
    assert set(typing.get_args(ast.Statement)) == set(HANDLERS)


def test_a_sentence_type_has_one_handler():
    with pytest.raises(ValueError, match="two handlers for Enter"):
        handles(ast.Enter)(lambda story, s: None)
    with pytest.raises(LookupError, match="no handler for Name"):
        handler_for(ast.Name("x"))  # type: ignore[arg-type]


def test_a_handler_sees_the_story_through_its_context(monkeypatch):
    """A new sentence kind is a handler in the table; it acts through `StoryContext`."""
    seen: list[str] = []

    def shout(story: StoryContext, s: ast.Aside) -> None:
        seen.append(f"{s.kind}: {sorted(story.world.present)} after {story.events} events")

    monkeypatch.setitem(HANDLERS, ast.Aside, shout)
    session = tell("Sally and Anne are in the room.\nSally leaves.")
    session.story.tell(ast.Aside("shout"))
    assert seen == ["shout: ['Anne'] after 1 events"]


def test_hooks_run_after_every_action():
    actors: list[str] = []

    def note(story: StoryContext, action) -> None:
        actors.append(action.actor)

    handlers.after_action(note)
    try:
        session = tell("Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.")
    finally:
        AFTER_ACTION.remove(note)
    assert actors == ["Sally", "Sally"]
    assert answer(session, "Where does Sally believe the marble is?") == ("basket",)


def test_the_handler_table_imports_nothing_of_the_story_when_it_runs():
    """Its imports of the story's types are for type checking only: it is a leaf."""
    tree = MODULES["tomcli.story.handlers"].tree
    imported = [node.module or "" for node in tree.body if isinstance(node, python_ast.ImportFrom)]
    assert imported and not [name for name in imported if name.startswith("tomcli.story")]


STORY_LAYER_MODULES = [name for name in MODULES if name.startswith("tomcli.story")] + [
    "tomcli.perception.bridge",
    "tomcli.perception.pipeline",
    "tomcli.interfaces.draw.graphs",
    "tomcli.logic.engines",
    "tomcli.logic.engines.view",
    "tomcli.logic.engines.explicit",
    "tomcli.logic.engines.general.engine",
]


@pytest.mark.parametrize("name", STORY_LAYER_MODULES)
def test_no_module_of_the_story_layer_touches_a_private_name_of_another(name):
    assert private_uses(MODULES[name]) == []


def test_telling_does_not_import_the_story():
    assert "tomcli.story.story" not in {
        base for base, _, _ in imported_names(MODULES["tomcli.story.sentences.telling"])
    }


# ---------------------------------------------------------------------- the words explanations use

SAYS_NOTHING_OF = {  # sentence kinds whose actions no explanation names (no event, no outing, …)
    ast.Away,
    ast.Saw,
    ast.Stay,
    ast.Setting,
    ast.Aside,
    ast.Trust,
    ast.Tell,
}


def _registering(field: str) -> set[type]:
    return {kind for kind, explained in EXPLAINED.items() if getattr(explained, field) is not None}


def test_every_sentence_type_registers_what_explanations_say_of_it():
    """A new sentence kind registers its words with its handler, or is listed here as saying none."""
    assert set(EXPLAINED) == set(HANDLERS)
    says = {kind for kind, explained in EXPLAINED.items() if explained != SAYS_NOTHING}
    assert says == set(HANDLERS) - SAYS_NOTHING_OF
    assert _registering("event") == {
        *(ast.Put, ast.Hide, ast.Move, ast.Remove, ast.Look, ast.Fact, ast.Enter, ast.Together),
        *(ast.Observed, ast.Noticed, ast.PutBack, ast.Prior, ast.GoTo),
    }
    assert outing_kinds() == {ast.Leave, ast.Gaze, ast.Enter, ast.StopWatching, ast.GoTo, ast.Unseen}
    assert _registering("witnessed") == {ast.Observed, ast.Noticed, ast.Hide}  # a hiding: by its agent alone
    assert _registering("placed") == {ast.Put, ast.Hide, ast.Move, ast.Fact, ast.Prior}
    assert _registering("presence") == {ast.Enter, ast.Leave, ast.Presence, ast.GoTo, ast.WaitFor}
    assert _registering("sight") == {
        *(ast.Enter, ast.Leave, ast.Gaze, ast.GoTo, ast.Unseen, ast.WaitFor, ast.Watch, ast.StopWatching)
    }


def test_a_sentence_s_words_are_looked_up_by_its_kind():
    sally, marble, box = ast.Name("Sally"), ast.Name("marble"), ast.Name("box")
    put = ast.Put(sally, marble, box)
    said = event_of(put, "the marble", "the box", "Sally put it there", str)
    assert said == ("Sally", "put the marble in the box", "put the marble in the box")
    seen = ast.Observed(put, (ast.Name("Anne"),), True)
    assert event_of(seen, "the marble", "the box", "…", str) == said  # a witness sentence: its action's
    assert actor_of(seen) == "Sally" and witnessed_of(seen) == ((ast.Name("Anne"),), True)
    assert event_of(ast.Aside("sigh"), "the marble", "the box", "Sally sighs", str) == (
        None,
        '"Sally sighs"',
        '"Sally sighs"',
    )  # a kind with no event words is quoted
    assert outing_of(ast.Leave(sally, ast.Name("kitchen"))) == (sally, "had left the kitchen")
    assert outing_of(ast.Gaze(sally, False)) == (sally, None)  # looking back takes no one away
    assert placed_by(ast.Move(sally, marble, None, box)) == (marble, box)
    assert presence_of(ast.Presence((sally,), ast.Name("hall"))) == (
        (sally,),
        "was in the hall from the start",
    )
    assert sight_of(ast.Gaze(sally, True)) == (sally, "looked away")
    assert actor_of(ast.Fact(marble, box)) is None and placed_by(ast.Leave(sally, None)) is None
