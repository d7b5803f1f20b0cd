"""Error rendering: place, line, caret, expected, hint; long lines shown around the column."""

from __future__ import annotations

import pickle

from tomcli.errors import TomError, printable


def test_render_places_the_caret_under_the_column():
    error = TomError(
        "unexpected word 'x'",
        column=5,
        width=2,
        expected="'in'",
        hint="try again",
        source="s.tom",
        line=7,
        text="abc xy z",
    )
    lines = error.render().splitlines()
    assert lines[0] == "s.tom:7:5: error: unexpected word 'x'"
    assert lines[2].index("^^") == lines[1].index("xy")
    assert lines[3:] == ["  expected: 'in'", "  hint: try again"]


def test_long_lines_are_cut_to_a_window_around_the_column():
    text = "a" * 500 + "BAD" + "b" * 500
    lines = TomError("bad", column=501, width=3, source="s", line=1, text=text).render().splitlines()
    assert len(lines[1]) < 120 and lines[1].count("…") == 2
    assert lines[1][lines[2].index("^") : lines[2].index("^") + 3] == "BAD"


def test_an_error_without_a_line_names_only_the_source():
    assert TomError("cannot open 'x'", source="x").render() == "x: error: cannot open 'x'"


def test_an_error_round_trips_through_pickle_with_every_field():
    """`tom eval --jobs` sends refusals back from worker processes, placed errors among them."""
    error = TomError("unexpected word 'x'", column=5, width=2, expected="'in'", hint="try again").at(
        "s.tom", 7, "abc xy z"
    )
    copy = pickle.loads(pickle.dumps(error))
    assert copy == error and copy.render() == error.render()
    assert (copy.line, copy.column, copy.hint, copy.source) == (7, 5, "try again", "s.tom")


HOSTILE = "A puts the \x1b]0;PWNED\x07\x1b[2J ball in the \u202ebox\x9b."


def test_printable_shows_control_characters_and_bidi_overrides_escaped():
    assert printable(HOSTILE) == r"A puts the \x1b]0;PWNED\x07\x1b[2J ball in the \u202ebox\x9b."
    assert printable("tabs\tand plain words stay") == "tabs\tand plain words stay"
    assert printable("a\r\nb") == r"a\x0d\x0ab"


def test_render_escapes_the_echoed_line_and_keeps_the_caret_on_its_word():
    column = HOSTILE.index("ball") + 1
    error = TomError("no 'ball'", column=column, width=4, source="s\x1b[2J.tom", line=1, text=HOSTILE + "\n")
    rendered = error.render()
    assert "\x1b" not in rendered and "\x07" not in rendered and "\u202e" not in rendered
    lines = rendered.splitlines()
    assert lines[0].startswith(r"s\x1b[2J.tom:1:")
    caret = lines[2].index("^")
    assert lines[1][caret : caret + 4] == "ball" and lines[2].count("^") == 4


def test_the_message_hint_and_expected_are_escaped_too():
    error = TomError("bad '\x1b[2J'", expected="'\x07'", hint="\u2066x", source="s", line=None)
    assert error.render() == "s: error: bad '\\x1b[2J'\n  expected: '\\x07'\n  hint: \\u2066x"
