"""Names found again however a later line spells them: case, `the`, underscores, hyphens."""

from __future__ import annotations

import copy

from tomcli.story.names import NameTable, name_key


def test_spellings_of_one_name_share_a_key():
    assert name_key("green_bucket") == name_key("green bucket") == name_key("the Green Bucket")
    assert name_key("t-shirt") == name_key("t - shirt") == "t-shirt"
    assert name_key("the") == "the"  # a name that is only "the" keeps it


def test_a_name_keeps_its_first_spelling_and_its_place():
    names = NameTable()
    assert names.add("Red Cube") == "Red Cube"
    assert names.add("box_1") == "box_1"
    assert names.add("the red cube") == "Red Cube"
    assert list(names) == ["Red Cube", "box_1"] and len(names) == 2


def test_a_spelling_that_found_nothing_finds_a_name_added_later():
    names = NameTable()
    assert "the basket" not in names and names.get("basket") is None
    names.add("Basket")
    assert "the basket" in names and names.get("basket") == "Basket"


def test_the_closest_name_to_a_typo():
    names = NameTable()
    for name in ("Sally", "Anne", "marble"):
        names.add(name)
    assert names.closest("Sallly") == "Sally"
    assert names.closest("xyz") is None


def test_a_deep_copy_of_a_table_finds_the_names_added_to_it_alone():
    table = NameTable()
    table.add("Sally")
    twin = copy.deepcopy(table)
    twin.add("Robot")
    assert twin.get("robot") == "Robot" and twin.get("SALLY") == "Sally"
    assert table.get("robot") is None and "Robot" not in table
