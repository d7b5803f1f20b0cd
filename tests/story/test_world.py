"""The world as told: its queries, and changes that count revisions."""

from __future__ import annotations

import pytest

from tests.support.storytelling import tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.actions import Action, Assignment, Witnessed
from tomcli.logic.formulas import Sees, in_atom
from tomcli.story.rooms import UNNAMED
from tomcli.story.world import World


def changes(world: World, change) -> int:
    before = world.revision
    change()
    return world.revision - before


def test_naming_counts_only_new_names():
    world = World()
    assert changes(world, lambda: world.name_object("red cube")) == 2  # a new name, a new object
    assert changes(world, lambda: world.name_object("the red_cube")) == 0
    assert world.name_container("Box 1") == "Box 1" and world.name_container("box 1") == "Box 1"
    assert world.objects == {"red cube"} and world.containers == {"Box 1"}
    assert changes(world, lambda: world.name_agent("Sally")) == 1
    assert changes(world, lambda: world.name_agent("sally")) == 0


def test_rooms_once_named_stay_named():
    world = World()
    world.add_room("kitchen")
    assert world.rooms.named is True and world.rooms.known == {"kitchen"} and "kitchen" in world.room_names
    assert changes(world, lambda: world.add_room("kitchen")) == 0
    unnamed = World()
    unnamed.add_room(UNNAMED)
    assert unnamed.rooms.named is False and unnamed.rooms.known == set()


def test_arriving_departing_and_where_agents_are():
    world = World()
    world.arrive("Sally", "kitchen")
    world.arrive("Anne", UNNAMED)
    assert world.room_of("Sally") == "kitchen" and world.room_of("Anne") == UNNAMED
    assert world.room_of("Bob") is None
    world.depart("Sally")
    assert world.room_of("Sally") is None and world.present == {"Anne"}


def test_the_setup_lists_who_starts_in_the_story_once():
    world = World()
    world.start_in("A", "hall")
    world.start_in("B", "hall")
    world.start_in("C", "den")
    world.start_in("A", "hall")  # said twice, listed once
    assert world.initial_present == ["A", "B", "C"]


def test_actions_change_where_things_really_are():
    world = World()
    world.happened(Action("A", frozenset({Assignment(in_atom("cube", "box"), True)})))
    assert world.location == {"cube": "box"} and world.first_location == {"cube": "box"}
    world.happened(Witnessed(frozenset({Assignment(in_atom("cube", "crate"), False)}), frozenset()))
    assert world.location == {"cube": "box"}  # taking it out of where it is not changes nothing
    world.happened(Action("A", frozenset({Assignment(in_atom("cube", "box"), False)})))
    assert world.location == {} and world.first_location == {"cube": "box"}
    world.happened(Action("A", frozenset({Assignment(Sees("A", "B"), False)})))
    assert world.location == {}


def test_a_container_is_placed_once_and_its_guess_given_back():
    world = World()
    world.guess("box", "hall")
    assert world.rooms.room_of("box") == "hall"
    assert world.place("box", "den") == "hall"
    assert world.place("box", "hall") is None and world.rooms.container_room == {"box": "den"}
    assert world.containers_in("den") == [] and world.rooms.guessed == {}
    world.name_container("box")
    assert world.containers_in("den") == ["box"] and world.containers_in(UNNAMED) == ["box"]


def test_unknown_names_point_at_the_closest():
    world = World()
    world.name_agent("Sally")
    with pytest.raises(TomError, match="no agent called 'Sallly'") as caught:
        world.resolve_agent(ast.Name("Sallly", (3, 9)))
    assert caught.value.hint == "did you mean 'Sally'?" and caught.value.column == 3


def test_a_question_names_a_room_the_story_told_of_or_the_one_room():
    world = tell("Sally entered the kitchen.").story.world
    assert world.resolve_room("kitchen", ast.Name("kitchen")) == "kitchen"
    assert world.resolve_room(UNNAMED, None) == UNNAMED
    with pytest.raises(TomError) as caught:
        world.resolve_room("kitchn", ast.Name("kitchn", (15, 21)))
    assert (caught.value.message, caught.value.hint, caught.value.column) == (
        "no room called 'kitchn' in the story",
        "did you mean 'kitchen'?",
        15,
    )


def test_lookalike_is_asked_of_new_names_only():
    world = tell("Sally enters.\nSally puts the ball in box 1.").story.world
    assert world.lookalike("teh ball", agent=False) == "the ball"
    assert world.lookalike("ball", agent=False) is None
    assert world.lookalike("Salyl", agent=True) == "Sally"
    assert world.lookalike("Sally", agent=True) is None
