"""Questions become model queries (Definition 4), run on the story's engine.

Example 4 of the paper: "Where is c?" is `In(c, x)`, "Where does i believe c is?" is
`B_i In(c, x)`, and belief iterates to any depth.  This module resolves the names a
question uses, builds its formula and runs it; `tomcli.story.english` says the result.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import reduce
from typing import cast

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic import queries
from tomcli.logic.formulas import (
    And,
    Atom,
    Believes,
    Formula,
    Not,
    Or,
    Sees,
    Term,
    Var,
    believes_chain,
    in_atom,
    map_terms,
    terms,
    variables,
)
from tomcli.story import checks, english
from tomcli.story.story import Story

X, Y = Var("x"), Var("y")
PRESENT = "Present"
Value = bool | tuple[str, ...] | tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Answer:
    """A question answered: the query asked, what it found, and the sentence to say.

    `formula` is the model query (Definition 4) with names as the story spells them.
    `value` is its answer `formula^s`: yes or no for a formula with no variable, the sorted
    names found for one variable, or sorted tuples of names for several (a group's question: its
    agents' rows in the group's order).  `say` is the English sentence the robot says.
    `tomcli.story.render` shows a value as words or JSON.  `parts`: a group's question, each
    agent's own answer (what `Why?` explains).
    """

    formula: Formula
    value: Value
    say: str
    parts: tuple[Answer, ...] = ()


def ask(story: Story, question: ast.Question) -> Answer:
    """Answer a question about the story as it stands; an unknown name raises `TomError`."""
    if isinstance(question, ast.Where):
        return _where(story, question)
    if isinstance(question, ast.WhereEach):
        return _where_each(story, question)
    if isinstance(question, ast.Whether):
        return _whether(story, question)
    if isinstance(question, ast.WhatIn):
        return _what_in(story, question)
    if isinstance(question, ast.Who):
        return _who(story, question)
    if isinstance(question, ast.Knows):
        return _knows(story, question)
    if isinstance(question, ast.KnowsThat):
        return _knows_that(story, question)
    if isinstance(question, ast.WhoKnows):
        return _who_knows(story, question)
    if isinstance(question, ast.InRoom):
        return _in_room(story, question)
    if isinstance(question, ast.WhereWas):
        return _where_was(story, question)
    if isinstance(question, ast.Why):
        raise TomError(
            "a 'Why' question is answered from the story's lines, which only a session keeps",
            column=None,
            hint="ask it in a story file, the shell or `tom listen`",
        )
    return _formal(story, question.formula)


def solutions(story: Story, formula: Formula) -> tuple[str, ...]:
    """`φ(x)^s` for a formula of one variable: the names that make it true, sorted."""
    return tuple(sorted(values[0] for values in _query(story, formula, story.world.things)))


def whereabouts(story: Story, obj: str) -> tuple[str, ...]:
    """`In(c, x)^s`: where the object really is (no container, or one)."""
    return solutions(story, in_atom(obj, X))


def pick_up_query(agent: str, obj: str) -> Formula:
    """`In(c, x) ∧ ¬B_i In(c, x)` (Section 6.3): where c is, and i does not believe it is."""
    return And(in_atom(obj, X), Not(Believes(agent, in_atom(obj, X))))


def reach_query(agent: str, container: str) -> Formula:
    """`¬In(x, b) ∧ B_i In(x, b)` (Section 6.3): what i wrongly believes to be in b."""
    return And(Not(in_atom(X, container)), Believes(agent, in_atom(X, container)))


def _where(story: Story, q: ast.Where) -> Answer:
    """`B_… In(c, x)`; with no place found, whether the chain believes c is in no container."""
    believers = _believers(story, q.believers)
    obj = story.world.resolve_thing(q.obj)
    formula = believes_chain(believers, in_atom(obj, X))
    places = solutions(story, formula)
    looks = q.looks and bool(believers)
    sure = looks or bool(places) or not believers or _believes_in_none(story, believers, obj)
    say = english.where(believers, obj, places, story.world.containers, looks=looks, sure=sure)
    return Answer(formula, places, say)


def each_asked(q: ast.WhereEach) -> list[ast.Where]:
    """The question of `WhereEach` as each agent of its group is asked it (as its first believer)."""
    return [ast.Where((agent, *q.question.believers), q.question.obj, q.question.looks) for agent in q.group]


def _where_each(story: Story, q: ast.WhereEach) -> Answer:
    """`B_x B_… In(c, y)` for x among the group: each agent's answer, said in turn."""
    answers = [_where(story, each) for each in each_asked(q)]
    group = [story.world.resolve_agent(agent) for agent in q.group]
    rows = tuple(
        (agent, place)
        for agent, answer in zip(group, answers, strict=True)
        for place in cast(tuple[str, ...], answer.value)  # a `Where`'s answer: containers
    )
    believers = _believers(story, q.question.believers)
    formula = believes_chain((X, *believers), in_atom(story.world.resolve_thing(q.question.obj), Y))
    return Answer(formula, rows, " ".join(answer.say for answer in answers), tuple(answers))


def _believes_in_none(story: Story, believers: tuple[str, ...], obj: str) -> bool:
    """Does the chain believe the object is in no container (rather than have no definite belief)?"""
    nowhere: list[Formula] = [Not(in_atom(obj, x)) for x in sorted(story.world.containers)]
    return not nowhere or story.engine.holds(believes_chain(believers, reduce(And, nowhere)))


def _whether(story: Story, q: ast.Whether) -> Answer:
    formula = believes_chain(_believers(story, q.believers), _proposition(story, q.proposition))
    value = story.engine.holds(formula)
    return Answer(formula, value, english.yes_no(value))


def _knows(story: Story, q: ast.Knows) -> Answer:
    """`Does [B believe that] A know where c is?`: `knows_where` under the chain of believers."""
    believers = _believers(story, q.believers)
    agent, obj = story.world.resolve_agent(q.agent), story.world.resolve_thing(q.obj)
    formula = believes_chain(believers, knows_where(story, agent, obj))
    value = story.engine.holds(formula)
    return Answer(formula, value, english.yes_no(value))


def knows_where(story: Story, agent: Term, obj: str) -> Formula:
    """A knows where c is: for every container, A believes truly whether c is in it."""
    if not story.world.containers:
        raise TomError(
            "there is no container in the story yet",
            column=None,
            hint="put something somewhere first, e.g. 'Sally puts the marble in the basket.'",
        )
    parts: list[Formula] = []
    for container in sorted(story.world.containers):
        atom = in_atom(obj, container)
        parts.append(Or(And(atom, Believes(agent, atom)), And(Not(atom), Believes(agent, Not(atom)))))
    return reduce(And, parts)


def _who_knows(story: Story, q: ast.WhoKnows) -> Answer:
    """`Who knows where c is?`: `Does A know where c is?` with the unknown A ranging over agents."""
    obj = story.world.resolve_thing(q.obj)
    formula = knows_where(story, X, obj)
    agents = tuple(sorted(a for (a,) in _query(story, formula, ())))
    return Answer(formula, agents, english.who_knows(obj, agents))


def _knows_that(story: Story, q: ast.KnowsThat) -> Answer:
    """`Does A know that p?`: knowledge is true belief, `p ∧ B_A p` (under the chain of believers)."""
    believers = _believers(story, q.believers)
    agent, proposition = story.world.resolve_agent(q.agent), _proposition(story, q.proposition)
    formula = believes_chain(believers, And(proposition, Believes(agent, proposition)))
    value = story.engine.holds(formula)
    return Answer(formula, value, english.yes_no(value))


def present_query(agent: Term, room: Term) -> Formula:
    """`Present(i, r)`: i ∈ Φ_r.  Presence is public (Section 5.1), so it is read from reality."""
    return Atom(PRESENT, (agent, room))


def _in_room(story: Story, q: ast.InRoom) -> Answer:
    """`Who is in r?`, `Where is i?`, `Is i in r?`: `Present(x, r)`, `Present(i, x)`, `Present(i, r)`."""
    world = story.world
    if q.agent is None:
        room = world.resolve_room(checks.room(world, q.room), q.room)
        agents = tuple(a for a in world.agents if world.room_of(a) == room)
        return Answer(present_query(X, room), agents, english.present(room, agents))
    agent = world.resolve_agent(q.agent)
    here = world.room_of(agent)
    if q.room is None:
        found = (here,) if here is not None else ()
        return Answer(
            present_query(agent, X), found, english.where_agent(agent, here, bool(world.rooms.named))
        )
    room = world.resolve_room(checks.room(world, q.room), q.room)
    return Answer(present_query(agent, room), here == room, english.yes_no(here == room))


def _where_was(story: Story, q: ast.WhereWas) -> Answer:
    """Memory: `In(c, x)` in the first state of the story's history that placed c."""
    obj = story.world.resolve_thing(q.obj)
    first = story.world.first_location.get(obj)
    return Answer(in_atom(obj, X), (first,) if first else (), english.where_was(obj, first))


def _what_in(story: Story, q: ast.WhatIn) -> Answer:
    believers = _believers(story, q.believers)
    container = story.world.resolve_thing(q.container)
    formula = believes_chain(believers, in_atom(X, container))
    objects = solutions(story, formula)
    return Answer(formula, objects, english.what_in(believers, container, objects))


def _who(story: Story, q: ast.Who) -> Answer:
    """`B_x B_… p`: the unknown is the first believer, so it ranges over agents only."""
    believers = _believers(story, q.believers)
    proposition = _proposition(story, q.proposition)
    formula = believes_chain((X, *believers), proposition)
    agents = tuple(sorted(a for (a,) in _query(story, formula, ())))
    return Answer(formula, agents, english.who(believers, proposition, agents))


def _formal(story: Story, formula: Formula) -> Answer:
    resolved = _spell_names(story, formula)
    open_vars = variables(resolved)
    found = _query(story, resolved, story.world.things)
    if not open_vars:
        value = bool(found)
        return Answer(resolved, value, english.yes_no(value))
    if len(open_vars) == 1:
        single = tuple(sorted(v[0] for v in found))
        return Answer(resolved, single, english.names(single))
    rows = tuple(sorted(found))
    return Answer(resolved, rows, english.rows(rows))


def _query(story: Story, formula: Formula, constants: Iterable[str]) -> set[tuple[str, ...]]:
    """Definition 4 on the story's engine (the engine's `constants_at` narrows the search)."""
    engine = story.engine
    return queries.answer(engine.holds, formula, constants, story.world.agents, engine.constants_at)


def _spell_names(story: Story, formula: Formula) -> Formula:
    """Replace each name in a formal query by the story's spelling of it, or refuse."""
    spelling: dict[str, str] = {}
    for term, agent_only in terms(formula):
        if not isinstance(term, str) or (term in spelling and not agent_only):
            continue
        name = ast.Name(term)
        if agent_only and term not in story.world.agents:
            raise TomError(
                f"'{term}' stands where only an agent may (B_i, i ◁ j), but it is not an agent",
                hint="agents are capitalised names the story has mentioned"
                + (f", e.g. {next(iter(story.world.agents))}" if len(story.world.agents) else ""),
                near=term,
            )
        spelling[term] = (
            story.world.resolve_agent(name) if term[:1].isupper() else story.world.resolve_thing(name)
        )
    return map_terms(formula, lambda t: spelling.get(t, t) if isinstance(t, str) else t)


def _believers(story: Story, names: tuple[ast.Name, ...]) -> tuple[str, ...]:
    return tuple(story.world.resolve_agent(name) for name in names)


def _proposition(story: Story, p: ast.Proposition) -> Formula:
    if isinstance(p, ast.SeesProp):
        return Sees(story.world.resolve_agent(p.observer), story.world.resolve_agent(p.observed))
    atom = in_atom(story.world.resolve_thing(p.obj), story.world.resolve_thing(p.container))
    return Not(atom) if p.negated else atom
