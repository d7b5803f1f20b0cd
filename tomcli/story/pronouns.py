"""`She goes out for a walk.`, `Anne puts it in the box.`: a sentence with a pronoun is about the one
agent (`He`, `She`, `They`, however capitalised) or the one object (`it`, `them`) the sentence before
it names (`Sally takes the marble.`), or it is refused at the pronoun, with the candidates.

Names only: genders are not known, so `He` after a sentence about Sally is Sally too.
"""

from __future__ import annotations

from typing import Any

from tomcli.language import ast
from tomcli.language.node import Node
from tomcli.language.transformer import is_personal, is_pronoun, unknown_pronoun
from tomcli.story.story import Story


def resolved(referring: ast.Referring, story: Story) -> ast.Statement:
    """The sentence with its pronouns respelled as the agent or object the last sentence told names."""
    meant: dict[bool, str] = {}
    for pronoun in ast.names_in(referring.statement):
        if not is_pronoun(pronoun) or is_personal(pronoun) in meant:
            continue
        personal = is_personal(pronoun)
        named = _agents_named(story) if personal else _objects_named(story)
        if len(named) != 1:
            listed = f" (the sentence before names {', '.join(sorted(named))})" if named else ""
            raise unknown_pronoun(pronoun, listed)
        meant[personal] = next(iter(named))
    statement: ast.Statement = _respelled(referring.statement, meant)
    return statement


def _last_told(story: Story) -> ast.Statement | None:
    told = story.mark()
    return story.statement(told - 1) if told else None


def _agents_named(story: Story) -> set[str]:
    """The agents the sentence told last names (none before the first)."""
    last = _last_told(story)
    if last is None:
        return set()
    if isinstance(last, ast.Aside):  # `Sally has a marble.`: not told to the world, but named
        return {agent.text for agent in last.mentioned_agents}
    agents = story.world.agents
    return {found for name in ast.names_in(last) if (found := agents.get(name.text))}


def _objects_named(story: Story) -> set[str]:
    """The objects (not containers, rooms or agents) the sentence told last names."""
    last = _last_told(story)
    if last is None:
        return set()
    if isinstance(last, ast.Aside):
        return {thing.text for thing in last.mentioned_things}
    world = story.world
    return {
        found
        for name in ast.names_in(last)
        if (found := world.things.get(name.text)) in world.objects and found not in world.containers
    }


def _respelled(value: Any, meant: dict[bool, str]) -> Any:
    """`value` with every pronoun written as what it means (`meant`: by whether it is personal),
    at the pronoun's columns."""
    if isinstance(value, ast.Name):
        return ast.Name(meant[is_personal(value)], value.span) if is_pronoun(value) else value
    if isinstance(value, Node):
        return type(value)(*[_respelled(getattr(value, field), meant) for field in value.fields])
    if isinstance(value, tuple):
        return tuple(_respelled(part, meant) for part in value)
    return value
