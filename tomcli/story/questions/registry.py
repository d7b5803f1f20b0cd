"""The table of question forms: each form's answer, what the answer rests on, whether it is drawn.

A question form registers against its AST node type, as a sentence kind registers its handler
(`tomcli.story.handlers`):

    @answers(ast.WhatIn)
    def what_in(story: Story, q: ast.WhatIn) -> Answer: ...

    @explains(ast.WhatIn, "what is in a container")
    def what_in_rests_on(story: Story, q: ast.WhatIn, answer: Answer) -> tuple[Grounds, ...]: ...

`ask` and `rests_on` look a question's type up here; `tom draw --why` asks `off_the_model`
whether a form's answer is read from the drawn model, and a `Why?` with nothing before it to
explain lists `explained_forms`.  The forms register in `tomcli.story.questions.forms`, which
the package imports.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

from tomcli.language import ast
from tomcli.story import english
from tomcli.story.explain.explanation import Grounds
from tomcli.story.questions.answer import Answer
from tomcli.story.story import Story

Q = TypeVar("Q")
Answering = Callable[[Story, Q], Answer]  # the answer of questions of type Q
Explaining = Callable[[Story, Q, Answer], tuple[Grounds, ...]]  # what such an answer rests on


@dataclass
class QuestionForm:
    """One form of question: its answer, what its answer rests on (None: it cannot be explained),
    that in words (for the hint of a `Why?`), and why it has no path of worlds to draw, if so."""

    answer: Callable[[Story, Any], Answer]
    off_the_model: str | None = None
    rests_on: Callable[[Story, Any, Answer], tuple[Grounds, ...]] | None = None
    explained: str | None = None


FORMS: dict[type, QuestionForm] = {}


def answers(kind: type[Q], *, off_the_model: str | None = None) -> Callable[[Answering[Q]], Answering[Q]]:
    """Register the decorated function as the answer of questions of this type; `off_the_model`
    says why the answer is not read from the worlds of the model (so `tom draw --why` cannot draw it)."""

    def register(answer: Answering[Q]) -> Answering[Q]:
        if kind in FORMS:
            raise ValueError(f"two answers for {kind.__name__}")
        FORMS[kind] = QuestionForm(answer, off_the_model)
        return answer

    return register


def explains(kind: type[Q], explained: str) -> Callable[[Explaining[Q]], Explaining[Q]]:
    """Register the decorated function as what an answer to questions of this type rests on;
    `explained` says that in words, after "'Why?' explains an answer to"."""

    def register(rests_on: Explaining[Q]) -> Explaining[Q]:
        form = FORMS[kind]  # a form registers its answer first
        if form.rests_on is not None:
            raise ValueError(f"two explanations for {kind.__name__}")
        form.rests_on, form.explained = rests_on, explained
        return rests_on

    return register


def _form(question: ast.Question) -> QuestionForm:
    try:
        return FORMS[type(question)]
    except KeyError:
        raise LookupError(f"no answer for {type(question).__name__} questions") from None


def ask(story: Story, question: ast.Question) -> Answer:
    """Answer a question about the story as it stands; an unknown name raises `TomError`."""
    return _form(question).answer(story, question)


def rests_on(story: Story, question: ast.Question, answer: Answer) -> tuple[Grounds, ...]:
    """What the answer to `question` rests on (none: it cannot be explained yet)."""
    explaining = _form(question).rests_on
    return () if explaining is None else explaining(story, question, answer)


def off_the_model(question: ast.Question) -> str | None:
    """Why the question's answer is not read from the worlds of the model, if it is not."""
    form = FORMS.get(type(question))
    return None if form is None else form.off_the_model


def explained_forms() -> str:
    """The answers `Why?` explains, in words, in the order the forms registered."""
    return english.listing(form.explained for form in FORMS.values() if form.explained)
