"""`Why …?` answered, and what an announcement rests on (Section 6.3).

`Why does A believe p?` explains the premise, or says it is false and explains what the view
does believe; `Why?` alone explains what the answer or announcement before it rests on.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.formulas import And, Atom, Believes, Formula, Not, believes_chain, in_atom
from tomcli.story import english
from tomcli.story.explain.explanation import Clock, Explanation, Grounds, Placing, Target, target_of
from tomcli.story.queries import X, solutions
from tomcli.story.questions.registry import explained_forms
from tomcli.story.story import Story


def announced(story: Story, formula: Formula, value: object) -> Target | None:
    """What an announcement (Section 6.3) rests on: the listener's belief `B_i In(o, c)`.

    A reach `¬In(x, b) ∧ B_i In(x, b)` found o (`value`): i believes o is in b.  A pick-up
    `In(c, x) ∧ ¬B_i In(c, x)` rests on where i does believe c is (if i believes it nowhere,
    on `B_i ¬In(c, x)` at the place x where c is).  The robot said it to i, so i is the listener.
    """
    target = _announced(story, formula, value)
    return None if target is None else replace(target, listener=target.believers[0])


def _announced(story: Story, formula: Formula, value: object) -> Target | None:
    if not isinstance(formula, And):
        return None
    if isinstance(formula.right, Believes):  # a reach: B_i In(x, b), x found
        return target_of(formula.right, value)
    wrong = formula.right.operand if isinstance(formula.right, Not) else None
    if not (isinstance(wrong, Believes) and isinstance(wrong.agent, str) and isinstance(formula.left, Atom)):
        return None
    obj = formula.left.args[0]
    places = solutions(story, Believes(wrong.agent, in_atom(str(obj), X)))
    if places:
        return Target((wrong.agent,), in_atom(str(obj), places[0]))
    return target_of(Believes(wrong.agent, Not(formula.left)), value)


@dataclass(frozen=True)
class Why:
    """A `Why …?` answered: whether its premise holds, the English, and the explanation given."""

    formula: Formula
    holds: bool
    say: str
    explanation: Explanation | None


def why(
    story: Story, question: ast.Why, last: Sequence[Grounds], placing: Placing, times: Clock | None = None
) -> Why:
    """`Why does A believe p?` (or, with no proposition, what the answer or announcement before it
    rests on, one target per object announced): the premise, then why."""
    if question.proposition is None:
        if not last:
            raise TomError(
                "there is no answer before this 'Why?' that I can explain",
                column=None,
                hint=f"'Why?' explains an answer to {explained_forms()}; ask one of those first",
            )
        explanations = [grounds.explained(story, placing, times) for grounds in last]
        explanation = _joined(explanations)
        formula = explanation.target.formula
        for target in last[1:]:
            formula = And(formula, target.formula)
        holds = [explained.holds for explained in explanations]
        answer = all(holds) if None not in holds else story.holds(formula)  # the records say it
        return Why(formula, answer, explanation.say, explanation)
    proposition = question.proposition
    if not isinstance(proposition, ast.InProp):
        raise TomError(
            "I can explain beliefs about where things are, not yet about who sees whom",
            column=None,
            hint="ask e.g. 'Why does Sally believe the cube is in box 1?'",
        )
    believers = tuple(story.world.resolve_agent(name) for name in question.believers)
    obj, container = (
        story.world.resolve_thing(proposition.obj),
        story.world.resolve_thing(proposition.container),
    )
    target = Target(believers, in_atom(obj, container), proposition.negated)
    if story.holds(target.formula):
        explanation = target.explained(story, placing, times)
        return Why(target.formula, True, explanation.say, explanation)
    return _false_premise(story, target, placing, times)


def explain_all(
    story: Story, grounds: Sequence[Grounds], placing: Placing, times: Clock | None
) -> Explanation:
    """What an answer rests on, explained, one after the other (`--explain`)."""
    return _joined([each.explained(story, placing, times) for each in grounds])


def _joined(explanations: Sequence[Explanation]) -> Explanation:
    """Several explanations said one after the other (a reach announces each object it found)."""
    first, *others = explanations
    if not others:
        return first
    return Explanation(
        first.target,
        tuple(event for explanation in explanations for event in explanation.because),
        " ".join(explanation.say for explanation in explanations),
        all(explanation.available for explanation in explanations),
        " ".join(explanation.spoken for explanation in explanations),
    )


def _false_premise(story: Story, target: Target, placing: Placing, times: Clock | None) -> Why:
    """Say the premise is false, what the view does believe, and why."""
    obj = str(target.atom.args[0])
    places = solutions(story, believes_chain(target.believers, in_atom(obj, X)))
    believed = english.where(target.believers, obj, places, story.world.containers, sure=bool(places))
    decisive = Target(target.believers, in_atom(obj, places[0])) if places else target
    explanation = decisive.explained(story, placing, times)
    return Why(target.formula, False, f"No. {believed} {explanation.say}", explanation)
