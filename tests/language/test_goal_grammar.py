"""The grammar's other start symbol, `goal`: what `tom plan --goal` reads (`parse_goal`)."""

from __future__ import annotations

import pytest

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_goal
from tomcli.logic.formulas import Believes, in_atom

ANNE, SALLY, MARBLE = ast.Name("Anne"), ast.Name("Sally"), ast.Name("marble")
IN_BOX = ast.InProp(MARBLE, ast.Name("box"))


@pytest.mark.parametrize(
    ("text", "clauses"),
    [
        ("Anne knows where the marble is.", (ast.Wanted(ast.Knows((), ANNE, MARBLE)),)),
        (
            "Anne knows where the marble is and Sally does not know where the marble is",
            (ast.Wanted(ast.Knows((), ANNE, MARBLE)), ast.Wanted(ast.Knows((), SALLY, MARBLE), True)),
        ),
        (
            "Anne believes the marble is in the box and Sally does not believe that Anne believes "
            "the marble is in the box.",
            (
                ast.Wanted(ast.Whether((ANNE,), IN_BOX)),
                ast.Wanted(ast.Whether((SALLY, ANNE), IN_BOX), True),
            ),
        ),
        ("Anne will look for the marble in the box.", (ast.Wanted(ast.Whether((ANNE,), IN_BOX)),)),
        ("Everyone knows where the marble is.", (ast.Wanted(ast.EveryoneKnows(MARBLE)),)),
        (
            "Everyone who wants the marble will look for it where it is.",
            (ast.Wanted(ast.DesiresMet(MARBLE)),),
        ),
        ("The marble is in the box", (ast.Wanted(ast.Whether((), IN_BOX)),)),
        (
            "Anne does not know that the marble is in the box",
            (ast.Wanted(ast.KnowsThat((), ANNE, IN_BOX), True),),
        ),
        ("B_Anne In(marble, box)", (ast.Wanted(ast.Formal(Believes("Anne", in_atom("marble", "box")))),)),
    ],
)
def test_a_goal_is_a_conjunction_of_yes_no_questions(text, clauses):
    assert parse_goal(text) == ast.Goal(clauses)


def test_a_goal_that_stops_early_is_refused_with_the_column_and_what_was_expected():
    with pytest.raises(TomError) as refused:
        parse_goal("Anne knows where the")
    assert refused.value.column == 21 and refused.value.expected
