"""The Python API: `import tomcli`, tell, ask, query, undo, the state, errors."""

from __future__ import annotations

import doctest
import subprocess
import sys

import pytest

import tomcli
import tomcli.api
from tests.support.storytelling import SCENARIOS
from tomcli.logic.formulas import Atom, Believes, Var

SALLY_ANNE = (
    "Sally and Anne are in the room.\n"
    "Sally puts the marble in the basket.\n"
    "Sally leaves.\n"
    "Anne moves the marble to the box."
)


def test_the_module_docstring_runs():
    assert doctest.testmod(tomcli.api).failed == 0


def test_answers_are_objects_with_value_english_and_formula():
    tom = tomcli.Tom()
    assert tom.tell(SALLY_ANNE) == []
    answer = tom.ask("Where does Anne think that Sally believes the marble is?")
    assert isinstance(answer, tomcli.Answer)
    assert answer.value == ("basket",)
    assert answer.say == "Anne believes that Sally believes the marble is in the basket."
    assert answer.formula == Believes("Anne", Believes("Sally", Atom("In", ("marble", Var("x")))))


def test_formal_queries_and_formulas():
    tom = tomcli.Tom()
    tom.tell(SALLY_ANNE)
    assert tom.ask("B_Sally In(marble, x)").value == ("basket",)
    assert tom.ask("In(marble, box) & ~B_Sally In(marble, box)").value is True
    assert tom.holds(Believes("Sally", Atom("In", ("marble", "basket"))))


def test_questions_told_with_the_story_are_answered():
    answers = tomcli.Tom().tell(
        SALLY_ANNE + "\nWhere is the marble?\nDoes Sally believe the marble is in the box?"
    )
    assert [a.value for a in answers] == [("box",), False]


def test_a_refused_tell_keeps_nothing_of_its_text_and_says_where():
    tom = tomcli.Tom()
    tom.tell("Sally and Anne are in the room.")
    with pytest.raises(tomcli.TomError) as refused:
        tom.tell("Sally puts the marble in the basket.\nBob moves the marble to the box.")
    assert (refused.value.line, refused.value.column) == (3, 1)
    assert "Bob is not in the room" in refused.value.message
    assert tom.lines == ("Sally and Anne are in the room.",)
    assert tom.objects == ()


def test_ask_takes_one_question():
    tom = tomcli.Tom()
    with pytest.raises(tomcli.TomError, match="ask takes one question"):
        tom.ask("Sally enters.")


def test_undo_takes_back_the_last_line():
    tom = tomcli.Tom()
    tom.tell(SALLY_ANNE)
    assert tom.undo() == "Anne moves the marble to the box."
    assert tom.ask("Where is the marble?").value == ("basket",)
    assert tom.agents == ("Sally", "Anne")


def test_the_state_is_the_papers_s4():
    tom = tomcli.load(str(SCENARIOS / "sally_anne.tom"))
    state = tom.state()
    assert len(state.model.worlds) == 2 and state.actual == 0
    assert tom.containers == ("box 1", "box 2")


def test_settings_reach_the_story():
    tom = tomcli.Tom(open_containers=True)
    tom.tell("Liam entered the den.\nThe apple is in the box.\nThe box is in the den.\nLiam exited the den.")
    tom.tell("Mia entered the den.\nMia moved the apple to the crate.\nLiam entered the den.")
    assert tom.ask("Where does Liam think the apple is?").value == ("crate",)


def test_importing_tomcli_costs_nothing_until_used():
    code = "import sys, tomcli; print('tomcli.api' in sys.modules, 'lark' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


def test_tell_takes_windows_line_ends_without_keeping_the_cr():
    tom = tomcli.Tom()
    tom.tell("Sally enters.\r\nThe marble is in the box.\r")
    assert tom._session.accepted == [(1, "Sally enters."), (2, "The marble is in the box.")]
