"""Questions become model queries (Definition 4); answers become what the robot says.

Example 4 of the paper: "Where is c?" is `In(c, x)`, "Where does i believe c is?" is
`B_i In(c, x)`, and belief iterates to any depth.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import reduce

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
    Var,
    believes_chain,
    in_atom,
    map_terms,
    terms,
    variables,
)
from tomcli.story.story import Story, the

X = Var("x")
Value = bool | tuple[str, ...] | tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Answer:
    """A query, its answer (`formula^s`), and the sentence to say."""

    formula: Formula
    value: Value
    say: str

    def json_value(self) -> bool | list:
        if isinstance(self.value, bool):
            return self.value
        return [list(v) if isinstance(v, tuple) else v for v in self.value]


def ask(story: Story, question: ast.Question) -> Answer:
    """Answer a question about the story as it stands."""
    if isinstance(question, ast.Where):
        return _where(story, question)
    if isinstance(question, ast.Whether):
        believers = [story.world.resolve_agent(b) for b in question.believers]
        formula = believes_chain(believers, _proposition(story, question.proposition))
        value = story.engine.holds(formula)
        return Answer(formula, value, "Yes." if value else "No.")
    if isinstance(question, ast.WhatIn):
        return _what_in(story, question)
    if isinstance(question, ast.Who):
        return _who(story, question)
    if isinstance(question, ast.Knows):
        return _knows(story, question)
    if isinstance(question, ast.WhereWas):
        return _where_was(story, question)
    return _formal(story, question.formula)


def _where_was(story: Story, q: ast.WhereWas) -> Answer:
    """Memory: `In(c, x)` in the first state of the story's history that placed c."""
    obj = story.world.resolve_thing(q.obj)
    first = story.world.first_location.get(obj)
    places = (first,) if first else ()
    where = f"in {the(first)}" if first else "not in any container"
    return Answer(in_atom(obj, X), places, f"At the beginning, the {obj} was {where}.")


def _knows(story: Story, q: ast.Knows) -> Answer:
    """`Does A know where c is?`: for every container, A believes truly whether c is in it."""
    believers = [story.world.resolve_agent(b) for b in q.believers]
    agent, obj = story.world.resolve_agent(q.agent), story.world.resolve_thing(q.obj)
    if not story.world.containers:
        raise TomError(
            "there is no container in the story yet",
            column=None,
            hint="put something somewhere first, e.g. 'Sally puts the marble in the basket.'",
        )
    parts = []
    for container in sorted(story.world.containers):
        atom = in_atom(obj, container)
        parts.append(Or(And(atom, Believes(agent, atom)), And(Not(atom), Believes(agent, Not(atom)))))
    knows = parts[0]
    for part in parts[1:]:
        knows = And(knows, part)
    formula = believes_chain(believers, knows)
    value = story.engine.holds(formula)
    return Answer(formula, value, "Yes." if value else "No.")


def _query(story: Story, formula: Formula, constants) -> set[tuple[str, ...]]:
    """Definition 4 on the story's engine (the engine's `constants_at` narrows the search)."""
    occurs = getattr(story.engine, "constants_at", None)
    return queries.answer(story.engine.holds, formula, constants, story.world.agents, occurs)


def _one_variable(story: Story, formula: Formula) -> tuple[str, ...]:
    found = _query(story, formula, story.world.things)
    return tuple(sorted(values[0] for values in found))


def _where(story: Story, q: ast.Where) -> Answer:
    believers = [story.world.resolve_agent(b) for b in q.believers]
    obj = story.world.resolve_thing(q.obj)
    formula = believes_chain(believers, in_atom(obj, X))
    places = _one_variable(story, formula)
    if q.looks and believers:
        *outer, searcher = believers
        where = f"in {listing(map(the, places))}" if places else f"in no {container_noun(story)}"
        say = _prefix(outer) + f"{searcher} will look for {the(obj)} {where}."
    elif places or not believers or _believes_in_none(story, believers, obj):
        say = _prefix(believers) + f"{the(obj)} is {_in_places(story, places)}."
    else:  # neither in some container nor in none: e.g. a bystander of a private telling
        first, *rest = believers
        say = f"{first} is not sure where " + _prefix(rest) + f"{the(obj)} is."
    return Answer(formula, places, _capitalise(say))


def _believes_in_none(story: Story, believers: list[str], obj: str) -> bool:
    """Does the chain believe the object is in no container (rather than have no definite belief)?"""
    nowhere = [Not(in_atom(obj, x)) for x in sorted(story.world.containers)]
    return not nowhere or story.engine.holds(believes_chain(believers, reduce(And, nowhere)))


def _what_in(story: Story, q: ast.WhatIn) -> Answer:
    believers = [story.world.resolve_agent(b) for b in q.believers]
    container = story.world.resolve_thing(q.container)
    formula = believes_chain(believers, in_atom(X, container))
    objects = _one_variable(story, formula)
    if objects:
        verb = "is" if len(objects) == 1 else "are"
        say = _prefix(believers) + f"{listing(map(the, objects))} {verb} in {the(container)}."
    else:
        say = _prefix(believers) + f"nothing is in {the(container)}."
    return Answer(formula, objects, _capitalise(say))


def _who(story: Story, q: ast.Who) -> Answer:
    believers = [story.world.resolve_agent(b) for b in q.believers]
    proposition = _proposition(story, q.proposition)
    formula = believes_chain([X, *believers], proposition)
    agents = tuple(sorted(a for (a,) in _query(story, formula, ())))
    content = _prefix(believers, lead="that ") + describe(proposition)
    if not agents:
        say = f"Nobody believes {content}."
    else:
        say = f"{listing(agents)} {'believes' if len(agents) == 1 else 'believe'} {content}."
    return Answer(formula, agents, say)


def _formal(story: Story, formula: Formula) -> Answer:
    resolved = substitute_names(story, formula)
    open_vars = variables(resolved)
    found = _query(story, resolved, story.world.things)
    if not open_vars:
        value = bool(found)
        return Answer(resolved, value, "Yes." if value else "No.")
    if len(open_vars) == 1:
        single = tuple(sorted(v[0] for v in found))
        return Answer(resolved, single, (listing(single) or "Nothing") + ".")
    rows = tuple(sorted(found))
    say = listing(f"({', '.join(row)})" for row in rows) or "Nothing"
    return Answer(resolved, rows, say + ".")


def substitute_names(story: Story, formula: Formula) -> Formula:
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


def _proposition(story: Story, p: ast.Proposition) -> Formula:
    if isinstance(p, ast.SeesProp):
        return Sees(story.world.resolve_agent(p.observer), story.world.resolve_agent(p.observed))
    atom = in_atom(story.world.resolve_thing(p.obj), story.world.resolve_thing(p.container))
    return Not(atom) if p.negated else atom


# ---------------------------------------------------------------- English


def listing(items) -> str:
    """`a`, `a and b`, `a, b and c`."""
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def container_noun(story: Story) -> str:
    """What to call containers in "not in any …": `box` if they are all boxes."""
    heads = {c.replace("_", " ").split()[0] for c in story.world.containers}
    return (
        heads.pop()
        if len(heads) == 1 and any(c.split()[-1].isdigit() for c in story.world.containers)
        else "container"
    )


def _in_places(story: Story, places: tuple[str, ...]) -> str:
    return f"in {listing(map(the, places))}" if places else f"not in any {container_noun(story)}"


def _prefix(believers: list[str], lead: str = "") -> str:
    """`A believes that B believes that ` for a chain of believers."""
    if not believers:
        return ""
    return lead + " that ".join(f"{b} believes" for b in believers) + " "


def describe(formula: Formula) -> str:
    if isinstance(formula, Not) and isinstance(formula.operand, Atom):
        obj, container = formula.operand.args
        return f"{the(str(obj))} is not in {the(str(container))}"
    if isinstance(formula, Atom):
        obj, container = formula.args
        return f"{the(str(obj))} is in {the(str(container))}"
    if isinstance(formula, Sees):
        return f"{formula.observer} sees {formula.observed}"
    return str(formula)


def _capitalise(text: str) -> str:
    return text[:1].upper() + text[1:]
