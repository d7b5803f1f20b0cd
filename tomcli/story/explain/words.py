"""The English of an explanation's events: what a sentence did to the atom, who saw it, s0.

Each sentence kind registers its words with its handler (`tomcli.story.handlers.Explained`);
these functions say them for the atom an explanation is about.
"""

from __future__ import annotations

from collections.abc import Sequence

from tomcli.language import ast
from tomcli.logic.formulas import Atom
from tomcli.story import english
from tomcli.story.explain.explanation import Clock, Placing
from tomcli.story.handlers import Naming, event_of
from tomcli.story.story import Story


def event_words(
    statement: ast.Statement, atom: Atom[str], sentence: str, name: Naming = str
) -> tuple[str | None, str, str]:
    """The event in words: who did it (None: a fact), after "saw" (`Sally put the cube in box 1`)
    and on its own (`… put …`), its agents said by `name` (as written, by default)."""
    obj, container = (english.the(str(arg)) for arg in atom.args)
    subject, base, past = event_of(statement, obj, container, sentence, name)
    return subject, whole(subject, base), whole(subject, past)


def whole(subject: str | None, predicate: str) -> str:
    """`Sally moved the cube …`, or the predicate alone for a fact."""
    return predicate if subject is None else f"{subject} {predicate}"


def together(view: Sequence[str], listener: str | None = None) -> str:
    """`Sally`, `Sally and Anne both`, `A, B and C all` (the listener among them: `you`)."""
    named = view if listener is None else [english.addressed(agent, listener) for agent in view]
    if len(named) <= 1:
        return english.listing(named)
    return f"{english.listing(named)} {'both' if len(named) == 2 else 'all'}"


def from_the_start(
    story: Story, atom: Atom[str], changed: bool, placing: Placing, times: Clock, *, lines: bool = True
) -> str:
    """φ's value in s0, when the view saw no assignment to it (with the set-up line that said so)."""
    initially = atom in story.initial_facts
    obj, container = english.the(str(atom.args[0])), english.the(str(atom.args[1]))
    start = f"At the start, {obj} was {'' if initially else 'not '}in {container}"
    if initially and lines:
        line = _setup_line(story, atom, placing, times)
        start += f" (line {line})" if line else ""
    return start + ("." if changed else ", and nothing has changed that.")


def _setup_line(story: Story, atom: Atom[str], placing: Placing, times: Clock) -> int | None:
    """The line of the set-up sentence (`The cube is in box 1.`, before any event) that placed the object."""
    things = story.world.things
    for index in range(story.mark()):
        fact = story.statement(index)
        if times[index]:
            return None
        if (
            isinstance(fact, ast.Fact)
            and (things.get(fact.obj.text), things.get(fact.container.text)) == atom.args
        ):
            return placing(index)[0]
    return None
