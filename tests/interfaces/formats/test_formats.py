"""The readers' registry and what every reader shares: bAbI's line numbers are not part of a sentence."""

from __future__ import annotations

from tests.support.benchmark_files import NUMBERED
from tomcli.interfaces.formats import formats, story_sentences


def test_bAbI_line_numbers_are_not_part_of_the_sentence():
    assert story_sentences(NUMBERED)[0] == "Mila entered the den."
    assert story_sentences(["1 Mila entered the den.", "", "2 Box 2 is here."]) == [
        "Mila entered the den.",
        "Box 2 is here.",
    ]
    assert story_sentences("2 boxes are here.") == ["boxes are here."]  # a number, then a word: bAbI's


def test_every_format_is_registered_with_its_reader():
    registered = formats()
    assert {"tomi", "hitom", "jsonl", "csv"} <= set(registered)
    assert all(chosen.name == name and chosen.description for name, chosen in registered.items())
