"""What `Why?` answers: its English, the decisive events, and the answer it explains."""

from __future__ import annotations

import tomcli
from tomcli.story.questions.why_answer import WhyAnswer

STORY = (
    "Sally and Anne are in the room.",
    "Sally puts the marble in the basket.",
    "Sally leaves.",
    "Anne moves the marble to the box.",
)


def told() -> tomcli.Tom:
    tom = tomcli.Tom()
    for line in STORY:
        tom.tell(line)
    return tom


def test_why_after_a_question_explains_that_answer_with_its_events():
    tom = told()
    answer = tom.ask("Where does Sally think the marble is?")
    why = tom.ask("Why?")
    assert isinstance(why, WhyAnswer) and why.about == answer and why.say == why.text
    assert [event.line for event in why.because] == [2, 4]
    assert [event.seen for event in why.because] == [True, False]


def test_why_of_a_premise_says_whether_it_holds():
    tom = told()
    why = tom.ask("Why does Sally believe the marble is in the basket?")
    assert isinstance(why, WhyAnswer) and why.about is None and why.holds
    false = tom.ask("Why does Sally believe the marble is in the box?")
    assert isinstance(false, WhyAnswer) and not false.holds
