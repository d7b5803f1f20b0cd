"""`She goes out for a walk.`: a sentence whose agent is `He`, `She` or `They` is about the one agent
the sentence before it names (`Sally puts her marble in her basket.`), or it is refused.

Names only: genders are not known, so `He` after a sentence about Sally is Sally too.
"""

from __future__ import annotations

from typing import Any

from tomcli.language import ast
from tomcli.language.node import Node
from tomcli.language.transformer import PERSONAL, unknown_pronoun
from tomcli.story.story import Story


def resolved(referring: ast.Referring, story: Story) -> ast.Statement:
    """The sentence with its pronouns respelled as the agent the last sentence told names."""
    pronoun = next(n for n in ast.names_in(referring.statement) if n.text in PERSONAL)
    named = _agents_named(story)
    if len(named) != 1:
        listed = f" (the sentence before names {', '.join(sorted(named))})" if named else ""
        raise unknown_pronoun(pronoun, listed)
    (agent,) = named
    statement: ast.Statement = _respelled(referring.statement, agent)
    return statement


def _agents_named(story: Story) -> set[str]:
    """The agents the sentence told last names (none before the first)."""
    told = story.mark()
    if not told:
        return set()
    agents = story.world.agents
    return {found for name in ast.names_in(story.statement(told - 1)) if (found := agents.get(name.text))}


def _respelled(value: Any, agent: str) -> Any:
    """`value` with every `He`, `She`, `They` name written as `agent`, at the pronoun's columns."""
    if isinstance(value, ast.Name):
        return ast.Name(agent, value.span) if value.text in PERSONAL else value
    if isinstance(value, Node):
        return type(value)(*[_respelled(getattr(value, field), agent) for field in value.fields])
    if isinstance(value, tuple):
        return tuple(_respelled(part, agent) for part in value)
    return value
