"""A goal's clauses, read on a story: what each says, and whether it holds."""

from __future__ import annotations

import pytest

from tests.support.storytelling import tell
from tomcli.errors import TomError
from tomcli.language.parser import parse_goal
from tomcli.planning.goals import clauses, objects_of
from tomcli.planning.search import plan

STORY = """Anne and Sally are in the room.
Anne puts the marble in the basket.
Anne leaves the room.
Sally moves the marble to the box.
Anne enters the room.
Anne wants the marble.
"""


def read(goal: str) -> list[tuple[str, bool]]:
    session = tell(STORY)
    return [
        (c.said, c.holds(session.story)) for c in clauses(session.story, parse_goal(goal), ("Anne", "Sally"))
    ]


@pytest.mark.parametrize(
    ("goal", "read_as"),
    [
        ("Anne knows where the marble is", [("Anne knows where the marble is", False)]),
        ("Sally knows where the marble is", [("Sally knows where the marble is", True)]),
        ("Anne does not know where the marble is", [("Anne does not know where the marble is", True)]),
        ("Anne believes the marble is in the basket", [("Anne believes the marble is in the basket", True)]),
        (
            "Sally does not believe that Anne believes the marble is in the basket",
            [("Sally believes Anne does not believe the marble is in the basket", False)],
        ),
        ("The marble is in the box", [("the marble is in the box", True)]),
        ("Everyone knows where the marble is", [("everyone knows where the marble is", False)]),
        (
            "Everyone who wants the marble will look for it where it is",
            [("Anne will look for the marble where it is", False)],
        ),
        ("B_Sally In(marble, box)", [("B_Sally In(marble, box)", True)]),
    ],
)
def test_each_clause_is_said_and_decided_on_the_story(goal, read_as):
    assert read(goal) == read_as


def test_a_conjunction_is_its_clauses_in_order():
    assert read("Sally knows where the marble is and Anne knows where the marble is") == [
        ("Sally knows where the marble is", True),
        ("Anne knows where the marble is", False),
    ]


def test_not_knowing_that_someone_was_told_is_not_knowing_that_they_believe_it():
    """The issue's own example: what Anne was told is what the goal wants her to believe."""
    assert read("Anne believes the marble is in the box and Sally does not know that Anne was told.") == [
        ("Anne believes the marble is in the box", False),
        ("Sally does not know that Anne believes the marble is in the box", True),
    ]
    assert read("Sally does not know that Anne was told where the marble is") == [
        ("Sally does not know that Anne knows where the marble is", True),
    ]


def test_was_told_with_nothing_told_is_refused_with_what_to_say():
    with pytest.raises(TomError, match="does not say what Anne was told") as refused:
        parse_goal("Sally does not know that Anne was told.")
    assert "was told where the marble is" in (refused.value.hint or "")


def test_a_plan_tells_anne_so_that_sally_cannot_know_what_was_said():
    found = plan(
        tell(STORY), "Anne believes the marble is in the box and Sally does not know that Anne was told"
    )
    assert found.solved and found.replayed
    told = [step.step.sentence for step in found.steps]
    assert told[-1] == "Robot tells Anne that the marble is in the box."  # privately: Sally sees, not hears


def test_a_formula_with_a_variable_is_no_goal():
    with pytest.raises(TomError) as refused:
        read("B_Sally In(marble, x)")
    assert "variables" in refused.value.message and refused.value.hint


def test_the_objects_of_a_goal_narrow_what_the_robot_talks_about():
    assert objects_of(parse_goal("Anne knows where the marble is and the ball is in the box")) == {
        "marble",
        "ball",
    }
    assert objects_of(parse_goal("B_Anne In(marble, box)")) is None


@pytest.mark.parametrize(
    "goal",
    ["Everyone who wants something finds it.", "Everyone who wants something will look for it where it is"],
)
def test_every_desire_at_once_asks_of_each_agent_each_thing_she_wants(goal):
    session = tell(STORY + "Sally wants the ball.\nSally puts the ball in the basket.")
    (clause,) = clauses(session.story, parse_goal(goal), ("Anne", "Sally"))
    assert clause.said == "everyone who wants something will look for it where it is"
    asked = {
        (q.believers[0].text, q.proposition.obj.text, q.proposition.container.text) for q in clause.questions
    }
    assert asked == {("Anne", "marble", "box"), ("Sally", "ball", "basket")}
    assert not clause.holds(session.story)  # Anne still believes the marble is in the basket
    assert objects_of(parse_goal(goal)) is None


def test_every_desire_holds_when_nobody_wants_anything_or_the_wanted_is_in_no_container():
    session = tell("Anne is in the room.\nAnne wants the ball.")
    (clause,) = clauses(session.story, parse_goal("Everyone who wants something finds it."), ("Anne",))
    assert clause.questions == () and clause.holds(session.story)
