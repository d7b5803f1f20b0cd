"""The question forms people ask beyond the paper's: who is where, knowing that, and where one thinks another
will look; each on the fast view engine and on the general one, and the scenario that uses them all."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS, question, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.story import english
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.registry import ask

FALSE_BELIEF = """
Sally and Anne are in the room.
Sally puts the cube in box 1.
Sally leaves.
Anne moves the cube to box 2.
"""
ROOMS = """
Sally entered the kitchen.
Anne entered the hall.
Bob entered the kitchen.
"""


@pytest.fixture(params=["view", "general"])
def engine(request) -> str:
    return request.param


def asked(story_text: str, engine: str, text: str) -> Answer:
    return ask(tell(story_text, engine).story, question(text))


@pytest.mark.parametrize(
    ("text", "formula", "value", "say"),
    [
        ("Who is in the room?", "Present(x, room)", ("Anne",), "Anne is in the room."),
        ("Is Sally in the room?", "Present(Sally, room)", False, "No."),
        ("Is Anne in the room?", "Present(Anne, room)", True, "Yes."),
        ("Where is Sally?", "Present(Sally, x)", (), "Sally is not in the room."),
        ("Where is Anne?", "Present(Anne, x)", ("room",), "Anne is in the room."),
        (
            "Does Anne know that the cube is in box 2?",
            "In(cube, box 2) ∧ B_Anne In(cube, box 2)",
            True,
            "Yes.",
        ),
        ("Does Sally know the cube is in box 2?", "In(cube, box 2) ∧ B_Sally In(cube, box 2)", False, "No."),
        (
            "Does Sally know that the cube is in box 1?",
            "In(cube, box 1) ∧ B_Sally In(cube, box 1)",
            False,
            "No.",
        ),
        (
            "Does Anne believe that Sally knows the cube is in box 1?",
            "B_Anne (In(cube, box 1) ∧ B_Sally In(cube, box 1))",
            False,
            "No.",
        ),
        ("Does Anne know that Sally sees Anne?", "Sally ◁ Anne ∧ B_Anne Sally ◁ Anne", False, "No."),
        (
            "Where does Sally think Anne will look for the cube?",
            "B_Sally B_Anne In(cube, x)",
            ("box 1",),
            "Sally believes Anne will look for the cube in box 1.",
        ),
        (
            "Where does Anne think that Sally will look for the cube?",
            "B_Anne B_Sally In(cube, x)",
            ("box 1",),
            "Anne believes Sally will look for the cube in box 1.",
        ),
    ],
)
def test_questions_in_the_one_room(engine, text, formula, value, say):
    answer = asked(FALSE_BELIEF, engine, text)
    assert (str(answer.formula), answer.value, answer.say) == (formula, value, say)


@pytest.mark.parametrize(
    ("text", "value", "say"),
    [
        ("Who is in the kitchen?", ("Sally", "Bob"), "Sally and Bob are in the kitchen."),
        ("Who is in the hall?", ("Anne",), "Anne is in the hall."),
        ("Is Anne in the kitchen?", False, "No."),
        ("Is Bob in the kitchen?", True, "Yes."),
        ("Where is Anne?", ("hall",), "Anne is in the hall."),
    ],
)
def test_presence_with_named_rooms(engine, text, value, say):
    answer = asked(ROOMS, engine, text)
    assert (answer.value, answer.say) == (value, say)


def test_presence_follows_comings_and_goings(engine):
    session = tell(ROOMS + "Anne exited the hall.\nSally exited the kitchen.", engine)
    assert ask(session.story, question("Who is in the hall?")).say == "Nobody is in the hall."
    assert ask(session.story, question("Where is Anne?")).say == "Anne is not in any room."
    assert ask(session.story, question("Who is in the kitchen?")).value == ("Bob",)


def test_who_is_in_the_room_before_anyone_came():
    answer = asked("", "view", "Who is in the room?")
    assert (answer.value, answer.say) == ((), "Nobody is in the room.")


@pytest.mark.parametrize(
    ("story", "text", "message", "hint"),
    [
        (ROOMS, "Who is in the kitchn?", "no room called 'kitchn'", "did you mean 'kitchen'?"),
        (ROOMS, "Who is in the room?", "this story names its rooms", "e.g. '... the hall.'"),
        (FALSE_BELIEF, "Who is in the kitchen?", "one unnamed room", "name every room"),
        (FALSE_BELIEF, "Where is Bob?", "no agent called 'Bob'", None),
        (FALSE_BELIEF, "Does Bob know that the cube is in box 2?", "no agent called 'Bob'", None),
    ],
)
def test_presence_questions_refuse_names_the_story_never_told(story, text, message, hint):
    with pytest.raises(TomError) as caught:
        asked(story, "view", text)
    assert message in caught.value.message
    assert hint is None or hint in (caught.value.hint or "")


@pytest.mark.parametrize(
    ("text", "node"),
    [
        ("Who is in the room?", ast.InRoom(None, ast.Name("room"))),
        ("Who is in the kitchen?", ast.InRoom(None, ast.Name("kitchen"))),
        ("Is Sally in the room?", ast.InRoom(ast.Name("Sally"), ast.Name("room"))),
        ("Where is Sally?", ast.InRoom(ast.Name("Sally"), None)),
        (
            "Does Anne know that the cube is in box 2?",
            ast.KnowsThat((), ast.Name("Anne"), ast.InProp(ast.Name("cube"), ast.Name("box 2"))),
        ),
        (
            "Does Bob believe Anne knows the cube is in box 2?",
            ast.KnowsThat(
                (ast.Name("Bob"),), ast.Name("Anne"), ast.InProp(ast.Name("cube"), ast.Name("box 2"))
            ),
        ),
        (
            "Where does Sally think Anne will look for the cube?",
            ast.Where((ast.Name("Sally"), ast.Name("Anne")), ast.Name("cube"), looks=True),
        ),
    ],
)
def test_each_form_parses_to_its_node(text, node):
    assert question(text) == node


@pytest.mark.parametrize("name", ["questions_people_ask", "questions_people_ask_rooms"])
def test_the_scenarios_of_these_questions_hold_on_both_engines(name):
    lines = (SCENARIOS / f"{name}.tom").read_text().splitlines()
    values = {}
    for engine in ("view", "general"):
        session = tell("", engine)
        replies = [r for n, line in enumerate(lines, 1) for r in session.feed(line, n)]
        assert replies and all(r.passed for r in replies if r.expected is not None)
        values[engine] = [r.answer.value for r in replies]
    assert values["view"] == values["general"]


@pytest.mark.parametrize(
    ("story_text", "found", "say"),
    [
        (FALSE_BELIEF, ("Anne",), "Anne knows where the cube is."),
        (
            FALSE_BELIEF + "Sally enters.\nAnne tells Sally that the cube is in box 2.",
            ("Anne", "Sally"),
            "Anne and Sally know where the cube is.",
        ),
        (
            FALSE_BELIEF + "Anne leaves.\nSally enters.\nSally moves the cube to box 1.",
            ("Sally",),
            "Sally knows where the cube is.",
        ),
        (
            FALSE_BELIEF + "Anne leaves.\nBob enters.\nBob moves the cube to box 3.",
            ("Bob",),
            "Bob knows where the cube is.",
        ),
    ],
)
def test_who_knows_where_is_each_agent_asked_whether_it_knows(engine, story_text, found, say):
    answer = asked(story_text, engine, "Who knows where the cube is?")
    assert answer.value == found and answer.say == say
    session = tell(story_text, engine)
    for agent in session.story.world.agents:
        (reply,) = session.feed(f"Does {agent} know where the cube is?")
        assert reply.answer.value is (agent in found)


def test_who_knows_counts_a_true_belief_however_it_came_and_why_says_each_in_turn():
    story_text = FALSE_BELIEF + "Anne leaves.\nBob enters.\nBob moves the cube to box 3.\nBob leaves."
    session = tell(story_text + "\nCat enters.\nCat moves the cube to box 1.\nCat leaves.")
    (reply,) = session.feed("Who knows where the cube is?")
    assert reply.answer.value == ("Cat", "Sally")  # Sally never saw it leave box 1: she is right by luck
    (reply,) = session.feed("Why?")
    assert (
        reply.say.startswith("Sally knows: ")
        and "Anne does not: " in reply.say
        and "Cat knows: " in reply.say
    )
    assert english.who_knows("cube", ()) == "Nobody knows where the cube is."


@pytest.mark.parametrize(
    ("text", "rows", "say"),
    [
        (
            "Where do Sally and Anne think the cube is?",
            (("Sally", "box 1"), ("Anne", "box 2")),
            "Sally believes the cube is in box 1. Anne believes the cube is in box 2.",
        ),
        (
            "Where will Anne and Sally look for the cube?",
            (("Anne", "box 2"), ("Sally", "box 1")),
            "Anne will look for the cube in box 2. Sally will look for the cube in box 1.",
        ),
        (
            "Where do Anne, Sally and Anne believe that Sally thinks the cube is?",
            (("Anne", "box 1"), ("Sally", "box 1"), ("Anne", "box 1")),
            "Anne believes that Sally believes the cube is in box 1. Sally believes that Sally believes "
            "the cube is in box 1. Anne believes that Sally believes the cube is in box 1.",
        ),
    ],
)
def test_a_group_is_asked_where_each_of_them_thinks_in_turn(engine, text, rows, say):
    answer = asked(FALSE_BELIEF, engine, text)
    assert answer.value == rows and answer.say == say
    assert str(answer.formula).startswith("B_x")


def test_a_groups_query_names_only_the_agents_asked_and_asks_as_they_are_answered():
    """A group's formula was `B_x …`, as if every agent were asked."""
    session = tell(FALSE_BELIEF + "\nBob enters the room.")
    (reply,) = session.feed("Where do Anne and Sally believe that Sally thinks the cube is?")
    query = reply.answer.query
    assert query == "B_Anne B_Sally In(cube, x); B_Sally B_Sally In(cube, x)" and "Bob" not in query
    assert [r.answer.value for r in session.feed(query)] == [("box 1",), ("box 1",)]
    assert reply.to_json()["formula"] == query


def test_a_groups_answers_are_expected_as_rows_and_explained_each_in_turn():
    session = tell(FALSE_BELIEF)
    (reply,) = session.feed("Where do Sally and Anne think the cube is? => (Sally, box 1), (Anne, box 2)")
    assert reply.passed
    (reply,) = session.feed("Why?")
    assert reply.say.startswith("Sally put the cube in box 1") and "Anne moved" in reply.say


# ---------------------------------------------------------------------- knowing whether another knows


@pytest.mark.parametrize(
    ("text", "node"),
    [
        (
            "Does Anne know that Sally does not know where the cube is?",
            ast.KnowsKnowing((), ast.Name("Anne"), ast.Name("Sally"), ast.Name("cube"), True),
        ),
        (
            "Does Anne know Sally knows where the cube is?",
            ast.KnowsKnowing((), ast.Name("Anne"), ast.Name("Sally"), ast.Name("cube"), False),
        ),
        (
            "Does Anne think that Sally does not know where the cube is?",
            ast.KnowsKnowing((ast.Name("Anne"),), None, ast.Name("Sally"), ast.Name("cube"), True),
        ),
        (
            "Does Bob think Anne knows that Sally does not know where the cube is?",
            ast.KnowsKnowing((ast.Name("Bob"),), ast.Name("Anne"), ast.Name("Sally"), ast.Name("cube"), True),
        ),
    ],
)
def test_knowing_whether_another_knows_parses_to_its_node(text, node):
    assert question(text) == node


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("Does Anne know that Sally does not know where the cube is?", True),  # she saw Sally leave first
        ("Does Anne know that Sally knows where the cube is?", False),
        ("Does Sally know that Anne knows where the cube is?", True),  # true, and Sally thinks so
        ("Does Sally know that Anne does not know where the cube is?", False),
        ("Does Anne think that Sally does not know where the cube is?", True),
        ("Does Sally think that Anne does not know where the cube is?", False),
    ],
)
def test_knowing_whether_another_knows_is_a_true_belief_of_it(engine, text, value):
    """`K_A φ` is `φ ∧ B_A φ` for φ Sally's knowing where the cube is (or not), as `Does A know that p?`:
    the answer is the other's knowing (`Does Sally know where …?`) and the belief of it."""
    session = tell(FALSE_BELIEF, engine)
    (reply,) = session.feed(text)
    assert reply.answer.value is value and reply.say == english.yes_no(value)
    asked, inner = (
        text.removeprefix("Does ").removesuffix("?").split(" ", 1)[0],
        text.split("that ", 1)[1][:-1],
    )
    if " know that " not in text:
        return
    knower, knowing = inner.split(" ", 1)
    (knows,) = session.feed(f"Does {knower} know where the cube is?")
    (believed,) = session.feed(f"Does {asked} think that {inner}?")
    holds = knows.answer.value is not knowing.startswith("does not")
    assert value is (holds and believed.answer.value is True)


def test_why_says_whether_the_other_knows_and_whether_the_one_asked_believes_it():
    session = tell(FALSE_BELIEF)
    session.feed("Does Anne know that Sally does not know where the cube is?")
    (why,) = session.feed("Why?")
    assert why.say.startswith("Sally does not know where the cube is: Sally believes the cube is in box 1")
    assert "Anne does not believe Sally knows where the cube is: Anne believes that Sally believes" in why.say
