"""A story's names come from its sentences, and a name the reader had to invent is announced.

A name never holds a pronoun, an adverb or a function word: a sentence with one is read as its
writer meant (`puts the marble back in the basket`) or refused there, never read with a new name
like "marble back" or "park with his van".  A new name first met in a sentence that supposes the
story knows it (`Anne moves the marbel …`) is warned of where it stands, and refused with `strict`."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tests.support.storytelling import SCENARIOS, one, tell
from tomcli.errors import TomError
from tomcli.interfaces.stories import story_lines
from tomcli.language import vocabulary
from tomcli.language.parser import parse_line
from tomcli.story.names import name_key
from tomcli.story.session import Session


def error_of(text: str) -> TomError:
    with pytest.raises(TomError) as caught:
        parse_line(text)
    return caught.value


def test_the_words_no_name_holds_are_read_from_the_grammar():
    briefed = {"back", "still", "again", "away", "then", "now", "too", "there", "already", "also", "just"}
    briefed |= {"yet", "here", "later", "first", "it", "them", "her", "his", "their", "with", "to"}
    assert briefed <= vocabulary.function_words()


@pytest.mark.parametrize(
    ("written", "meant"),
    [
        ("Anne moved the marble back to the basket.", "Anne moved the marble to the basket."),
        ("Mother puts the cake back in the blue cupboard.", "Mother puts the cake in the blue cupboard."),
        ("Sally puts the marble back in her basket.", "Sally puts the marble in her basket."),
        ("Is the marble still in the basket?", "Is the marble in the basket?"),
        ("Sally then leaves.", "Sally leaves."),
        ("Anne also takes the ball.", "Anne takes the ball."),
        ("Sally comes back.", "Sally enters again."),
        ("Sally enters the room again.", "Sally enters the room again."),
    ],
)
def test_an_adverb_is_read_not_named(written, meant):
    assert parse_line(written) == parse_line(meant)


@pytest.mark.parametrize(
    ("text", "column", "rewritten"),
    [
        ("The ice-cream man is in the park with his van.", 34, "The ice-cream man is in the park."),
        ("Sally leaves the room to play.", 23, "Sally leaves the room."),
        ("Sally is in the room with Anne.", 22, "Sally is in the room."),
        ("Where is the first aid kit?", 14, "Where is the first_aid_kit?"),
    ],
)
def test_a_trailing_phrase_is_refused_at_its_column_with_the_line_it_may_mean(text, column, rewritten):
    error = error_of(text)
    assert error.column == column
    assert error.hint == f"the nearest sentence this reads: '{rewritten}'"
    parse_line(rewritten)  # the hint's line reads


def test_it_and_them_are_pronouns_not_names():
    assert one("Anne puts it in the box.").statement.obj.text == "it"  # (`Referring`: to the sentence before)
    assert one("Anne puts them in the box.").statement.obj.text == "them"
    with pytest.raises(TomError, match="what it means"):
        parse_line("Where is it?")


def test_a_room_is_no_container_with_his_van():
    with pytest.raises(TomError) as refused:
        tell("John, Mary and Ivan are in the park.\nThe ice-cream man is in the park with his van.")
    assert refused.value.line == 2 and refused.value.column == 34


# ---------------------------------------------------------------- every slot, every word

FUNCTION_WORDS = sorted(vocabulary.function_words())
MODIFIERS = ["with his van", "to play", "to the playground", "back", "still", "again", "then", "it", "her"]
SENTENCES = [
    "Sally puts the marble in the basket.",
    "Anne moves the marble to the box.",
    "Anne takes the marble out of the box.",
    "Sally takes the ball.",
    "Sally leaves the room.",
    "Sally enters the room.",
    "The ball is in the box.",
    "Where is the marble?",
    "Is the marble in the basket?",
    "Where does Sally think the marble is?",
]
SETUP = "Sally enters the room.\nAnne enters the room.\nSally puts the marble in the basket."


@st.composite
def line_with_insertions(draw: st.DrawFn) -> str:
    """A plain line with function words, adverbs, pronouns and modifiers put in any of its slots."""
    words = draw(st.sampled_from(SENTENCES)).rstrip(".?").split()
    end = "?" if words[0] in ("Where", "Is") else "."
    for _ in range(draw(st.integers(1, 3))):
        slot = draw(st.integers(1, len(words)))
        inserted = draw(st.sampled_from(FUNCTION_WORDS) | st.sampled_from(MODIFIERS))
        words[slot:slot] = inserted.split()
    if draw(st.booleans()):  # a pronoun for the agent who opens the line, or an opener before it
        opener = draw(st.sampled_from(["She", "she", "It", "Then she", "Later,"]))
        words[:1] = [opener] if words[0] in ("Sally", "Anne") else [opener, words[0]]
    return " ".join(words) + end


def names_of(session: Session) -> list[str]:
    world = session.story.world
    return [*world.agents, *world.things, *world.room_names]


@settings(max_examples=examples(3), suppress_health_check=[HealthCheck.too_slow])
@given(line_with_insertions())
def test_no_name_ever_holds_a_function_word(line):
    session = tell(SETUP)
    try:
        session.feed(line)
    except TomError:
        return  # refused, with its message: never misread
    for name in names_of(session):
        held = set(name_key(name).split()) & vocabulary.function_words()
        assert not held, (line, name)


@settings(max_examples=examples(2), suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(line_with_insertions(), min_size=2, max_size=5))
def test_no_story_of_such_lines_ever_names_a_function_word(lines):
    """Line after line, refused or not: a pronoun or opener may find what a line before it named."""
    session = tell(SETUP)
    for line in lines:
        try:
            session.feed(line)
        except TomError:
            continue
        for name in names_of(session):
            assert not set(name_key(name).split()) & vocabulary.function_words(), (lines, line, name)


# Trailing phrases that hold a word the story could track: read (the word names something) or refused.
CONTENT_PHRASES = {"with his van": "van", "to play": "play", "to the playground": "playground"}
CONTENT_PHRASES |= {"in the morning": "morning", "with the lid": "lid", "for the party": "party"}


@st.composite
def line_with_a_phrase(draw: st.DrawFn) -> tuple[str, str]:
    """A plain line with a phrase that holds a content word put in one of its slots, and that word."""
    words = draw(st.sampled_from(SENTENCES)).rstrip(".?").split()
    end = "?" if words[0] in ("Where", "Is") else "."
    phrase = draw(st.sampled_from(sorted(CONTENT_PHRASES)))
    slot = draw(st.integers(1, len(words)))
    words[slot:slot] = phrase.split()
    return " ".join(words) + end, CONTENT_PHRASES[phrase]


@settings(max_examples=examples(3), suppress_health_check=[HealthCheck.too_slow])
@given(line_with_a_phrase())
def test_a_phrase_is_read_or_refused_never_swallowed(drawn):
    line, word = drawn
    session = tell(SETUP)
    try:
        session.feed(line)
    except TomError:
        return
    assert any(word in name_key(name).split() for name in names_of(session)), line


# ---------------------------------------------------------------- names announced where they first appear

AFTER_SETUP = "Sally and Anne are in the room.\nSally puts the marble in the basket."


@pytest.mark.parametrize(
    ("line", "kind", "column"),
    [
        ("Anne moves the ball to the box.", "object", 16),
        ("Anne takes the ball.", "object", 16),
        ("Anne picks up the ball.", "object", 19),
        ("Anne takes the ball out of the basket.", None, None),  # refused: no ball is known
        ("Anne looks in the drawer.", "container", 19),
        ("Anne tells Sally that the cake is in the basket.", "object", 27),
    ],
)
def test_a_new_name_a_sentence_supposes_known_is_announced_where_it_stands(line, kind, column):
    session = tell(AFTER_SETUP)
    if kind is None:
        with pytest.raises(TomError, match="no object or container called 'ball'"):
            session.feed(line, 3)
        return
    session.feed(line, 3)
    (warning,) = session.warnings
    assert warning.message.endswith(f"is a new {kind}: no earlier sentence introduced it")
    assert (warning.line, warning.column) == (3, column)
    assert "--strict" in (warning.hint or "")


@pytest.mark.parametrize(
    "story",
    [
        AFTER_SETUP + "\nAnne moves the marble to the box.",
        "Sally entered the kitchen.\nThe apple is in the crate.\nSally moved the apple to the tub.",
        "Sally is in the room.\nThere is a marble in the box.\nSally takes the marble out of the box.",
        "Sally is in the room.\nSally has a marble.\nShe takes the marble.",
        "Sally is in the room.\nSally hides the marble in the box.\nSally looks in the box.",
        "Sally is in the room.\nThe box holds the marble.\nSally phones Bob and tells him it is in the tin.",
    ],
)
def test_names_a_sentence_introduces_are_not_announced(story):
    session = Session("<test>")
    for number, line in enumerate(story.splitlines(), start=1):
        session.feed(line, number)
        assert session.warnings == (), line


@pytest.mark.parametrize("path", sorted(SCENARIOS.glob("*.tom")), ids=lambda path: path.name)
def test_no_scenario_invents_a_name(path):
    """The stories as people and benchmarks write them introduce each name before taking it as known."""
    session = Session(str(path))
    for number, line in enumerate(story_lines(str(path)), start=1):
        if line.strip() == "---":
            session = Session(str(path))
            continue
        session.feed(line, number)
        assert session.warnings == (), (number, line)


def test_strict_refuses_an_invented_name_and_keeps_the_story():
    session = Session("<test>", strict=True)
    for number, line in enumerate(AFTER_SETUP.splitlines(), start=1):
        session.feed(line, number)
    with pytest.raises(TomError) as refused:
        session.feed("Anne moves the marbel to the box. Anne leaves.", 3)
    assert "one typo away from 'marble'" in refused.value.message  # a lookalike says which it may be
    with pytest.raises(TomError, match="'ball' is a new object") as refused:
        session.feed("Anne moves the ball to the box.", 3)
    assert refused.value.column == 16 and "--strict" not in (refused.value.hint or "")
    assert list(session.story.world.objects) == ["marble"] and session.story.world.agents.get("Anne") in (
        session.story.world.present
    )
