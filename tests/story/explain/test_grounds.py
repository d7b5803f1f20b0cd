"""`Why?` after each form of question the README lists (tomcli/story/explain/grounds.py)."""

from __future__ import annotations

import pytest
from hypothesis import given

from tests.support.random_stories import stories
from tests.support.storytelling import say, told
from tomcli.errors import TomError
from tomcli.logic.formulas import Sees

SALLY_ANNE = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne moves the marble to the box."""
SALLY_BELIEVES = (
    "Sally put the marble in the basket (line 2). "
    "Sally did not see Anne move the marble to the box (line 4): Sally had left the room (line 3)."
)
IN_THE_BOX = "The marble is in the box: Anne moved the marble to the box (line 4)."
ANNE_SAW = "Anne moved the marble to the box (line 4)."


@pytest.mark.parametrize(
    ("question", "expected"),
    [
        ("Where was the marble at the beginning?", "Sally put the marble in the basket (line 2)."),
        (
            "Who believes the marble is in the basket?",
            f"Sally believes it: {SALLY_BELIEVES} Anne does not: {ANNE_SAW}",
        ),
        (
            "Who thinks that Sally believes the marble is in the basket?",
            f"Sally believes it: {SALLY_BELIEVES} Anne believes it: Anne and Sally both saw Sally put the "
            "marble in the basket (line 2). Sally did not see Anne move the marble to the box (line 4): "
            "Sally had left the room (line 3).",
        ),
        ("Is Sally in the room?", "Sally left the room (line 3)."),
        ("Where is Sally?", "Sally left the room (line 3)."),
        (
            "Who is in the room?",
            "Sally left the room (line 3). Anne was in the room from the start (line 1).",
        ),
        (
            "Does Sally know where the marble is?",
            f"Sally believes the marble is in the basket: {SALLY_BELIEVES} {IN_THE_BOX}",
        ),
        (
            "Does Anne know where the marble is?",
            f"Anne believes the marble is in the box: {ANNE_SAW} {IN_THE_BOX}",
        ),
        (
            "Does Sally know that the marble is in the box?",
            "Sally does not believe the marble is in the box: at the start, the marble was not in the box. "
            "Sally did not see Anne move the marble to the box (line 4): Sally had left the room (line 3). "
            f"{IN_THE_BOX}",
        ),
        (
            "Does Anne believe Sally knows the marble is in the box?",
            "Anne does not believe that Sally believes the marble is in the box: at the start, the marble "
            "was not in the box. Sally did not see Anne move the marble to the box (line 4): Sally had left "
            f"the room (line 3). Anne believes the marble is in the box: {ANNE_SAW}",
        ),
        ("What does Sally believe is in the basket?", SALLY_BELIEVES),
    ],
)
def test_why_after_each_question_form_explains_its_answer(question, expected):
    session = told(SALLY_ANNE)
    session.feed(question)
    assert say(session, "Why?") == expected


def test_the_first_place_is_explained_by_the_sentence_that_made_it_not_the_last_move():
    session = told(f"{SALLY_ANNE}\nAnne moves the marble to the basket.")
    session.feed("Where was the marble at the beginning?")
    assert say(session, "Why?") == "Sally put the marble in the basket (line 2)."


def test_presence_is_explained_by_the_last_coming_or_going_in_named_rooms():
    session = told("Sally is in the kitchen.\nSally entered the hall.\nAnne entered the hall.")
    session.feed("Who is in the hall?")
    assert say(session, "Why?") == "Sally entered the hall (line 2). Anne entered the hall (line 3)."


def test_who_believes_on_the_general_engine_reads_each_belief_from_its_records():
    session = told(f"{SALLY_ANNE}\nSally enters the room.\nAnne tells Sally that the marble is in the box.")
    session.feed("Who believes the marble is in the box?")
    assert say(session, "Why?") == (
        "Sally believes it: Sally believed Anne: Anne told Sally that the marble is in the box (line 6). "
        "Anne believes it: Anne moved the marble to the box (line 4). "
        "Anne told Sally that the marble is in the box (line 6)."
    )


def test_explain_option_gives_the_because_records_of_the_new_forms():
    session = told(SALLY_ANNE, explain=True)
    (reply,) = session.feed("Is Sally in the room?")
    assert reply.say == "No. Sally left the room (line 3)."
    assert reply.to_json()["because"] == [
        {"line": 3, "sentence": "Sally leaves the room", "seen": True, "reason": "Sally left the room"}
    ]
    (reply,) = session.feed("Where was the marble at the beginning?")
    assert reply.to_json()["because"] == [
        {
            "line": 2,
            "sentence": "Sally puts the marble in the basket",
            "seen": True,
            "reason": "it placed it first",
        }
    ]


BACK_AND_AWAY = SALLY_ANNE + "\nSally enters the room.\nSally looks away."
WATCHING = SALLY_ANNE + "\nSally watches Anne through the window.\nSally enters the room."


@pytest.mark.parametrize(
    ("story", "question", "expected"),
    [
        (SALLY_ANNE, "Does Sally see Anne?", "Sally left the room (line 3)."),
        (SALLY_ANNE, "Does Anne see Sally?", "Sally left the room (line 3)."),
        (
            "Sally and Anne are in the room.",
            "Does Sally see Anne?",
            "Sally was in the room from the start (line 1). Anne was in the room from the start (line 1).",
        ),
        (BACK_AND_AWAY, "Does Sally see Anne?", "Sally looked away (line 6)."),
        (BACK_AND_AWAY, "Does Anne see Sally?", "Sally entered the room (line 5)."),
        # Coming in changed nothing: Sally saw Anne from the window already.
        (WATCHING, "Does Sally see Anne?", "Sally started watching Anne (line 5)."),
        (
            SALLY_ANNE + "\nSally watches Anne through the window.\nSally stops watching.",
            "Does Sally see Anne?",
            "Sally stopped watching (line 6).",
        ),
        (
            SALLY_ANNE + "\nSally secretly watches Anne.",
            "Does Sally see Anne?",
            "Sally secretly started watching Anne (line 5).",
        ),
    ],
)
def test_who_sees_whom_is_explained_by_the_last_action_that_assigned_it(story, question, expected):
    """Definition 3's postconditions: the last action with `±A ◁ B` (a presence change of Section 5.1
    assigns it for the agents in Φ, a look away for the one looking), or the opening sentence."""
    session = told(story)
    session.feed(question)
    assert say(session, "Why?") == expected


def test_a_form_that_cannot_be_explained_says_which_can():
    session = told(SALLY_ANNE)
    session.feed("Does Anne believe that Sally sees Anne?")
    with pytest.raises(TomError, match="no answer before this 'Why") as raised:
        session.feed("Why?")
    assert "who is where" in (raised.value.hint or "") and "who sees whom" in (raised.value.hint or "")
    assert say(session, "Where is the marble?") == "The marble is in the box."


def test_the_shell_and_tom_run_explain_the_new_forms(tmp_path):
    from typer.testing import CliRunner

    from tests.support.shell import new_shell
    from tomcli.interfaces.cli import app
    from tomcli.interfaces.shell.commands import run_command

    shell = new_shell()
    for line in SALLY_ANNE.splitlines():
        shell.tell(line)
    shell.tell("Who is in the room?")
    run_command(shell, ":why")
    assert "Sally left the room (line 3). Anne was in the room from the start (line 1)." in (
        shell.console.export_text()
    )
    story = tmp_path / "first.tom"
    story.write_text(SALLY_ANNE + "\nWhere was the marble at the beginning?\nWhy?\n")
    result = CliRunner().invoke(app, ["run", str(story)])
    assert result.exit_code == 0 and "  Sally put the marble in the basket (line 2)." in result.output


@given(stories)
def test_who_sees_whom_is_explained_faithfully_on_random_stories(plan):
    """Told only up to the line an explanation names, the story gives the same answer (no later action
    changed `A ◁ B`); where it names none, s0 already had it."""
    lines = plan.lines()
    session = told("\n".join(lines))
    named = list(session.story.world.agents)
    for observer, observed in ((a, b) for a in named for b in named if a != b):
        question = f"Does {observer} see {observed}?"
        (reply,) = session.feed(question)
        (why,) = session.feed("Why?")
        if why.because is None or not why.because.because:
            assert (Sees(observer, observed) in session.story.initial_facts()) == reply.answer.value
            continue
        last = max(cited.line for cited in why.because.because)
        shorter = told("\n".join(lines[:last]))
        (again,) = shorter.feed(question)
        assert again.answer.value == reply.answer.value, why.say
