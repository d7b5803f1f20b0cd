"""What the robot says: one sentence per kind of answer, from what the query found."""

from __future__ import annotations

import pytest

from tomcli.logic.formulas import Not, Sees, in_atom
from tomcli.story import english

BOXES = {"box 1", "box 2"}
HOUSEHOLD = {"basket", "box"}


@pytest.mark.parametrize(
    ("name", "said"),
    [
        ("basket", "the basket"),
        ("box 1", "box 1"),
        ("green_bucket", "the green_bucket"),
        ("box a", "the box a"),
    ],
)
def test_numbered_things_go_without_an_article(name, said):
    assert english.the(name) == said


@pytest.mark.parametrize(
    ("items", "said"), [([], ""), (["a"], "a"), (["a", "b"], "a and b"), (["a", "b", "c"], "a, b and c")]
)
def test_listing(items, said):
    assert english.listing(iter(items)) == said


@pytest.mark.parametrize(
    ("predicate", "to_sally", "of_sally"),
    [
        ("had left the room", "you had left the room", "Sally had left the room"),
        ("was in the hall", "you were in the hall", "Sally was in the hall"),
        ("was not there", "you were not there", "Sally was not there"),
        ("did not see Anne", "you did not see Anne", "Sally did not see Anne"),
    ],
)
def test_a_clause_said_to_its_agent_is_in_the_second_person(predicate, to_sally, of_sally):
    assert english.clause("Sally", predicate, "Sally") == to_sally
    assert english.clause("Sally", predicate, "Anne") == english.clause("Sally", predicate) == of_sally
    assert (english.addressed("Sally", "Sally"), english.addressed("Anne", "Sally")) == ("you", "Anne")


def test_capitalise_keeps_the_rest():
    assert english.capitalise("box 1 is empty") == "Box 1 is empty"
    assert english.capitalise("") == ""


@pytest.mark.parametrize(
    ("containers", "noun"),
    [
        ({"box 1", "box 2"}, "box"),
        ({"crate 1", "box 2"}, "container"),
        ({"box 1", "basket"}, "container"),
        ({"basket"}, "container"),  # not numbered: "no basket" would say too much
        (set(), "container"),
    ],
)
def test_the_noun_for_containers(containers, noun):
    assert english.container_noun(containers) == noun


@pytest.mark.parametrize(
    ("places", "said"),
    [
        ((), "The marble is not in any container."),
        (("basket",), "The marble is in the basket."),
        (("basket", "box 2"), "The marble is in the basket and box 2."),
    ],
)
def test_where_for_no_one_or_several_places(places, said):
    assert english.where((), "marble", places, HOUSEHOLD) == said


def test_where_for_nested_believers():
    assert (
        english.where(["Sally"], "marble", ["basket"], HOUSEHOLD)
        == "Sally believes the marble is in the basket."
    )
    assert (
        english.where(["Anne", "Sally"], "red cube", ["box 1"], BOXES)
        == "Anne believes that Sally believes the red cube is in box 1."
    )
    assert english.where(["Sally"], "red cube", [], BOXES) == "Sally believes the red cube is not in any box."


def test_not_sure_where():
    assert (
        english.where(["Bob"], "marble", [], HOUSEHOLD, sure=False) == "Bob is not sure where the marble is."
    )
    assert (
        english.where(["Bob", "Sally"], "marble", [], HOUSEHOLD, sure=False)
        == "Bob is not sure where Sally believes the marble is."
    )
    # Reality is always sure.
    assert english.where([], "marble", [], HOUSEHOLD, sure=False) == "The marble is not in any container."


def test_where_will_someone_look():
    assert (
        english.where(["Sally"], "marble", ["basket"], HOUSEHOLD, looks=True)
        == "Sally will look for the marble in the basket."
    )
    assert (
        english.where(["Ava", "Ben"], "lime", ["red_box"], {"red_box", "green_bin"}, looks=True)
        == "Ava believes Ben will look for the lime in the red_box."
    )
    assert (
        english.where(["A"], "red cube", [], BOXES, looks=True) == "A will look for the red cube in no box."
    )
    assert (
        english.where(["A"], "red cube", ["box 1", "box 2"], BOXES, looks=True)
        == "A will look for the red cube in box 1 and box 2."
    )


def test_where_was():
    assert english.where_was("potato", "pantry") == "At the beginning, the potato was in the pantry."
    assert english.where_was("red cube", "box 1") == "At the beginning, the red cube was in box 1."
    assert english.where_was("potato", None) == "At the beginning, the potato was not in any container."


@pytest.mark.parametrize(
    ("believers", "objects", "said"),
    [
        ((), (), "Nothing is in the basket."),
        ((), ("marble",), "The marble is in the basket."),
        (("Anne",), (), "Anne believes nothing is in the basket."),
        (("Anne",), ("ball", "marble"), "Anne believes the ball and the marble are in the basket."),
        (("Anne", "Sally"), ("box 1",), "Anne believes that Sally believes box 1 is in the basket."),
    ],
)
def test_what_in(believers, objects, said):
    assert english.what_in(believers, "basket", objects) == said


def test_who():
    inside = in_atom("marble", "basket")
    assert english.who((), inside, ()) == "Nobody believes the marble is in the basket."
    assert english.who((), inside, ("Sally",)) == "Sally believes the marble is in the basket."
    assert (
        english.who(("Sally",), Not(inside), ("Anne", "Sally"))
        == "Anne and Sally believe that Sally believes the marble is not in the basket."
    )
    assert english.who((), Sees("Anne", "Sally"), ()) == "Nobody believes Anne sees Sally."


def test_describe():
    assert english.describe(in_atom("red cube", "box 1")) == "the red cube is in box 1"
    assert english.describe(Not(in_atom("marble", "box"))) == "the marble is not in the box"
    assert english.describe(Sees("Anne", "Sally")) == "Anne sees Sally"


def test_yes_no_and_formal_answers():
    assert (english.yes_no(True), english.yes_no(False)) == ("Yes.", "No.")
    assert english.names(()) == "Nothing."
    assert english.names(("box 1", "box 2")) == "box 1 and box 2."
    assert english.rows(()) == "Nothing."
    assert english.rows((("Anne", "box"),)) == "(Anne, box)."
    assert english.rows((("Anne", "box"), ("Sally", "basket"))) == "(Anne, box) and (Sally, basket)."


def test_announcements():
    assert english.pick_up("red cube", ("box 2",)) == "The red cube is in box 2."
    assert english.pick_up("marble", ("basket",)) == "The marble is in the basket."
    assert (
        english.reach("red cube", ("box 2",), BOXES)
        == "If you are looking for the red cube, it is now in box 2."
    )
    assert (
        english.reach("green cube", (), BOXES)
        == "If you are looking for the green cube, it is not in any box now."
    )
    assert (
        english.reach("marble", (), HOUSEHOLD)
        == "If you are looking for the marble, it is not in any container now."
    )


def test_presence_in_words():
    from tomcli.story import english

    assert english.present("room", ()) == "Nobody is in the room."
    assert english.present("kitchen", ("Sally",)) == "Sally is in the kitchen."
    assert english.present("room", ("Sally", "Anne", "Bob")) == "Sally, Anne and Bob are in the room."
    assert english.where_agent("Sally", "hall", named_rooms=True) == "Sally is in the hall."
    assert english.where_agent("Sally", None, named_rooms=True) == "Sally is not in any room."
    assert english.where_agent("Sally", None, named_rooms=False) == "Sally is not in the room."


@pytest.mark.parametrize(
    ("name", "plural"),
    [
        ("pencils", True),
        ("smarties", True),
        ("red crayons", True),
        ("marble", False),
        ("glass", False),
        ("asparagus", False),
        ("tennis", False),
        ("box 1", False),
        ("green_boots", True),
    ],
)
def test_a_plural_name_takes_are(name, plural):
    assert english.plural(name) is plural
    assert english.be(name) == ("are" if plural else "is")
    assert english.be(name, past=True) == ("were" if plural else "was")


def test_answers_about_plural_objects_say_are():
    assert english.where((), "pencils", ("tube",), {"tube"}) == "The pencils are in the tube."
    assert (
        english.where(("Sally",), "pencils", (), {"tube"})
        == "Sally believes the pencils are not in any container."
    )
    assert english.what_in((), "tube", ("pencils",)) == "The pencils are in the tube."
    assert english.where_was("pencils", "tube") == "At the beginning, the pencils were in the tube."
    assert english.where((), "marble", ("box",), {"box"}) == "The marble is in the box."


def test_a_place_is_said_as_the_story_said_it():
    at = {"table": "on", "mat": "under"}
    assert english.where((), "cake", ("table",), {"table"}, at=at) == "The cake is on the table."
    assert (
        english.where(("Tim",), "key", ("mat",), {"mat"}, at=at) == "Tim believes the key is under the mat."
    )
    assert english.where(("Tim",), "cake", ("table",), {"table"}, looks=True, at=at) == (
        "Tim will look for the cake on the table."
    )
    assert english.where((), "cake", ("box", "table"), {"box", "table"}, at=at) == (
        "The cake is in the box and on the table."
    )
    assert english.what_in((), "mat", ("key",), at) == "The key is under the mat."
    assert english.what_in((), "table", (), at) == "Nothing is on the table."
