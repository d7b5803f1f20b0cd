"""The grammar: every sentence and question form (its syntax errors: test_syntax_errors.py)."""

from __future__ import annotations

import pytest

from tests.support.storytelling import one, question
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.language.vocabulary import grammar_path
from tomcli.logic.formulas import And, Atom, Believes, Iff, Implies, Not, Or, Sees, Var


def names(items) -> list[str]:
    return [n.text for n in items]


@pytest.mark.parametrize(
    "text",
    [
        "Sally enters the room.",
        "Sally entered the room",
        "sally ENTERS",
        "Sally enters.",
        "Sally ENTERED THE room",
    ],
)
def test_enter_forms(text):
    if text.startswith("sally"):
        with pytest.raises(TomError):
            parse_line(text)
        return
    item = one(text)
    assert isinstance(item, ast.Enter) and item.agent.text == "Sally"


@pytest.mark.parametrize("verb", ["leaves", "left", "exits", "exited"])
def test_leave_forms(verb):
    item = one(f"Sally {verb} the room.")
    assert isinstance(item, ast.Leave) and item.room.text == "room"
    assert one(f"Sally {verb}").room is None


@pytest.mark.parametrize(
    "text",
    [
        "Sally puts the marble in the basket.",
        "Sally put marble into basket",
        "Sally placed the marble into the basket?",
    ],
)
def test_put_forms(text):
    item = one(text)
    assert isinstance(item, ast.Put)
    assert (item.agent.text, item.obj.text, item.container.text) == ("Sally", "marble", "basket")


@pytest.mark.parametrize(
    "text",
    [
        "Sally removes the marble from the basket.",
        "Sally removed marble from basket",
        "Sally takes the marble out of the basket",
        "Sally took the marble out of basket.",
    ],
)
def test_remove_forms(text):
    item = one(text)
    assert isinstance(item, ast.Remove) and item.container.text == "basket" and item.obj.text == "marble"


def test_pick_up_names_no_container():
    item = one("Sally picks up the red cube.")
    assert isinstance(item, ast.Remove) and item.container is None and item.obj.text == "red cube"


@pytest.mark.parametrize(
    "text,source",
    [
        ("Anne moves the marble to the box.", None),
        ("Anne moved the marble from the basket to the box", "basket"),
        ("Anne moves the marble into the box", None),
    ],
)
def test_move_forms(text, source):
    item = one(text)
    assert isinstance(item, ast.Move) and item.target.text == "box"
    assert (item.source.text if item.source else None) == source


def test_multiword_names_numbers_and_underscores():
    item = one("A puts the green_bucket 2 into the big blue box 10.")
    assert (item.obj.text, item.container.text) == ("green_bucket 2", "big blue box 10")


def test_initial_fact_and_presence():
    fact = one("The red cube is in box 1.")
    assert isinstance(fact, ast.Fact) and (fact.obj.text, fact.container.text) == ("red cube", "box 1")
    group = one("A, B and C are in the room.")
    assert isinstance(group, ast.Presence) and names(group.agents) == ["A", "B", "C"]
    assert names(one("A, B, and C are in the room").agents) == ["A", "B", "C"]
    assert names(one("A is in the room.").agents) == ["A"]


def test_several_sentences_on_a_line_and_comments():
    items = parse_line("Sally enters. Anne enters. # they both come in")
    assert [type(i) for i in items] == [ast.Enter, ast.Enter]
    assert parse_line("   # only a comment") == ()
    assert parse_line("") == ()


def test_one_letter_agents():
    item = one("A enters the room")
    assert item.agent.text == "A"


# ---------------------------------------------------------------- questions


def test_where_questions():
    assert question("Where is the red cube?") == ast.Where((), ast.Name("red cube"))
    assert question("where is red cube") == ast.Where((), ast.Name("red cube"))
    q = question("Where does A believe that B thinks that C believes the red cube is?")
    assert names(q.believers) == ["A", "B", "C"] and not q.looks
    assert names(question("Where does A think the red cube is").believers) == ["A"]


def test_where_looks():
    q = question("Where will A look for the red cube?")
    assert names(q.believers) == ["A"] and q.looks
    q = question("Where does A think that B searches for the red cube?")
    assert names(q.believers) == ["A", "B"] and q.looks


def test_yes_no_questions():
    q = question("Does A believe that B believes that the red cube is in box 1?")
    assert isinstance(q, ast.Whether) and names(q.believers) == ["A", "B"]
    assert q.proposition == ast.InProp(ast.Name("red cube"), ast.Name("box 1"))
    assert question("Is the red cube in box 1?") == ast.Whether(
        (), ast.InProp(ast.Name("red cube"), ast.Name("box 1"))
    )
    assert question("Does A see B?") == ast.Whether((), ast.SeesProp(ast.Name("A"), ast.Name("B")))
    assert question("Does A believe B sees C").proposition == ast.SeesProp(ast.Name("B"), ast.Name("C"))
    assert question("Does A believe the cube is not in box 1").proposition.negated


def test_what_and_who_questions():
    assert question("What does A believe is in box 1?") == ast.WhatIn((ast.Name("A"),), ast.Name("box 1"))
    assert question("What is in box 1?") == ast.WhatIn((), ast.Name("box 1"))
    q = question("Who believes that B thinks the red cube is in box 1?")
    assert isinstance(q, ast.Who) and names(q.believers) == ["B"]


def test_very_deep_question_parses_without_recursion():
    depth = 5000
    text = "Where does " + " ".join(["A believes that"] * depth) + " the cube is?"
    assert len(question(text).believers) == depth


# ---------------------------------------------------------------- formal queries


def test_formal_ascii_and_unicode():
    x = Var("x")
    cube = Atom("In", ("red_cube", x))
    assert question("B_A B_B In(red_cube, x)").formula == Believes("A", Believes("B", cube))
    assert question("A ◁ B").formula == Sees("A", "B")
    assert question("sees(A, B)").formula == Sees("A", "B")
    assert question("A <| B").formula == Sees("A", "B")
    p, q = Atom("In", ("a", "b")), Atom("In", ("c", "d"))
    assert question("~In(a, b) & In(c, d)").formula == And(Not(p), q)
    assert question("¬In(a, b) ∧ In(c, d)").formula == And(Not(p), q)
    assert question("In(a, b) | In(c, d)").formula == Or(p, q)
    assert question("In(a, b) ∨ In(c, d)").formula == Or(p, q)
    assert question("In(a, b) -> In(c, d)").formula == Implies(p, q)
    assert question("In(a, b) → In(c, d)").formula == Implies(p, q)
    assert question("In(a, b) <-> In(c, d)").formula == Iff(p, q)
    assert question("In(a, b) ↔ In(c, d)").formula == Iff(p, q)
    assert question("B_x In(a, y)").formula == Believes(Var("x"), Atom("In", ("a", Var("y"))))


def test_formal_precedence():
    p, q, r = (Atom("P", (n,)) for n in "abc")
    assert question("P(a) & P(b) | P(c)").formula == Or(And(p, q), r)
    assert question("P(a) -> P(b) -> P(c)").formula == Implies(p, Implies(q, r))
    assert question("~(P(a) | P(b))").formula == Not(Or(p, q))
    assert question("Holds(a, b, c)").formula == Atom("Holds", ("a", "b", "c"))


def test_formula_text_round_trips():
    for text in ["B_A B_B In(red cube, x)", "¬In(x, box 1) ∧ B_A In(x, box 1)", "(A ◁ B) ∨ (B ◁ A)"]:
        formula = question(text).formula
        assert question(str(formula)).formula == formula


def test_a_question_spans_its_words_and_a_formal_query_its_own_symbols():
    line = "Sally enters. Where does Sally think the red cube is? => box 1"
    assert [item.span for item in parse_line(line)] == [(1, 13), (15, 53)]
    text = "In(a, b)? B_A ~(A ◁ B)"
    first, second = parse_line(text)
    assert text[first.span[0] - 1 : first.span[1] - 1] == "In(a, b"  # from the first to the last symbol
    assert text[second.span[0] - 1 : second.span[1] - 1] == "B_A ~(A ◁ B"  # its own, not the line's


def test_parsing_the_same_line_again_gives_the_same_spans():
    text = "Where is the cube? In(c, d)"
    spans = [item.span for item in parse_line(text)]
    parse_line.cache_clear()
    assert [item.span for item in parse_line(text)] == spans == [(1, 18), (20, 27)]


# ---------------------------------------------------------------- expectations


def test_expectations():
    assert one("Where is the cube? => box 1").expected == (("box 1",),)
    assert one("Where is the cube => box 1, box 2").expected == (("box 1",), ("box 2",))
    assert one("Is the cube in box 1? => yes").expected is True
    assert one("Is the cube in box 1? => no").expected is False
    assert one("Where is the cube? => nowhere").expected == ()
    assert one("Who believes the cube is in box 1? => A and B").expected == (("A",), ("B",))
    assert one("B_x In(c, y) => (A, box 1), (B, box 2)").expected == (("A", "box 1"), ("B", "box 2"))
    assert one("Who believes the cube is in box 1? => no one").expected == ()


# ---------------------------------------------------------------- errors


def test_grammar_file_is_the_top_level_one_or_packaged():
    assert grammar_path().name == "tom.lark" and grammar_path().parent.name == "grammar"


# ---------------------------------------------------------------- articles


@pytest.mark.parametrize(
    ("text", "statement"),
    [
        (
            "Sally puts a ball in a box.",
            ast.Put(ast.Name("Sally"), ast.Name("ball"), ast.Name("box")),
        ),
        (
            "Sally puts an apple into an old box.",
            ast.Put(ast.Name("Sally"), ast.Name("apple"), ast.Name("old box")),
        ),
        ("a ball is in a box.", ast.Fact(ast.Name("ball"), ast.Name("box"))),
        ("Sally enters a kitchen.", ast.Enter(ast.Name("Sally"), ast.Name("kitchen"))),
    ],
)
def test_a_and_an_are_articles_like_the(text, statement):
    assert parse_line(text) == (statement,)


@pytest.mark.parametrize(
    ("text", "statement"),
    [
        ("A enters.", ast.Enter(ast.Name("A"), None)),
        ("An enters.", ast.Enter(ast.Name("An"), None)),
        ("Ella saw a cat.", ast.Aside("sighting")),
        ("Ella saw A cat.", ast.Aside("sighting")),
    ],
)
def test_capital_a_is_still_an_agent_and_sightings_keep_their_article(text, statement):
    assert parse_line(text) == (statement,)


def test_a_and_a_b_are_still_agents_in_a_group():
    (presence,) = parse_line("A, B and C are in the room.")
    assert isinstance(presence, ast.Presence)
    assert [a.text for a in presence.agents] == ["A", "B", "C"]
