"""Error rendering: place, line, caret, expected, hint; long lines shown around the column."""

from __future__ import annotations

import pickle

from tomcli.errors import TomError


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
