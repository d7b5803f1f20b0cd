"""The table of question forms: every question type has an answer, every answer but a `Why`'s says
what it rests on, the forms off the model are known, and the hint of `Why?` is read from the table."""

from __future__ import annotations

import typing

import pytest

from tests.support.storytelling import question, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.formulas import in_atom
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.registry import (
    FORMS,
    answers,
    ask,
    explained_forms,
    explains,
    off_the_model,
    rests_on,
)

STORY = "Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.\n"


def test_every_question_type_has_an_answer():
    assert set(typing.get_args(ast.Question)) == set(FORMS)


def test_every_answer_but_a_why_s_says_what_it_rests_on_and_in_words():
    """A new question form registers its explanation with its answer (a forgotten one fails here)."""
    unexplained = {kind for kind, form in FORMS.items() if form.rests_on is None}
    assert unexplained == {ast.Why}  # a `Why` is the explanation itself
    assert all(form.explained for kind, form in FORMS.items() if kind is not ast.Why)


def test_the_hint_of_why_lists_what_each_form_explains_in_the_order_they_registered():
    said = explained_forms()
    phrases = [form.explained for form in FORMS.values() if form.explained]
    assert said.startswith(phrases[0] + ", ") and said.endswith(" and " + phrases[-1])
    assert all(phrase in said for phrase in phrases)
    assert "who is where" in said and "who sees whom" in said


def test_the_forms_off_the_model_say_why():
    """`tom draw --why` draws a question's path of worlds; these are not read from the worlds."""
    off = {kind for kind, form in FORMS.items() if form.off_the_model}
    assert off == {
        *(
            ast.InRoom,
            ast.WhereWas,
            ast.WhereBefore,
            ast.WherePut,
            ast.WhoPut,
            ast.WhoHas,
            ast.WhoSaw,
            ast.Likes,
        )
    }
    assert "story's sentences" in (off_the_model(question("Who put the marble in the box?")) or "")
    assert "story's sentences" in (off_the_model(question("Where did Sally put the marble?")) or "")
    assert "entered and left" in (off_the_model(question("Who is in the room?")) or "")
    assert off_the_model(question("Where is the marble?")) is None


def test_a_question_type_registers_once():
    with pytest.raises(ValueError, match="two answers for Where"):
        answers(ast.Where)(lambda story, q: Answer(q, False, ""))
    with pytest.raises(ValueError, match="two explanations for Where"):
        explains(ast.Where, "anything")(lambda story, q, answer: ())
    with pytest.raises(LookupError, match="no answer for Name questions"):
        ask(tell(STORY).story, ast.Name("x"))  # type: ignore[arg-type]


def test_ask_and_rests_on_look_the_form_up():
    session = tell(STORY)
    asked = question("Where is the marble?")
    answer = ask(session.story, asked)
    assert answer.value == ("basket",)
    assert [grounds.formula for grounds in rests_on(session.story, asked, answer)] == [
        in_atom("marble", "basket")
    ]
    with pytest.raises(TomError, match="only a session keeps"):
        ask(session.story, question("Why does Sally believe the marble is in the basket?"))
    assert rests_on(session.story, question("Why?"), answer) == ()
