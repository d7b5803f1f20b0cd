"""The handler table: every sentence type has one handler, hooks run after actions, and the
story layer's modules reach into no other module's private names."""

from __future__ import annotations

import ast as python_ast
import typing

import pytest

from tests.support.storytelling import answer, tell
from tests.test_architecture import MODULES, imported_names, private_uses
from tomcli.language import ast
from tomcli.story import handlers
from tomcli.story.handlers import AFTER_ACTION, HANDLERS, StoryContext, handler_for, handles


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
    "tomcli.logic.engines.general",
]


@pytest.mark.parametrize("name", STORY_LAYER_MODULES)
def test_no_module_of_the_story_layer_touches_a_private_name_of_another(name):
    assert private_uses(MODULES[name]) == []


def test_telling_does_not_import_the_story():
    assert "tomcli.story.story" not in {
        base for base, _, _ in imported_names(MODULES["tomcli.story.telling"])
    }
