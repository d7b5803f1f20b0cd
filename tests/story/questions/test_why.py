"""`Why …?` answered (tomcli/story/questions/why.py): a premise explained or said to be false, `Why?`
alone after an answer, and after an announcement (Section 6.3), said to the one it was said to."""

from __future__ import annotations

import pytest
from hypothesis import example, given, settings

from tests.story.explain.test_view import SALLY_ANNE, SALLY_MISSED, SALLY_SAW, TO_SALLY, TO_SALLY_SHORT
from tests.support import general_stories
from tests.support.examples import examples
from tests.support.storytelling import answer, question, say, tell, told
from tomcli.errors import TomError
from tomcli.logic.formulas import Sees, in_atom
from tomcli.story.explain.explanation import Target
from tomcli.story.questions.registry import ask, rests_on


def test_a_false_premise_is_said_with_what_the_view_does_believe():
    session = told(SALLY_ANNE)
    answer = say(session, "Why does Sally believe the cube is in box 2?")
    assert answer == f"No. Sally believes the cube is in box 1. {SALLY_SAW} {SALLY_MISSED}"
    assert (
        say(session, "Why is the cube in box 1?")
        == "No. The cube is in box 2. Anne moved the cube to box 2 (line 4)."
    )


def test_why_alone_explains_the_answer_before_it():
    session = told(SALLY_ANNE)
    session.feed("Where does Sally believe the cube is?")
    assert say(session, "Why?") == f"{SALLY_SAW} {SALLY_MISSED}"
    session.feed("What does Anne believe is in box 2?")
    assert say(session, "Why?") == "Anne moved the cube to box 2 (line 4)."


def test_why_with_no_answer_before_it_is_refused_and_keeps_the_story():
    session = told(SALLY_ANNE)
    with pytest.raises(TomError, match="no answer before this 'Why"):
        session.feed("Why?")
    assert say(session, "Where is the cube?") == "The cube is in box 2."


def test_why_after_a_reach_explains_the_false_belief_the_robot_spoke_to():
    session = told(SALLY_ANNE + "\nSally enters the room.")
    (announcement,) = session.feed("Sally reaches for box 1")
    assert announcement.kind == "announcement"
    (reply,) = session.feed("Why?")
    assert reply.say == TO_SALLY
    assert reply.because.spoken == TO_SALLY_SHORT
    assert str(reply.answer.formula) == str(Target(("Sally",), in_atom("cube", "box 1")).formula)


def test_an_announcement_is_explained_to_its_listener_from_the_same_records():
    """Second person for the one the robot spoke to; the records, and ordinary questions, unchanged."""
    session = told(SALLY_ANNE + "\nSally enters the room.")
    asked = say(session, "Why does Sally believe the cube is in box 1?")
    session.feed("Does Sally believe the cube is in box 1?")
    (question,) = session.feed("Why?")
    session.feed("Sally reaches for box 1")
    (announced,) = session.feed("Why?")
    assert asked == question.say == f"{SALLY_SAW} {SALLY_MISSED}"
    assert announced.say == TO_SALLY
    assert announced.to_json()["because"] == question.to_json()["because"]
    assert announced.because.because == question.because.because
    assert say(session, "Why does Sally believe the cube is in box 1?") == f"{SALLY_SAW} {SALLY_MISSED}"


def test_why_after_a_pick_up_explains_where_the_speaker_believes_it_is():
    session = told(SALLY_ANNE + "\nSally enters the room.")
    session.feed("Sally: I have come to pick up the cube")
    assert say(session, "Why?") == TO_SALLY


def test_why_after_a_reach_for_two_objects_explains_each():
    session = told(
        """Sally and Anne are in the room.
        Sally puts the cube in box 1.
        Sally puts the ball in box 1.
        Sally leaves the room.
        Anne moves the cube to box 2.
        Anne moves the ball to box 2.
        Sally enters the room."""
    )
    assert len(session.feed("Sally reaches for box 1")) == 2
    (reply,) = session.feed("Why?")
    assert reply.say == (
        "You put the ball in box 1 (line 3). You did not see Anne move the ball to box 2 "
        "(line 6): you had left the room (line 4). You put the cube in box 1 (line 2). "
        "You did not see Anne move the cube to box 2 (line 5): you had left the room (line 4)."
    )
    assert reply.because.spoken == (
        "You did not see Anne move the ball to box 2: you had left the room. "
        "You did not see Anne move the cube to box 2: you had left the room."
    )
    assert reply.answer.value is True and len(reply.because.because) == 4


def test_why_after_a_pick_up_the_speaker_believes_nowhere_explains_what_she_missed():
    session = told(
        "Sally and Anne are in the room.\nSally leaves the room.\n"
        "Anne puts the cube in box 1.\nSally enters the room."
    )
    session.feed("Sally: I have come to pick up the cube")
    (reply,) = session.feed("Why?")
    assert str(reply.answer.formula) == "B_Sally ¬In(cube, box 1)"
    assert reply.say == (
        "At the start, the cube was not in box 1. You did not see Anne put the cube in box 1 (line 3): "
        "you had left the room (line 2)."
    )


# ---------------------------------------------------------------- after a "not sure" answer

BYSTANDER = """John, Mary and Ivan are in the room.
The van is in the box.
Ivan moves the van to the church.
Ivan tells Mary that the van is in the school."""


def test_why_after_not_sure_names_each_place_thought_possible_and_why():
    session = told(BYSTANDER)
    assert say(session, "Where does John think Mary thinks the van is?").startswith("John is not sure")
    said = say(session, "Why?")
    for place in ("box", "church", "school"):
        assert (
            f"John thinks it possible that Mary thinks it possible that the van is in the {place}: " in said
        )
    assert "John saw Ivan tell Mary something (line 4) but did not hear what" in said
    assert "John and Mary both saw Ivan move the van to the church (line 3)" in said


def test_why_after_not_sure_does_not_end_the_story():
    session = told(BYSTANDER)
    session.feed("Where does John think that Mary will look for the van?")
    session.feed("Why?")
    assert say(session, "Where is the van?") == "The van is in the church."


def test_why_after_no_container_names_each_place_ruled_out():
    session = told(f"{BYSTANDER}\nIvan picks up the van.")
    assert (
        say(session, "Where does Ivan think the van is?") == "Ivan believes the van is not in any container."
    )
    assert say(session, "Why?") == (
        "Ivan believes the van is not in the box: Ivan picked up the van (line 5). "
        "Ivan believes the van is not in the church: Ivan picked up the van (line 5)."
    )


@settings(max_examples=examples(0.4))
@given(general_stories.plans)
def test_why_after_no_place_found_rests_on_the_places_not_ruled_out(drawn):
    """Faithful: the places said possible are exactly those the chain does not rule out (B ¬In fails
    there), each explained from the engine's records as not ruled out."""
    trust, steps = drawn
    session = told("\n".join(general_stories.story_lines(trust, steps)))
    story = session.story
    for chain in (c for c in general_stories.CHAINS if c and set(c) <= set(story.world.agents)):
        for obj in general_stories.OBJECTS:
            asked = question(f"Where does {' think '.join(chain)} think the {obj} is?")
            answer = ask(story, asked)
            if answer.value:
                continue
            (grounds,) = rests_on(story, asked, answer)
            explanation = grounds.explained(story, lambda index: (index + 1, ""), None)
            possible = {
                c
                for c in story.world.containers
                if not story.holds(Target(chain, in_atom(obj, c), True).formula)
            }
            said = {
                c
                for c in story.world.containers
                if f"it possible that the {obj} is in the {c}:" in explanation.say
            }
            assert said == possible, explanation.say
            assert explanation.available and explanation.holds is True


ON_THE_SHELF = """Sally and Anne are in the room.
The book is on the shelf.
Anne puts the pen under the desk.
Sally leaves the room.
Anne moves the book to the table.
"""


@pytest.mark.parametrize("engine", [None, "general"])
def test_an_explanation_says_each_place_with_the_storys_own_preposition(engine):
    """`on the shelf`, `under the desk` as the story said them, on either engine; `in` otherwise."""
    session = tell(ON_THE_SHELF, engine)
    assert say(session, "Why does Sally believe the book is on the shelf?") == (
        "At the start, the book was on the shelf (line 2). Sally did not see Anne move the book to "
        "the table (line 5): Sally had left the room (line 4)."
    )
    session.feed("Where is the pen?")
    assert say(session, "Why?") == "Anne put the pen under the desk (line 3)."
    assert (
        say(session, "Where was the book at the beginning?") == "At the beginning, the book was on the shelf."
    )
    assert say(session, "Why?") == "The book was on the shelf (line 2)."
    session.feed("Does Sally know that the book is on the shelf?")
    assert say(session, "Why?").endswith(
        "The book is not on the shelf: Anne moved the book to the table (line 5)."
    )


def test_a_telling_is_explained_with_the_storys_own_preposition():
    session = tell(ON_THE_SHELF + "Sally enters the room.\nAnne tells Sally that the pen is on the shelf.")
    assert say(session, "Why does Sally believe the pen is on the shelf?") == (
        "Sally believed Anne: Anne told Sally that the pen is on the shelf (line 7)."
    )


TAKEN = """Sally, Anne and Bob are in the room.
Sally puts the marble in the basket.
Bob leaves the room.
Anne takes the marble out of the basket.
"""


def test_why_after_who_has_names_the_last_sentence_that_says_who_has_it():
    session = tell(TAKEN)
    session.feed("Who has the marble?")
    assert say(session, "Why?") == "Anne took the marble out of the basket (line 4)."
    session.feed("Anne puts the marble in the box.", 5)
    assert say(session, "Who has the marble?") == "Nobody has the marble."
    assert say(session, "Why?") == "Anne put the marble in the box (line 5)."
    owned = tell("Sally is in the room.\nSally has a marble.")
    owned.feed("Who has the marble?")
    (reply,) = owned.feed("Why?")
    assert reply.say == "Sally has a marble (line 2)."
    assert [(b.line, b.sentence) for b in reply.because.because] == [(2, "Sally has a marble")]


def test_why_after_who_saw_says_why_each_other_agent_saw_the_actor_or_not():
    session = tell(TAKEN)
    session.feed("Who saw Anne take the marble out of the basket?")
    assert say(session, "Why?") == (
        "Anne took the marble out of the basket (line 4). Sally saw it: Sally was in the room from the "
        "start (line 1). Anne was in the room from the start (line 1). "
        "Bob did not: Bob left the room (line 3)."
    )
    session.feed("Who saw Sally put the marble in the basket?")
    assert say(session, "Why?").startswith("Sally put the marble in the basket (line 2). Anne saw it: ")
    # Only the sentence that changed the sight is named: Bob's leaving keeps Sally seeing Anne.
    looked = tell(TAKEN.replace("Bob leaves", "Sally looks away.\nBob leaves"))
    looked.feed("Who saw Anne take the marble out of the basket?")
    assert "Sally saw it: Bob left the room (line 4)." in say(looked, "Why?")  # Section 5.1: all in Φ see


def test_why_after_who_saw_names_the_witnesses_a_sentence_names():
    session = tell(
        "Sally, Anne and Bob are in the room.\nAnne puts the key in the basket but Bob did not notice."
    )
    assert (
        say(session, "Who saw Anne put the key in the basket?")
        == "Anne and Sally saw Anne put the key in the basket."
    )
    assert say(session, "Why?") == (
        "Anne put the key in the basket (line 2). Bob did not, as line 2 says. Sally saw it: "
        "Sally was in the room from the start (line 1). Anne was in the room from the start (line 1)."
    )


MOVED = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne moves the marble to the box.
"""
SALLY_MISSED_MARBLE = (
    "Sally did not see Anne move the marble to the box (line 4): Sally had left the room (line 3)."
)


@pytest.mark.parametrize(
    ("question", "yes", "heading", "then"),
    [
        (
            "Does Anne know where Sally thinks the marble is?",
            True,
            "Anne believes that Sally believes",
            "Sally believes the marble is in the basket: Sally put",
        ),
        (
            "Does Anne know that Sally thinks the marble is in the basket?",
            True,
            "Anne believes that Sally believes",
            "Sally believes the marble is in the basket: Sally put",
        ),
        (
            "Does Sally know where Anne thinks the marble is?",
            False,
            "Sally believes that Anne believes",
            "Anne believes the marble is in the box: Anne moved",
        ),
        (
            "Does Sally know that Anne thinks the marble is in the basket?",
            False,
            "Sally believes that Anne believes",
            "Anne does not believe the marble is in the basket: Anne moved",
        ),
    ],
)
def test_why_after_knowing_anothers_belief_sets_the_belief_of_it_against_the_belief(
    question, yes, heading, then
):
    session = told(MOVED)
    assert answer(session, question) is yes
    (reply,) = session.feed("Why?")
    assert reply.say.startswith(f"{heading} the marble is in the basket: ")
    assert SALLY_MISSED_MARBLE in reply.say and then in reply.say
    assert reply.because.holds is yes


@settings(max_examples=examples(0.4))
@given(general_stories.plans)
@example(drawn=(0, [(2, 0, 0, 0), (7, 0, 1, 0), (3, 0, 0, 0), (0, 8, 0, 0)]))  # watching, then coming in
def test_why_after_who_saw_heads_each_agent_as_the_answer_has_them(drawn):
    """Faithful on random stories (watching, telling, agents named mid-story): each other agent the
    answer names is said to have seen it, each one it leaves out not to, and the sentence named as
    why changed whether they saw the actor, or took one who did not see out of the room."""
    trust, steps = drawn
    lines = general_stories.story_lines(trust, steps)
    moves = [line for line in lines if " moves the " in line]
    if not moves:
        return
    session = told("\n".join(lines))
    story = session.story
    actor, done = moves[-1].removesuffix(".").split(" moves ", 1)
    (reply,) = session.feed(f"Who saw {actor} move {done}?")
    (why,) = session.feed("Why?")
    others = [agent for agent in story.world.agents if agent != actor and f"{agent} did not:" in why.say]
    seeing = [agent for agent in story.world.agents if agent != actor and f"{agent} saw it:" in why.say]
    assert set(seeing) == set(reply.answer.value) - {actor}
    assert not set(others) & set(seeing)
    for because in why.because.because[1:]:  # the action first, then each sentence that decided a sight
        if "from the start" in because.reason:
            continue
        index = because.line - 1  # `told` numbers the lines from 1, one sentence a line
        before, after = story.before(index), story.before(index + 1)
        sight_changed = any(
            before.holds(Sees(a, actor)) != after.holds(Sees(a, actor)) for a in [*seeing, *others]
        )
        # An agent who left before the actor arrived saw nothing either way: its leaving is still why.
        moved_away = any(because.sentence in (f"{a} leaves the room", f"{a} enters the room") for a in others)
        assert sight_changed or moved_away, because
