"""A goal on a story: its clauses as yes/no questions, each true or not in the story as it stands.

A clause is a question the registry answers (`Does Anne know where the marble is?`), its answer
wanted yes, or no (`Sally does not know …`); two clauses need the story itself: `Everyone knows
where c is` (every agent of the story, the planner's own aside) and `Everyone who wants c will
look for it where it is` (the agents whose desires name c, `tomcli.story.sentences.goals`; with
`something` for c, every desire of the story).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.formulas import variables
from tomcli.story.english import listing, the
from tomcli.story.questions.registry import ask
from tomcli.story.story import Story


@dataclass(frozen=True)
class Clause:
    """One clause, read on a story: what it says in words, and the questions that decide it."""

    said: str
    questions: tuple[ast.Question, ...]  # all yes, or (negated) not all yes
    negated: bool

    def holds(self, story: Story) -> bool:
        yes = all(ask(story, question).value is True for question in self.questions)
        return yes != self.negated


def clauses(story: Story, goal: ast.Goal, everyone: tuple[str, ...]) -> tuple[Clause, ...]:
    """The goal's clauses on this story; `everyone`: the agents `Everyone …` means.

    Raises `TomError` for a formula with a variable; a name the story does not know is refused
    when a clause is first decided (`Clause.holds`).
    """
    return tuple(_clause(story, wanted, everyone) for wanted in goal.clauses)


def objects_of(goal: ast.Goal) -> frozenset[str] | None:
    """The object names the goal is about (None: a formula, which may be about any)."""
    names: set[str] = set()
    for wanted in goal.clauses:
        question = wanted.question
        if isinstance(question, ast.Formal):
            return None
        if isinstance(question, (ast.EveryoneKnows, ast.DesiresMet, ast.Knows)):
            if question.obj is None:
                return None  # whatever anyone wants
            names.add(question.obj.text)
        elif isinstance(question, (ast.Whether, ast.KnowsThat)) and isinstance(
            question.proposition, ast.InProp
        ):
            names.add(question.proposition.obj.text)
    return frozenset(names)


def _clause(story: Story, wanted: ast.Wanted, everyone: tuple[str, ...]) -> Clause:
    question, world = wanted.question, story.world
    if isinstance(question, ast.EveryoneKnows):
        obj = world.resolve_thing(question.obj)
        asked: tuple[ast.Question, ...] = tuple(ast.Knows((), ast.Name(a), question.obj) for a in everyone)
        return Clause(f"everyone knows where {the(obj)} is", asked, wanted.negated)
    if isinstance(question, ast.DesiresMet):
        if question.obj is None:
            return _every_desire(story, wanted.negated)
        named = question.obj
        obj = world.resolve_thing(named)
        wanting = tuple(agent for agent, wants in world.desires.items() if obj in wants)
        place = world.location.get(obj)
        if place is None:
            raise TomError(
                f"{the(obj)} is in no container, so nobody can look for it where it is", column=None
            )
        asked = tuple(ast.Whether((ast.Name(a),), ast.InProp(named, ast.Name(place))) for a in wanting)
        who = listing(wanting) if wanting else f"everyone who wants {the(obj)} (nobody does)"
        said = f"{who} will look for {the(obj)} where it is"
        return Clause(said, asked, wanted.negated)
    if isinstance(question, ast.Formal) and variables(question.formula):
        raise TomError(
            f"a goal is something true or false: {question.formula} has variables",
            column=None,
            hint="name every constant, e.g. 'B_Anne In(marble, box)'",
        )
    return Clause(_said(question, wanted.negated), (question,), wanted.negated)


def _every_desire(story: Story, negated: bool) -> Clause:
    """`Everyone who wants something finds it`: each agent believes each thing she wants is where it
    is.  A wanted thing in no container (held, or never placed) cannot be looked for in one: it asks
    nothing, as it asks nothing of `Where will Anne look for it?`."""
    world = story.world
    asked = tuple(
        ast.Whether((ast.Name(agent),), ast.InProp(ast.Name(obj), ast.Name(place)))
        for agent, wants in sorted(world.desires.items())
        for obj in wants
        if (place := world.location.get(obj)) is not None
    )
    return Clause("everyone who wants something will look for it where it is", asked, negated)


def _said(question: ast.Question, negated: bool) -> str:
    """The clause in words, as a goal would say it."""
    chain = "".join(f"{b} believes " for b in getattr(question, "believers", ()))
    not_ = "does not " if negated else ""
    if isinstance(question, ast.Knows):
        know = "know" if negated else "knows"
        return f"{chain}{question.agent} {not_}{know} where {the(question.obj.text)} is"
    if isinstance(question, ast.KnowsThat):
        know = "know" if negated else "knows"
        inner = "".join(f"{b} believes " for b in question.inner)
        return f"{chain}{question.agent} {not_}{know} that {inner}{_proposition(question.proposition)}"
    if isinstance(question, ast.KnowsKnowing):
        knowing = "does not know" if question.negated else "knows"
        known = f"{question.knower} {knowing} where {the(question.obj.text)} is"
        if question.agent is None:
            return f"not: {chain}{known}" if negated else f"{chain}{known}"
        know = "know" if negated else "knows"
        return f"{chain}{question.agent} {not_}{know} that {known}"
    if isinstance(question, ast.Whether):
        if not question.believers:
            return (
                f"not: {_proposition(question.proposition)}"
                if negated
                else _proposition(question.proposition)
            )
        *before, last = question.believers
        lead = "".join(f"{b} believes " for b in before)
        verb = "does not believe" if negated else "believes"
        return f"{lead}{last} {verb} {_proposition(question.proposition)}"
    formula = cast(ast.Formal, question).formula  # the grammar's last kind of clause
    return f"not ({formula})" if negated else str(formula)


def _proposition(proposition: ast.Proposition) -> str:
    if isinstance(proposition, ast.SeesProp):
        return f"{proposition.observer} sees {proposition.observed}"
    where = "is not in" if proposition.negated else "is in"
    return f"{the(proposition.obj.text)} {where} {the(proposition.container.text)}"
