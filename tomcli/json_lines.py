"""JSON written one record a line, readable by every JSON Lines reader.

`ensure_ascii=False` keeps names and stories legible, but leaves in the text characters that
some readers take for line breaks (U+2028, U+2029, U+0085: JavaScript, `str.splitlines`) and a
lone surrogate that no UTF-8 output can write: those are written as `\\uXXXX` escapes (they only
ever stand inside a JSON string, where an escape means the same character).
"""

from __future__ import annotations

import json
import re

UNSAFE = re.compile("[\u0085\u2028\u2029\ud800-\udfff]")


def json_line(value: object) -> str:
    """`value` as one line of JSON, without its line break."""
    return UNSAFE.sub(_escape, json.dumps(value, ensure_ascii=False))


def json_text(value: object) -> str:
    """`value` as indented JSON (a file a person reads), with the same characters escaped."""
    return UNSAFE.sub(_escape, json.dumps(value, ensure_ascii=False, indent=2))


def _escape(match: re.Match[str]) -> str:
    return f"\\u{ord(match.group()):04x}"
