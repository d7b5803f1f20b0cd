"""The classic false-belief tasks as people tell them: each form reads to the sentence meant."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.support.storytelling import one, question
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line

A, B = ast.Name("Sally"), ast.Name("Anne")
MARBLE, BALL, BASKET, BOX = (ast.Name(n) for n in ("marble", "ball", "basket", "box"))


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("The pencils are in the tube.", ast.Fact(ast.Name("pencils"), ast.Name("tube"))),
        ("There are smarties in the tube.", ast.Fact(ast.Name("smarties"), ast.Name("tube"))),
        ("The cake is on the table.", ast.Fact(ast.Name("cake"), ast.Name("table"), at=ast.At.on)),
        ("The key is under the mat.", ast.Fact(ast.Name("key"), ast.Name("mat"), at=ast.At.under)),
        ("The cake is on top of the fridge.", ast.Fact(ast.Name("cake"), ast.Name("fridge"), at=ast.At.on)),
        ("The tube really contains pencils.", ast.Fact(ast.Name("pencils"), ast.Name("tube"))),
        ("In fact, the tube holds pencils.", ast.Fact(ast.Name("pencils"), ast.Name("tube"))),
        ("The pencils are really in the tube.", ast.Fact(ast.Name("pencils"), ast.Name("tube"))),
        ("Sally puts the marble on the table.", ast.Put(A, MARBLE, ast.Name("table"), at=ast.At.on)),
        ("Sally takes the marble from the basket to the box.", ast.Move(A, MARBLE, BASKET, BOX)),
        ("Sally takes the cake off the table.", ast.Remove(A, ast.Name("cake"), ast.Name("table"))),
        ("Sally picks the marble up.", ast.Remove(A, MARBLE, None)),
        ("Sally picks up the marble.", ast.Remove(A, MARBLE, None)),
        ("Sally puts the marble back.", ast.PutBack(A, MARBLE)),
        ("Anne opens the tube.", ast.Aside("opening")),
        ("Anne closes the tube.", ast.Aside("opening")),
        ("Sally goes home.", ast.Leave(A, None, out=True)),
        ("Sally goes out to the playground.", ast.Leave(A, None, out=True)),
        ("Sally goes outside to play.", ast.Leave(A, None, out=True)),
        (
            "Everyone thinks there are smarties in the tube.",
            ast.Prior(ast.Name("smarties"), ast.Name("tube")),
        ),
        (
            "Everyone believes that the smarties are in the tube.",
            ast.Prior(ast.Name("smarties"), ast.Name("tube")),
        ),
        ("Sally saw that the marble is in the basket.", ast.Noticed((A,), ast.InProp(MARBLE, BASKET))),
        (
            "Both Sally and Anne saw the marble in the basket.",
            ast.Noticed((A, B), ast.InProp(MARBLE, BASKET)),
        ),
        ("Now Sally comes back.", ast.Enter(A, None, back=True)),
        ("Sally goes to the playground.", ast.GoTo(A, ast.Name("playground"))),
        ("Sally goes back to the kitchen.", ast.Enter(A, ast.Name("kitchen"))),  # a return
        ("Sally puts the marble in the basket!", ast.Put(A, MARBLE, BASKET)),
    ],
)
def test_a_classic_sentence_reads_as_meant(text, read):
    item = one(text)
    if isinstance(read, ast.Aside):  # an aside keeps what it names, for the pronouns after it
        assert isinstance(item, ast.Aside) and item.kind == read.kind
    else:
        assert item == read


def test_taking_it_out_is_a_pick_up_of_what_the_sentence_before_names():
    item = one("Anne takes it out.")
    assert isinstance(item, ast.Referring) and item.statement == ast.Remove(B, ast.Name("it"), None)


def test_several_objects_in_one_sentence_are_a_sentence_for_each():
    assert one("Sally puts the marble and the ball in the basket.") == ast.Together(
        (ast.Put(A, MARBLE, BASKET), ast.Put(A, BALL, BASKET))
    )
    assert one("The marble is in the basket and the ball is in the box.") == ast.Together(
        (ast.Fact(MARBLE, BASKET), ast.Fact(BALL, BOX))
    )
    assert one("The marble, the cube and the ball are in the box.") == ast.Together(
        (ast.Fact(MARBLE, BOX), ast.Fact(ast.Name("cube"), BOX), ast.Fact(BALL, BOX))
    )


@pytest.mark.parametrize(
    ("text", "plain"),
    [
        (
            "Sally moves the marble to the box and Anne saw it.",
            "Sally moves the marble to the box and Anne witnessed it.",
        ),
        (
            "Sally moves the marble to the box, but Anne did not see it.",
            "Sally moves the marble to the box, but Anne did not notice.",
        ),
        (
            "Sally moves the marble to the box and both Anne and Bob saw it.",
            "Sally moves the marble to the box and Anne and Bob witnessed it.",
        ),
        (
            "Sally moves the marble to the box and both Anne and Bob noticed.",
            "Sally moves the marble to the box and Anne and Bob noticed.",
        ),
    ],
)
def test_witnesses_named_as_people_name_them(text, plain):
    assert one(text) == one(plain)


def test_putting_back_and_leaving_is_the_two_sentences():
    assert one("Anne puts the marble back and leaves the room.") == ast.Together(
        (ast.PutBack(B, MARBLE), ast.Leave(B, ast.Name("room")))
    )


def test_a_place_inside_a_place_is_two_facts():
    """The second place is said to be a room: the box is a container there."""
    assert one("The cube is in the box in the kitchen.") == ast.Together(
        (ast.Fact(ast.Name("cube"), BOX), ast.Fact(BOX, ast.Name("kitchen"), room=True))
    )


def test_opening_and_looking_inside_is_a_look_into_what_was_opened():
    together = one("Anne opens the tube and looks inside.")
    assert isinstance(together, ast.Together)
    assert together.statements[1] == ast.Look(B, ast.Name("tube"))


@pytest.mark.parametrize(
    ("text", "asked"),
    [
        ("Where are the pencils?", ast.Where((), ast.Name("pencils"))),
        ("Where's the marble?", ast.Where((), MARBLE)),
        ("Where’s the marble?", ast.Where((), MARBLE)),
        ("Where's Sally?", ast.InRoom(A, None)),
        ("What's in the box?", ast.WhatIn((), BOX)),
        ("What is on the table?", ast.WhatIn((), ast.Name("table"))),
        ("Is the cake on the table?", ast.Whether((), ast.InProp(ast.Name("cake"), ast.Name("table")))),
        ("Where does Sally think the pencils are?", ast.Where((A,), ast.Name("pencils"))),
        ("Where does Sally believe the marble to be?", ast.Where((A,), MARBLE)),
        ("Which box will Sally look in for the marble?", ast.Where((A,), MARBLE, looks=True)),
        ("Which box will Sally look in?", ast.LookingIn((), A)),
        ("Which box does Anne think Sally will look in?", ast.LookingIn((B,), A)),
        ("Where will Sally look?", ast.LookingIn((), A)),
        ("Where does Anne think Sally will look first?", ast.LookingIn((B,), A)),
        ("Who put the marble in the box?", ast.WhoPut(MARBLE, BOX)),
        ("Who put the marble?", ast.WhoPut(MARBLE, None)),
        ("Who has the marble?", ast.WhoHas(MARBLE)),
        ("Who saw Sally put the marble in the basket?", ast.WhoSaw(ast.Put(A, MARBLE, BASKET))),
        ("Who saw Anne move the marble to the box?", ast.WhoSaw(ast.Move(B, MARBLE, None, BOX))),
        (
            "Does Anne know that Sally thinks the marble is in the basket?",
            ast.KnowsThat((), B, ast.InProp(MARBLE, BASKET), (A,)),
        ),
        ("Does Anne know where Sally thinks the marble is?", ast.Knows((), B, MARBLE, (A,))),
        ("Who knows where the pencils are?", ast.WhoKnows(ast.Name("pencils"))),
    ],
)
def test_a_question_people_ask_reads_as_meant(text, asked):
    assert question(text) == asked


@pytest.mark.parametrize(
    "text",
    [
        "Everyone thinks the smarties are not in the tube.",  # a prior belief says where
        "Sally puts the marble back in.",  # `back` before "in" is a filler: in what?
        "Sally goes out to.",
        "Where's?",
    ],
)
def test_a_near_miss_is_refused_not_misread(text):
    with pytest.raises(TomError) as caught:
        parse_line(text)
    assert caught.value.column is not None


@given(
    st.sampled_from(["marble", "ball", "red cube", "pencils"]),
    st.sampled_from(["basket", "box", "blue cupboard", "tube"]),
    st.sampled_from(["in", "on", "under", "inside"]),
)
def test_a_place_word_never_joins_a_name(obj, place, preposition):
    """`on`, `under` and the rest name the place; they are never part of the object's name."""
    (fact,) = parse_line(f"The {obj} is {preposition} the {place}.")
    assert isinstance(fact, ast.Fact) and (fact.obj.text, fact.container.text) == (obj, place)
    assert fact.at == {"on": ast.At.on, "under": ast.At.under}.get(preposition, ast.At.inside)
    (put,) = parse_line(f"Sally puts the {obj} {'on' if preposition == 'on' else 'in'} the {place}.")
    assert isinstance(put, ast.Put) and (put.obj.text, put.container.text) == (obj, place)
