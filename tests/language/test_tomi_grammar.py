"""The benchmark stories' sentences and questions in grammar/tom.lark (ToMi, ToM-bAbI, Hi-ToM).

Each form is its own grammar rule: a near miss is a syntax error with what was expected,
never swallowed as a sentence that changes nothing.
"""

from __future__ import annotations

import pytest

from tests.support.storytelling import one, question
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line


def names(*texts: str) -> tuple[ast.Name, ...]:
    return tuple(ast.Name(t) for t in texts)


# ---------------------------------------------------------------- names


@pytest.mark.parametrize("room", ["front_yard", "TV_room", "blue_treasure_chest", "master bedroom"])
def test_names_are_written_as_the_data_writes_them(room):
    assert one(f"Aria entered the {room}.") == ast.Enter(ast.Name("Aria"), ast.Name(room))


def test_one_letter_agents_are_still_agents():
    assert one("A saw a cat.") == ast.Aside("sighting")
    assert question("Does B see A?") == ast.Whether((), ast.SeesProp(ast.Name("B"), ast.Name("A")))


def test_keywords_of_these_sentences_stay_names_elsewhere():
    assert one("Sally puts the open box in the really big crate.") == ast.Put(
        ast.Name("Sally"), ast.Name("open box"), ast.Name("really big crate")
    )


# ---------------------------------------------------------------- story sentences


def test_group_entry_and_exit_are_each_agents_sentence():
    entry = one("Liam, Jack and Hannah entered the pantry.")
    room = ast.Name("pantry")
    assert entry == ast.Together(tuple(ast.Enter(a, room) for a in names("Liam", "Jack", "Hannah")))
    assert one("Liam and Jack exited the pantry") == ast.Together(
        tuple(ast.Leave(a, room) for a in names("Liam", "Jack"))
    )
    assert one("Liam, Jack, Hannah entered the pantry.") == ast.Together(
        tuple(ast.Enter(a, room) for a in names("Liam", "Jack", "Hannah"))
    )


def test_looking_in_a_container():
    assert one("Aria looked in the green_box.") == ast.Look(ast.Name("Aria"), ast.Name("green_box"))
    assert one("Aria peeks into the green_box.") == ast.Look(ast.Name("Aria"), ast.Name("green_box"))


@pytest.mark.parametrize(
    ("text", "is_open"), [("The containers are open.", True), ("containers are closed", False)]
)
def test_the_containers_setting(text, is_open):
    assert one(text) == ast.Setting(ast.Name("containers"), is_open)


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("Ella likes the asparagus", "liking"),
        ("Oliver dislikes the kitchen", "disliking"),
        ("Ella loves the TV_room", "liking"),
        ("Ella hates the green_pepper.", "disliking"),
        ("Jack saw a cat.", "sighting"),
        ("Jack saw an owl.", "sighting"),
        ("Jack lost his watch.", "loss"),
        ("Hannah lost her keys.", "loss"),
        ("Phone rang.", "ring"),
        ("The phone rang.", "ring"),
    ],
)
def test_sentences_that_change_no_belief(text, kind):
    assert one(text) == ast.Aside(kind)


def test_staying_put_names_the_room():
    assert one("Jack made no movements and stayed in the waiting_room for 1 minute.") == ast.Stay(
        ast.Name("Jack"), ast.Name("waiting_room")
    )


def test_a_fact_reads_the_same_at_the_start_and_mid_story():
    assert one("The grapefruit is in the green_bucket.") == ast.Fact(
        ast.Name("grapefruit"), ast.Name("green_bucket")
    )


@pytest.mark.parametrize(
    ("text", "column", "expected"),
    [
        ("Ella licks the apple.", 6, None),
        ("Jack saw the cat.", 17, "'in', 'inside', 'located', 'now', 'on', 'really'"),  # `saw the cat in …`
        ("Jack lost the watch.", 11, "'his'"),
        ("Phone buzzed.", 7, None),
        ("The containers are ajar.", 20, "'closed', 'open'"),
        ("Jack made no movements and stayed in the porch for a while.", 54, "'minutes'"),
    ],
)
def test_near_misses_are_syntax_errors_not_asides(text, column, expected):
    with pytest.raises(TomError) as caught:
        parse_line(text)
    assert caught.value.column == column, caught.value.render()
    if expected:
        assert caught.value.expected == expected


# ---------------------------------------------------------------- questions


def test_reality_and_memory_questions():
    assert question("Where is the potato really?") == ast.Where((), ast.Name("potato"))
    assert question("Where was the potato at the beginning?") == ast.WhereWas(ast.Name("potato"))
    assert question("Where was the potato at the start") == ast.WhereWas(ast.Name("potato"))


def test_first_and_second_order_questions_as_tomi_asks_them():
    assert question("Where will Carter look for the potato?") == ast.Where(
        names("Carter"), ast.Name("potato"), looks=True
    )
    assert question("Where does Carter think that Abigail searches for the potato?") == ast.Where(
        names("Carter", "Abigail"), ast.Name("potato"), looks=True
    )


def test_tom_babi_and_hi_tom_belief_questions():
    assert question("Where does Jack really think the milk is?") == ast.Where(names("Jack"), ast.Name("milk"))
    assert question("Where does Owen think Emma thinks Carter thinks the hat is?") == ast.Where(
        names("Owen", "Emma", "Carter"), ast.Name("hat")
    )
    assert question("Where does Owen think Emma thinks the hat is really?") == ast.Where(
        names("Owen", "Emma"), ast.Name("hat")
    )


def test_tom_babi_verbs():
    hallway = ast.Name("hallway")
    assert one("Jack came into the hallway.") == ast.Enter(ast.Name("Jack"), hallway)
    assert one("Jack went out of the hallway.") == ast.Leave(ast.Name("Jack"), hallway)
    assert one("Jack shifted the milk from the blue_box to the red_box.") == ast.Move(
        ast.Name("Jack"), ast.Name("milk"), ast.Name("blue_box"), ast.Name("red_box")
    )
