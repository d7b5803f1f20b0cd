"""Hiding: a put that only the one who hides sees (Definition 3 with the observers {actor})."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS, answer, one, say, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.actions import Witnessed
from tomcli.logic.formulas import in_atom

HIDDEN = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally hides the marble in the box.
"""


@pytest.mark.parametrize("engine", ["view", "explicit", "contracting", "general"])
def test_after_a_hiding_only_the_one_who_hid_it_knows_where_it_is(engine):
    session = tell(HIDDEN, engine)
    assert answer(session, "Where is the marble?") == ("box",)
    assert answer(session, "Where does Anne think the marble is?") == ("basket",)
    assert answer(session, "Where does Sally think the marble is?") == ("box",)
    assert answer(session, "Where does Sally think Anne thinks the marble is?") == ("basket",)
    assert answer(session, "Where does Anne think Sally thinks the marble is?") == ("basket",)
    assert answer(session, "Does Sally know where the marble is?") is True
    assert answer(session, "Does Anne know where the marble is?") is False


def test_a_hiding_is_the_move_there_observed_by_its_agent_alone():
    session = tell(HIDDEN)
    (hiding,) = session.story.history[-1].actions
    assert isinstance(hiding, Witnessed) and hiding.observers == {"Sally"}
    assert {(str(a.atom), a.positive) for a in hiding.assignments} == {
        (str(in_atom("marble", "box")), True),
        (str(in_atom("marble", "basket")), False),
    }
    assert session.story.engine_name == "view"  # the fast engine supports it


def test_hides_hid_and_hide_read_as_a_hiding_and_the_other_puts_as_a_put():
    for verb in ("hides", "hid", "hide"):
        assert isinstance(one(f"Sally {verb} the marble in the box."), ast.Hide)
    for verb in ("puts", "placed", "drops", "drop", "stored", "store"):
        assert isinstance(one(f"Sally {verb} the marble in the box."), ast.Put)
    together = one("Sally hides the marble in the box and leaves.")
    assert isinstance(together, ast.Together) and isinstance(together.statements[0], ast.Hide)


def test_absent_agents_and_watchers_through_a_window_do_not_see_a_hiding_either():
    session = tell(
        "Sally, Anne and Bob are in the room.\nBob leaves.\nBob secretly watches Sally.\n"
        "Sally puts the marble in the basket.\nSally hides the marble in the box.\nAnne leaves.\n"
    )
    assert session.story.engine_name == "general"
    assert answer(session, "Where does Bob think the marble is?") == ("basket",)
    assert answer(session, "Where does Anne think the marble is?") == ("basket",)
    assert answer(session, "Where is the marble?") == ("box",)


def test_why_says_who_did_not_see_the_hiding():
    session = tell(HIDDEN)
    assert answer(session, "Where does Anne think the marble is?") == ("basket",)
    assert say(session, "Why?").startswith(
        "Anne saw Sally put the marble in the basket (line 2). "
        "Anne did not see Sally hide the marble in the box (line 3)"
    )
    answer(session, "Where is the marble?")
    assert say(session, "Why?") == "Sally hid the marble in the box (line 3)."


def test_hiding_what_no_container_held_is_a_put_no_one_else_saw():
    session = tell("Sally and Anne are in the room.\nSally hides the marble in the box.\n")
    assert answer(session, "Where is the marble?") == ("box",)
    assert answer(session, "Where does Anne think the marble is?") == ()
    assert answer(session, "Where does Sally think Anne thinks the marble is?") == ()


@pytest.mark.parametrize(
    ("story", "refusal"),
    [
        ("Sally is in the room.\nAnne hides the marble in the box.", "Anne is not in the room"),
        ("Sally is in the room.\nSally hides the box in the box.", "cannot go inside itself"),
        (
            "Jack entered the pantry.\nJack put the apple in the crate.\nJack exited the pantry.\n"
            "Jack entered the hall.\nJack hid the apple in the drawer.",
            "the crate is in the pantry",
        ),
        (
            "Jack entered the pantry.\nJack put the apple in the crate.\nJack exited the pantry.\n"
            "Jack entered the hall.\nJack put the pear in the drawer.\nJack hid the pear in the crate.",
            "the crate is in the pantry",
        ),
    ],
)
def test_a_hiding_is_checked_as_a_put_is(story, refusal):
    *before, last = story.splitlines()
    session = tell("\n".join(before))
    with pytest.raises(TomError, match=refusal):
        session.feed(last)


def test_a_hiding_takes_no_witnesses_and_is_not_an_and_after_taking():
    with pytest.raises(TomError, match="no one but the one who hides it"):
        one("Sally hides the marble in the box and Anne witnessed it.")
    with pytest.raises(TomError, match="a hiding is a sentence of its own"):
        one("Anne takes the marble out of the basket and hides it in the box.")


def test_the_hiding_scenario_holds_and_the_engines_agree_on_it():
    """The explicit engine keeps no records to explain from: it agrees on the answers."""
    lines = (SCENARIOS / "hiding.tom").read_text().splitlines()
    replies = {}
    for engine in ("view", "explicit", "general"):
        session = tell("", engine)
        replies[engine] = [
            reply for number, line in enumerate(lines, 1) for reply in session.feed(line, number)
        ]
    for engine in ("view", "general"):
        checked = [reply for reply in replies[engine] if reply.expected is not None]
        assert len(checked) >= 10 and all(reply.passed for reply in checked), engine
    values = {engine: [reply.answer.value for reply in said] for engine, said in replies.items()}
    assert values["view"] == values["explicit"] == values["general"]
