"""The Transformer's own decisions: pronouns are no new agents, and `He`/`She`/`They` opening a
story sentence mark it as referring to the agent the sentence before names."""

from __future__ import annotations

import pytest

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.language.transformer import PERSONAL, referring, unknown_pronoun


def test_a_sentence_opened_by_a_personal_pronoun_is_marked_referring():
    (item,) = parse_line("She leaves.")
    assert isinstance(item, ast.Referring) and isinstance(item.statement, ast.Leave)
    assert item.statement.agent.text in PERSONAL


def test_a_question_about_a_personal_pronoun_is_refused():
    with pytest.raises(TomError, match="is a pronoun"):
        parse_line("Where does She think the ball is?")


def test_other_pronouns_are_refused_where_an_agent_stands():
    with pytest.raises(TomError, match="'It' is a pronoun"):
        parse_line("It leaves.")


def test_a_line_without_a_personal_pronoun_is_left_as_it_is():
    items = parse_line("Sally leaves.")
    assert referring("Sally leaves.", items) is items


def test_an_unknown_pronoun_says_to_write_the_name():
    error = unknown_pronoun(ast.Name("She", (1, 4)), " (Sally or Anne)")
    assert error.message == "'She' is a pronoun, and the story does not say whom it means (Sally or Anne)"
    assert error.hint == "write the agent's name: 'Sally leaves.'"
