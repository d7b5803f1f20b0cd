"""JSON Lines output: one record a line for every reader, whatever characters its strings hold."""

from __future__ import annotations

import json

from tomcli.json_lines import json_line, json_text


def test_line_separators_and_lone_surrogates_are_escaped_and_the_rest_kept():
    value = {"text": "Where\u2028is\u0085it?\u2029", "name": "Zoë", "odd": "\ud800"}
    line = json_line(value)
    assert line.splitlines() == [line] and line.encode("utf-8")
    assert "\\u2028" in line and "\\u0085" in line and "\\u2029" in line and "\\ud800" in line
    assert "Zoë" in line and json.loads(line) == value


def test_indented_json_escapes_the_same_characters():
    """`--summary-json` and `tom draw -o x.json` wrote U+2028 and U+0085 raw."""
    value = {"type": "a\u2028b\u0085c", "name": "Zoë"}
    text = json_text(value)
    assert "\u2028" not in text and "\u0085" not in text and "\\u2028" in text
    assert "Zoë" in text and "\n  " in text and json.loads(text) == value
