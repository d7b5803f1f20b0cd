"""Questions become the paper's model queries (Definition 4): the formula built and its value."""

from __future__ import annotations

import pytest

from tests.support.storytelling import question, tell
from tomcli.errors import TomError
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.registry import ask

FALSE_BELIEF = """
Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne moves the marble to the box.
"""

# For every container: in it and believed in it, or not in it and believed not in it.
KNOWS_SALLY = " ∧ ".join(
    f"((In(marble, {c}) ∧ B_Sally In(marble, {c})) ∨ (¬In(marble, {c}) ∧ B_Sally ¬In(marble, {c})))"
    for c in ("basket", "box")
)


@pytest.fixture(params=["view", "explicit"])
def session(request):
    return tell(FALSE_BELIEF, request.param)


def asked(session, text: str) -> Answer:
    return ask(session.story, question(text))


@pytest.mark.parametrize(
    ("text", "formula", "value"),
    [
        ("Where is the marble?", "In(marble, x)", ("box",)),
        ("Where is the marble really?", "In(marble, x)", ("box",)),
        ("Where does Sally believe the marble is?", "B_Sally In(marble, x)", ("basket",)),
        ("Where does Anne believe the marble is?", "B_Anne In(marble, x)", ("box",)),
        (
            "Where does Anne believe that Sally believes the marble is?",
            "B_Anne B_Sally In(marble, x)",
            ("basket",),
        ),
        ("Where will Sally look for the marble?", "B_Sally In(marble, x)", ("basket",)),
        ("Where does Anne think Sally looks for the marble?", "B_Anne B_Sally In(marble, x)", ("basket",)),
        ("What is in the box?", "In(x, box)", ("marble",)),
        ("What is in the basket?", "In(x, basket)", ()),
        ("What does Sally believe is in the basket?", "B_Sally In(x, basket)", ("marble",)),
        ("Who believes the marble is in the basket?", "B_x In(marble, basket)", ("Sally",)),
        ("Who believes the marble is not in the basket?", "B_x ¬In(marble, basket)", ("Anne",)),
        (
            "Who believes that Sally believes the marble is in the basket?",
            "B_x B_Sally In(marble, basket)",
            ("Anne", "Sally"),
        ),
        ("Who believes Anne sees Sally?", "B_x Anne ◁ Sally", ()),
        ("Where was the marble at the beginning?", "In(marble, x)", ("basket",)),
    ],
)
def test_questions_with_names_for_answers(session, text, formula, value):
    answer = asked(session, text)
    assert (str(answer.formula), answer.value) == (formula, value)


@pytest.mark.parametrize(
    ("text", "formula", "value"),
    [
        ("Does Sally believe the marble is in the basket?", "B_Sally In(marble, basket)", True),
        ("Does Sally believe the marble is in the box?", "B_Sally In(marble, box)", False),
        (
            "Does Anne believe that Sally believes the marble is not in the box?",
            "B_Anne B_Sally ¬In(marble, box)",
            True,
        ),
        ("Does Sally see Anne?", "Sally ◁ Anne", False),
        ("Is the marble in the box?", "In(marble, box)", True),
        ("Is the marble in the basket?", "In(marble, basket)", False),
        ("Does Sally know where the marble is?", KNOWS_SALLY, False),
        ("Does Anne know where the marble is?", KNOWS_SALLY.replace("Sally", "Anne"), True),
        ("Does Anne believe Sally knows where the marble is?", f"B_Anne ({KNOWS_SALLY})", False),
    ],
)
def test_yes_no_questions(session, text, formula, value):
    answer = asked(session, text)
    assert (str(answer.formula), answer.value) == (formula, value)
    assert answer.say == ("Yes." if value else "No.")


@pytest.mark.parametrize(
    ("text", "value", "say"),
    [
        ("In(marble, box)", True, "Yes."),
        ("B_Sally In(marble, box)", False, "No."),
        ("B_Sally In(marble, x)", ("basket",), "basket."),
        ("B_Anne In(x, basket)", (), "Nothing."),
        ("B_x In(marble, y)", (("Anne", "box"), ("Sally", "basket")), "(Anne, box) and (Sally, basket)."),
        ("In(x, y) ∧ ¬B_Sally In(x, y)", (("marble", "box"),), "(marble, box)."),
        ("B_Sally In(x, box) ∧ In(x, y)", (), "Nothing."),
    ],
)
def test_formal_queries_with_no_one_or_several_variables(session, text, value, say):
    answer = asked(session, text + "?")
    assert (answer.value, answer.say) == (value, say)


def test_formal_queries_take_the_storys_spelling_of_names():
    session = tell("A is in the room.\nA puts the red cube in the green_bucket.")
    answer = asked(session, "In(red_cube, green bucket)?")
    assert str(answer.formula) == "In(red cube, green_bucket)" and answer.value is True


def test_formal_queries_refuse_a_thing_where_an_agent_stands(session):
    with pytest.raises(TomError, match="'marble' stands where only an agent may") as refused:
        asked(session, "B_marble In(marble, x)?")
    assert "e.g. Sally" in (refused.value.hint or "")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("Where does Bob believe the marble is?", "no agent called 'Bob'"),
        ("Where is the pebble?", "no object or container called 'pebble'"),
        ("Does Sally believe the marble is in the drawer?", "no object or container called 'drawer'"),
        ("Who believes Sally sees Bob?", "no agent called 'Bob'"),
    ],
)
def test_names_a_question_uses_must_have_been_told(session, text, message):
    with pytest.raises(TomError, match=message):
        asked(session, text)


def test_where_was_is_memory_not_the_present(session):
    session.feed("Anne picks up the marble.")
    assert asked(session, "Where is the marble?").value == ()
    assert asked(session, "Where was the marble at the beginning?").value == ("basket",)


def test_no_definite_belief_is_told_apart_from_a_belief_in_no_container():
    private = tell(
        "Sally, Anne and Bob are in the room.\n"
        "Sally puts the marble in the basket.\n"
        "Anne privately told Sally that the marble is in the box."
    )
    unsure = asked(private, "Where does Bob believe that Sally believes the marble is?")
    assert (str(unsure.formula), unsure.value) == ("B_Bob B_Sally In(marble, x)", ())
    assert unsure.say == "Bob is not sure where Sally believes the marble is."
    taken = tell("A is in the room.\nA puts the red cube in box 1.\nA picks up the red cube.")
    nowhere = asked(taken, "Where does A believe the red cube is?")
    assert (nowhere.value, nowhere.say) == ((), "A believes the red cube is not in any box.")


class Looked(tuple):
    """An answer's agents that count how often one is looked for among them (each look scans them)."""

    looks = 0

    def __contains__(self, item: object) -> bool:
        Looked.looks += 1
        return super().__contains__(item)


@pytest.mark.parametrize("asked", ["Who knows where the cube is?", "Who believes the cube is in box 1?"])
def test_who_questions_rest_on_each_agent_without_scanning_the_answer_for_each(asked, monkeypatch):
    """Guards the time of `Who knows where …?` and `Who believes …?` among thousands of agents: what
    the answer rests on is said agent by agent, and looking each one up in the answer's tuple cost
    the agents squared (10,000 agents: 70 s)."""
    from tomcli.story.questions.registry import rests_on

    monkeypatch.setattr(Looked, "looks", 0)
    names = [f"P{k}" for k in range(30)]
    session = tell(", ".join(names[:-1]) + f" and {names[-1]} are in the room.\nP1 puts the cube in box 1.")
    found = ask(session.story, question(asked))
    counted = Answer(found.formula, Looked(found.value), found.say)
    (grounds,) = rests_on(session.story, question(asked), counted)
    assert len(grounds.parts) == 30 and Looked.looks <= 1
