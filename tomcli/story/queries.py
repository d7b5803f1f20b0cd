"""Model queries (Definition 4) on the story's engine: the formulas questions and announcements ask.

Example 4 of the paper: "Where is c?" is `In(c, x)`, "Where does i believe c is?" is
`B_i In(c, x)`; an announcement (Section 6.3) asks a pick-up or a reach query.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import reduce

from tomcli.errors import TomError
from tomcli.logic import queries
from tomcli.logic.formulas import And, Atom, Believes, Formula, Not, Or, Term, Var, believes_chain, in_atom
from tomcli.story.story import Story

X, Y = Var("x"), Var("y")
PRESENT = "Present"


def solutions(story: Story, formula: Formula) -> tuple[str, ...]:
    """`φ(x)^s` for a formula of one variable: the names that make it true, sorted."""
    return tuple(sorted(values[0] for values in query(story, formula, story.world.things)))


def whereabouts(story: Story, obj: str) -> tuple[str, ...]:
    """`In(c, x)^s`: where the object really is (no container, or one)."""
    return solutions(story, in_atom(obj, X))


def pick_up_query(agent: str, obj: str) -> Formula:
    """`In(c, x) ∧ ¬B_i In(c, x)` (Section 6.3): where c is, and i does not believe it is."""
    return And(in_atom(obj, X), Not(Believes(agent, in_atom(obj, X))))


def reach_query(agent: str, container: str) -> Formula:
    """`¬In(x, b) ∧ B_i In(x, b)` (Section 6.3): what i wrongly believes to be in b."""
    return And(Not(in_atom(X, container)), Believes(agent, in_atom(X, container)))


def knows_where(story: Story, agent: Term, obj: str, inner: tuple[str, ...] = ()) -> Formula:
    """A knows where c is: for every container, A believes truly whether c is in it; with an inner
    chain of believers (`… where Sally thinks c is`), whether they believe it is."""
    if not story.world.containers:
        raise TomError(
            "there is no container in the story yet",
            column=None,
            hint="put something somewhere first, e.g. 'Sally puts the marble in the basket.'",
        )
    parts: list[Formula] = []
    for container in sorted(story.world.containers):
        atom = believes_chain(inner, in_atom(obj, container))
        parts.append(Or(And(atom, Believes(agent, atom)), And(Not(atom), Believes(agent, Not(atom)))))
    return reduce(And, parts)


def present_query(agent: Term, room: Term) -> Formula:
    """`Present(i, r)`: i ∈ Φ_r.  Presence is public (Section 5.1), so it is read from reality."""
    return Atom(PRESENT, (agent, room))


def query(story: Story, formula: Formula, constants: Iterable[str]) -> set[tuple[str, ...]]:
    """Definition 4 on the story's engine (the engine's `constants_at` narrows the search)."""
    engine = story.engine
    return queries.answer(engine.holds, formula, constants, story.world.agents, engine.constants_at)
