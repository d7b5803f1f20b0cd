"""A missed expectation as `tom check` and the shell show it: what was expected, what was got."""

from __future__ import annotations

from tomcli.interfaces.expectations import expected_and_got
from tomcli.story.session import Reply, Session


def replies(*lines: str) -> list[Reply]:
    session = Session("story.tom")
    return [reply for number, line in enumerate(lines, 1) for reply in session.feed(line, number)]


def test_a_missed_place_shows_the_names_expected_and_the_answer_with_its_english():
    *_, reply = replies("A is in the room.", "A puts the cube in box 1.", "Where is the cube? => box 2")
    assert reply.passed is False
    assert expected_and_got(reply) == ("box 2", "box 1 (The cube is in box 1.)")


def test_a_missed_sentence_shows_both_sentences_quoted():
    *_, reply = replies("A is in the room.", "A puts the cube in box 1.", 'Where is the cube? => "In box 2."')
    assert expected_and_got(reply) == ('"In box 2."', '"The cube is in box 1."')


def test_a_yes_no_expectation_shows_yes_or_no():
    *_, reply = replies("A is in the room.", "A puts the cube in box 1.", "Is the cube in box 1? => no")
    assert reply.passed is False
    expected, got = expected_and_got(reply)
    assert expected.lower() == "no" and got.lower().startswith("yes")
