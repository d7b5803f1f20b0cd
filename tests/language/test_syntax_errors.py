"""Syntax errors: the column, what was expected there, and a hint for the likely slip."""

from __future__ import annotations

import pytest

from tomcli.errors import TomError
from tomcli.language import vocabulary
from tomcli.language.parser import parse_line


def error_of(text: str) -> TomError:
    with pytest.raises(TomError) as caught:
        parse_line(text)
    return caught.value


def test_unknown_word_points_at_it_and_suggests():
    error = error_of("Sally jumpz into the box.")
    assert error.column == 7 and "jumpz" in error.message
    assert "enters" in error.expected


def test_misspelt_verb_gets_did_you_mean():
    error = error_of("Sally entrs the room.")
    assert error.hint == "did you mean 'enters'?"


def test_truncated_sentence():
    error = error_of("Sally puts the marble in")
    assert "stops too early" in error.message and error.column == len("Sally puts the marble in") + 1
    assert "name" in error.expected


def test_capitalised_object_gets_lowercase_hint():
    error = error_of("Sally puts the marble in Box.")
    assert "lowercase" in error.hint


def test_lowercase_agent_gets_capital_hint():
    error = error_of("where does sally believe the marble is")
    assert "Sally" in error.hint


def test_strange_character():
    error = error_of("Sally puts the marble in the basket @ once")
    assert error.column == len("Sally puts the marble in the basket ") + 1


def test_rendered_error_has_caret_under_column():
    rendered = error_of("Sally jumpz into the box.").at("story.tom", 3, "Sally jumpz into the box.").render()
    lines = rendered.splitlines()
    assert lines[0].startswith("story.tom:3:7: error:")
    assert lines[2].index("^") == lines[1].index("jumpz")


@pytest.mark.parametrize(
    ("text", "suggested"),
    [
        ("Where does A beleive the cube is?", "believe"),
        ("Where does A beleives the cube is?", "believes"),
        ("Where does A thnk the cube is?", "think"),
        ("Sally entrs the room.", "enters"),
    ],
)
def test_did_you_mean_offers_the_form_that_fits_the_position(text, suggested):
    assert error_of(text).hint == f"did you mean '{suggested}'?"


@pytest.mark.parametrize(
    ("text", "agent"),
    [
        ("sally enters.", "Sally"),
        ("sally puts the ball in the box.", "Sally"),
        ("anne secretly watches Sally.", "Anne"),
        ("bob came into the room.", "Bob"),
    ],
)
def test_a_lowercase_agent_opening_a_line_gets_the_capital_hint(text, agent):
    assert error_of(text).hint == f"agent names are capitalised: write '{agent}'"


@pytest.mark.parametrize("text", ["the ball jumps.", "box jumps.", "where sally."])
def test_no_capital_hint_without_a_verb_or_for_a_keyword(text):
    assert "capitalised" not in (error_of(text).hint or "")


def test_a_hint_never_suggests_the_word_refused():
    error = error_of("Maxi thinks the smarties are in the tube.")
    assert "'thinks'?" not in error.hint
    asked = "Does Maxi think that the smarties are in the tube?"
    assert error.hint == f"the nearest sentence this reads: '{asked}'"
    assert "ran away" not in (error_of("Sally puts the marble away.").hint or "")  # nor a phrase around it
    error = error_of("Why not?")
    assert "noticed" not in error.hint and error.hint == "the nearest sentence this reads: 'Why?'"


def test_a_story_sentence_is_offered_no_formal_query_signs():
    error = error_of("Sally puts the marble in the basket~")  # `!` ends a sentence, as `.` does
    assert not {"'&'", "')'", "'->'", "'<->'", "'=>'"} & set(error.expected.split(", "))
    assert error.hint == "the nearest sentence this reads: 'Sally puts the marble in the basket.'"
    assert "')'" in error_of("In(a, b) & In(c").expected  # a formal query is offered its signs
    assert error_of("Where is the marble ~").hint == "the nearest sentence this reads: 'Where is the marble?'"


@pytest.mark.parametrize("text", ["it leaves.", "them enters the room.", "him leaves."])
def test_a_lowercase_pronoun_gets_no_capitalisation_hint(text):
    error = error_of(text)
    assert "capitalised" not in (error.hint or "")


@pytest.mark.parametrize("text", ["\r<", "\r:", " ,;!"])
def test_a_line_of_no_words_is_refused_without_a_rewritten_line(text):
    assert "nearest sentence" not in (error_of(text).hint or "")


@pytest.mark.parametrize(
    ("text", "asked"),
    [
        ("Sally believes the marble is in the box.", "Does Sally believe that the marble is in the box?"),
        ("Anne knows that the marble is in the box.", "Does Anne know that the marble is in the box?"),
    ],
)
def test_a_word_the_grammar_knows_is_no_slip_of_another(text, asked):
    """`believes` told as a story sentence is no misspelt `leaves`: the hint is the question it may mean."""
    assert error_of(text).hint == f"the nearest sentence this reads: '{asked}'"


@pytest.mark.parametrize("word", sorted(w for w in vocabulary.keyword_words() if w.isalpha()))
def test_a_known_word_where_it_cannot_stand_gets_no_did_you_mean(word):
    try:
        parse_line(f"Sally puts the marble {word}.")
    except TomError as error:
        if error.message == f"unexpected word '{word}'":  # (refused at the word, not after it)
            assert not (error.hint or "").startswith("did you mean"), (word, error.hint)


@pytest.mark.parametrize("line", ["Bob saw it.", "Bob sees this.", "Bob witnessed that.", "Bob noticed it"])
def test_a_witness_told_apart_from_its_action_is_pointed_at_the_action_s_sentence(line):
    """`Bob saw it.` alone names no action: the grammar reads a witness only in the action's sentence."""
    error = error_of(line)
    assert error.message == "who else saw an action is said in the action's own sentence"
    assert error.column == 5 and error.expected is None
    assert error.hint is not None and "', and Bob saw it.'" in error.hint


def test_secretly_before_the_verb_is_pointed_at_the_sentence_that_reads():
    error = error_of("Sally secretly moves the marble to the box.")
    assert error.hint == "the nearest sentence this reads: 'Secretly, Sally moves the marble to the box.'"


def test_watching_someone_do_something_is_never_pointed_at_watching_her():
    """`Anne watches Sally.` reads, but means watching her from then on: never offered as the
    nearest sentence to a line that says what Sally did."""
    assert "Anne watches Sally." not in (error_of("Anne watches Sally leave the room.").hint or "")
