"""Lines of one shape (digits aside) parse alike: `ShapeCache` reads a new line off a known one."""

from __future__ import annotations

import re

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import _story_parser
from tomcli.language.shapes import ShapeCache, shape_of

AGENTS = ["P3", "P35", "Sally", "A1", "X9y", "The3", "And2", "Agents4", "B_3", "O'5", "Mary-4", "Zoë7", "In1"]
THINGS = [
    "cube 4",
    "box 10",
    "box-5",
    "t -4",
    "t - 4",
    "4",
    "0x",
    "b_2",
    "B_2",
    "x1",
    "in1",
    "to2",
    "the 3",
    "a 4",
    "2 minutes",
    "room 1",
    "pantry",
    "TV_room3",
    "phone 2",
]
TEMPLATES = [
    "{a} enters the room.",
    "{a} entered the {t}.",
    "{a}, {a} and {a} entered the {t}.",
    "{a} leaves.",
    "{a} puts the {t} in {t}.",
    "{a} moves the {t} to {t}.",
    "{a} moved the {t} from the {t} to the {t}.",
    "{a} picks up the {t}.",
    "{a} took the {t} out of the {t}.",
    "The {t} is in the {t}.",
    "{a} and {a} are in the {t}.",
    "{a} looked in the {t}.",
    "{a} made no movements and stayed in the {t} for 5 minutes.",
    "{a} tells {a} that the {t} is in the {t}.",
    "{a} secretly watches {a}.",
    "{a} reaches for the {t}.",
    "{a}: I have come to pick up the {t}",
    "Where is the {t}?",
    "Where is the {t}? => {t}",
    "Where is the {t}? => ({t}, {t})",
    'Why? => "{a} saw it (line 3)."',
    "Where does {a} believe that {a} believes the {t} is?",
    "Does {a} believe that the {t} is in the {t}? => yes",
    "Is {a} in the {t}?",
    "B_{a} In({t}, {t})",
    "B_{a} ~In({t}, x{a}) & sees({a}, {a})",
    "{a} enters the room. {a} puts the {t} in the {t}. Where is the {t}?",
    "{t} {a} {t} {a}.",
]


@st.composite
def lines(draw: st.DrawFn) -> str:
    template = draw(st.sampled_from(TEMPLATES))
    parts = re.split(r"(\{[at]\})", template)
    filled = [
        draw(st.sampled_from(AGENTS if p == "{a}" else THINGS)) if p in ("{a}", "{t}") else p for p in parts
    ]
    return "".join(filled)


def respelled_digits(text: str, digits: list[str]) -> str:
    """The line with its digits replaced one by one (the same shape)."""
    replacements = iter(digits)
    return re.sub(r"[0-9]", lambda m: next(replacements, m.group()), text)


def outcome(parse, text: str) -> str:
    """What parsing gives, to compare: the items with their columns, or the error as shown."""
    try:
        return repr(parse(text))
    except TomError as error:
        return f"error: {error!r}"


@settings(max_examples=examples(4))
@given(lines(), st.lists(st.sampled_from("0123456789"), max_size=12), st.lists(st.sampled_from("0123456789")))
def test_a_line_read_by_shape_is_parsed_as_the_parser_parses_it(first, digits, more):
    parser = _story_parser()
    cache = ShapeCache(parser.parse)
    outcome(cache.parse, first)  # the line the shape is learnt from (or not, if it is refused)
    for text in (respelled_digits(first, digits), respelled_digits(first, more), first):
        assert outcome(cache.parse, text) == outcome(parser.parse, text), text


def test_the_grammar_treats_every_digit_alike():
    """What makes shapes sound: no terminal pattern names a digit but as part of the class 0-9."""
    for terminal in _story_parser()._lark.terminals:
        pattern = terminal.pattern.to_regexp().replace("0-9", "")
        assert not re.search(r"[0-9]|\\d|\\D", pattern), terminal.name


def test_a_line_with_text_outside_names_or_an_expectation_has_no_shape():
    parser = _story_parser()
    lines = (
        "Where is the cube 1? => box 2",
        "Is the cube 1 in box 2? => yes",
        "B_P1 In(cube1, box2)",
        'Why? => "It is in box 2."',
    )
    for text in lines:
        assert shape_of(text, parser.parse(text)) is None, text


def test_a_new_line_of_a_known_shape_is_not_parsed_again():
    parsed: list[str] = []

    def parse(text: str) -> tuple[ast.Item, ...]:
        parsed.append(text)
        return _story_parser().parse(text)

    cache = ShapeCache(parse)
    first = cache.parse("P35 moves the cube 4 to box 3.")
    second = cache.parse("P12 moves the cube 6 to box 1.")
    assert parsed == ["P35 moves the cube 4 to box 3."]
    assert repr(second) == repr(_story_parser().parse("P12 moves the cube 6 to box 1."))
    assert first != second
