"""The story's events as actions: entering and leaving, putting, taking and moving, facts before
and after the first event, and looking into a container."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tests.support.storytelling import answer, say, tell
from tomcli.errors import TomError
from tomcli.story.sentences.events import put_action, put_assignments, removal_assignments

SALLY_ANNE = "Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves.\n"


def test_a_put_makes_the_object_in_that_container_and_nowhere_else():
    assert put_action("Sally", "marble", "basket").actor == "Sally"
    assert len(removal_assignments("marble", frozenset({"basket", "box"}))) == 2
    assert put_assignments("marble", "basket") != put_assignments("marble", "box")
    session = tell("Sally is in the room.\nThe ball is in the box.\nSally puts the marble in the basket.")
    assert answer(session, "Is the marble in the basket?") is True
    assert answer(session, "Is the marble in the box?") is False


def test_who_left_misses_a_move_and_who_stayed_sees_it():
    session = tell(SALLY_ANNE + "Anne moves the marble to the box.")
    assert answer(session, "Where does Sally believe the marble is?") == ("basket",)
    assert answer(session, "Where does Anne believe the marble is?") == ("box",)
    assert answer(session, "Where is the marble?") == ("box",)


def test_taking_an_object_leaves_it_in_no_container():
    session = tell("Sally is in the room.\nSally puts the marble in the basket.\nSally takes the marble.")
    assert answer(session, "Where is the marble?") == ()


def test_a_fact_before_the_first_event_is_the_initial_state_everyone_present_sees():
    session = tell("Sally and Anne are in the room.\nThe marble is in the box.\nSally leaves.")
    assert answer(session, "Where does Sally believe the marble is?") == ("box",)


def test_looking_in_a_container_shows_what_is_in_it():
    session = tell(SALLY_ANNE + "Anne moves the marble to the box.\nSally enters.\nSally looked in the box.")
    assert answer(session, "Where does Sally believe the marble is?") == ("box",)


def test_an_agent_out_of_the_room_cannot_move_and_the_story_stays():
    session = tell(SALLY_ANNE)
    with pytest.raises(TomError, match="Sally is not in the room, so cannot move anything"):
        session.feed("Sally moves the marble to the box.")
    assert answer(session, "Where is the marble?") == ("basket",)


@pytest.mark.parametrize("verb", ["went to", "headed to", "goes to", "ran to"])
def test_going_to_a_named_room_is_entering_it(verb):
    """Where the story names its rooms, `went to the garage` is `entered the garage`."""
    story = (
        "Ella entered the hall.\nThe apple is in the box.\nThe box is in the hall.\nElla exited the hall.\n"
    )
    went, entered = tell(story + f"Ella {verb} the garage.\n"), tell(story + "Ella entered the garage.\n")
    for question in ("Where is Ella?", "Is Ella in the hall?", "Where does Ella think the apple is?"):
        assert answer(went, question) == answer(entered, question)


BACK = ["Sally comes back.", "Sally returns.", "Sally enters again.", "Sally came back in."]
KITCHEN = (
    "Sally and Anne are in the kitchen.\nThe basket is in the kitchen.\nThe box is in the kitchen.\n"
    "Sally puts the marble in the basket.\nSally goes outside.\nAnne moves the marble to the box.\n"
)


@pytest.mark.parametrize("back", BACK)
def test_coming_back_with_named_rooms_is_entering_the_room_last_left(back):
    """A story that names its rooms need not name the one she comes back to: it is the one she left."""
    session = tell(KITCHEN + back)
    assert answer(session, "Is Sally in the kitchen?") is True
    assert answer(session, "Where will Sally look for the marble?") == ("basket",)
    assert answer(session, "Who is in the kitchen?") == ("Sally", "Anne")


def test_coming_back_is_to_the_room_left_not_the_room_last_entered():
    """Through the hall and back: `returns` is to the kitchen, and the hall is left on the way."""
    session = tell(KITCHEN + "Sally enters the hall.\nAnne enters the hall.\nSally returns.")
    assert answer(session, "Is Sally in the kitchen?") is True
    assert answer(session, "Is Sally in the hall?") is False


def test_coming_back_says_so_in_the_explanation():
    session = tell(KITCHEN + "Sally comes back.\nAnne moves the marble to the basket.")
    assert answer(session, "Who saw Anne move the marble to the basket?") == ("Anne", "Sally")
    assert say(session, "Why?").endswith("Sally saw it: Sally came back (line 7).")


def test_coming_back_to_no_room_left_is_refused_and_the_story_stays():
    """Sally was never in a room of this story: there is no room she can come back to."""
    session = tell("Anne is in the kitchen.\nThe box is in the kitchen.\nAnne puts the marble in the box.")
    with pytest.raises(TomError, match="this story names its rooms: say which one"):
        session.feed("Sally comes back.")
    assert answer(session, "Who is in the kitchen?") == ("Anne",)


def test_going_to_a_place_from_the_one_room_is_leaving_it():
    """In the paper's one room, `the playground` is elsewhere: Maxi leaves, and misses the move."""
    session = tell(
        "Maxi and Mum are in the room.\nMaxi puts the chocolate in the blue cupboard.\n"
        "Maxi goes to the playground.\nMum moves the chocolate to the green cupboard.\n"
    )
    assert answer(session, "Is Maxi in the room?") is False
    assert answer(session, "Where does Maxi think the chocolate is?") == ("blue cupboard",)
    assert say(session, "Why?").endswith("Maxi had gone to the playground (line 3).")


OBJECTS = ("marble", "ball", "red cube", "pencils", "sweets")


@settings(max_examples=examples(0.3))
@given(
    st.lists(st.sampled_from(OBJECTS), min_size=2, max_size=4, unique=True),
    st.sampled_from(["basket", "box", "blue cupboard"]),
    st.booleans(),
)
def test_several_objects_in_one_sentence_tell_as_one_sentence_each(objects, container, as_fact):
    """`puts the marble and the ball in the box`, `The marble and the ball are in the box.` and
    `The marble is in the box and the ball is in the box.` are the sentences one by one."""
    listed = ", ".join(f"the {o}" for o in objects[:-1]) + f" and the {objects[-1]}"
    if as_fact:
        together = f"{listed.capitalize()} are in the {container}."
        each = " ".join(f"The {o} is in the {container}." for o in objects)
        joined = " and ".join(f"the {o} is in the {container}" for o in objects).capitalize() + "."
    else:
        together = f"Sally puts {listed} in the {container}."
        each = " ".join(f"Sally puts the {o} in the {container}." for o in objects)
        joined = together
    setup = "Sally and Anne are in the room.\n"
    sessions = [
        tell(setup + text + "\nSally leaves.\nAnne moves the " + objects[0] + " to the crate.\n")
        for text in (together, each, joined)
    ]
    for question in (f"What is in the {container}?", f"What does Sally think is in the {container}?"):
        assert len({answer(session, question) for session in sessions}) == 1
    assert answer(sessions[0], f"What does Sally think is in the {container}?") == tuple(sorted(objects))


def test_on_and_under_are_places_and_answers_say_them_so():
    session = tell(
        "Tim and Kim are in the room.\nThe cake is on the table.\nThe key is under the mat.\n"
        "Tim leaves the room.\nKim moves the cake to the fridge.\n"
    )
    assert answer(session, "Where does Tim think the cake is?") == ("table",)
    assert say(session, "Where does Tim think the cake is?") == "Tim believes the cake is on the table."
    assert say(session, "Where is the key?") == "The key is under the mat."
    assert say(session, "Where is the cake?") == "The cake is in the fridge."


@pytest.mark.parametrize(
    "moved",
    [
        "John takes the keys from the drawer and puts them on the shelf.",
        "John moves the keys onto the shelf.",
        "John moved the keys from the drawer onto the shelf.",
    ],
)
def test_a_move_onto_a_place_is_a_move_and_answers_say_on(moved):
    session = tell(f"Mary and John are in the office.\nThe keys are in the drawer.\nMary leaves.\n{moved}")
    assert say(session, "Where are the keys?") == "The keys are on the shelf."
    assert answer(session, "Where does Mary think the keys are?") == ("drawer",)
    assert answer(session, "Where does John think Mary thinks the keys are?") == ("drawer",)


@pytest.mark.parametrize(
    "line", ["Sally moves the marble to the box in her dream.", "The ball is in the box in the kitchen."]
)
def test_a_container_s_room_in_a_story_of_one_unnamed_room_is_refused(line):
    """`… the box in the kitchen` says where the box is: a room, which a story of one room has not."""
    session = tell("Sally and Anne are in the room.\nThe marble is in the basket.")
    with pytest.raises(TomError, match="this story has one unnamed room"):
        session.feed(line)
    assert answer(session, "Where is the marble?") == ("basket",)


def test_a_move_to_a_container_in_another_room_is_refused_not_read_as_nested_containers():
    session = tell("Mira entered the pantry.\nThe pear is in the basket.\nThe basket is in the pantry.")
    with pytest.raises(TomError, match="the box is in the hall, and Mira is in the pantry"):
        session.feed("Mira moved the pear to the box in the hall.")
    assert answer(session, "Where is the pear?") == ("basket",)
