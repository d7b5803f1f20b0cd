"""One error type for everything a user can get wrong, rendered as `FILE:LINE:COL: error:`."""

from __future__ import annotations

import re
from dataclasses import dataclass, fields, replace

# C0 controls but tab, DEL, C1 controls, and the bidirectional embeddings, overrides and isolates
_UNPRINTABLE = re.compile("[\x00-\x08\x0a-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")


def printable(text: str) -> str:
    """`text` with its control characters and bidi overrides shown as escapes (`\\x1b`, `\\u202e`):
    input echoed to a terminal can then neither move the cursor, retitle the window, clear the
    screen, start a fake line nor reorder what is shown.  Every echo of input goes through it."""
    return _UNPRINTABLE.sub(_escape, text)


def _escape(match: re.Match[str]) -> str:
    code = ord(match.group())
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


@dataclass
class TomError(Exception):
    """Bad input: what went wrong, where, what was expected instead, and a hint."""

    message: str
    column: int | None = None
    width: int = 1
    expected: str | None = None
    hint: str | None = None
    source: str | None = None
    line: int | None = None
    text: str | None = None
    near: str | None = None  # words to point at once the line is known, if no column was

    def __str__(self) -> str:
        return self.render()

    def __reduce__(self) -> tuple[type[TomError], tuple]:
        """Pickled as its fields, so that it crosses to and from worker processes whole (an
        exception pickles its constructor's positional arguments only, which may be none)."""
        return type(self), tuple(getattr(self, f.name) for f in fields(self))

    def at(self, source: str, line: int | None = None, text: str | None = None) -> TomError:
        """The same error, placed in a file (and line) once the caller knows them."""
        text = text if text is not None else self.text
        column, width = self.column, self.width
        if column is None and self.near and text and self.near in text:
            column, width = text.index(self.near) + 1, len(self.near)
        return replace(
            self,
            source=source,
            line=line if line is not None else self.line,
            text=text,
            column=column,
            width=width,
        )

    def render(self) -> str:
        """The error as the terminal shows it: every part that may echo input made `printable`,
        the caret under the same characters in the escaped line as in the line read."""
        place = ":".join(
            str(part)
            for part in (printable(self.source or "<input>"), self.line, self.column)
            if part is not None
        )
        out = [f"{place}: error: {printable_lines(self.message)}"]
        if self.text is not None and self.line is not None:
            text = self.text.rstrip("\n")
            start = (self.column or 1) - 1
            escaped_column = len(printable(text[:start])) + 1
            escaped_width = len(printable(text[start : start + max(1, self.width)]))
            shown, column = _window(printable(text), escaped_column)
            gutter = f"{self.line:>5} | "
            out.append(gutter + shown)
            if self.column is not None:
                out.append(" " * (len(gutter) - 2) + "| " + " " * (column - 1) + "^" * max(1, escaped_width))
        if self.expected:
            out.append(f"  expected: {printable_lines(self.expected)}")
        if self.hint:
            out.append(f"  hint: {printable_lines(self.hint)}")
        return "\n".join(out)


WIDTH = 100


def pointing_at(message: str, name: object = None, hint: str | None = None, **extra) -> TomError:
    """An error under the words a name spans (anything with a 1-based `span`, or nothing)."""
    start, end = getattr(name, "span", (0, 0))
    column, width = (start, end - start) if start else (None, 1)
    return TomError(message, column=column, width=max(1, width), hint=hint, **extra)


def printable_lines(text: str) -> str:
    """A message's own line breaks kept (a hint may list several lines), each line `printable`."""
    return "\n".join(printable(line) for line in text.split("\n"))


def _window(text: str, column: int) -> tuple[str, int]:
    """At most WIDTH characters of a long line around the column, so an error fits one screen."""
    if len(text) <= WIDTH:
        return text, column
    start = max(0, min(column - WIDTH // 2, len(text) - WIDTH))
    shown = text[start : start + WIDTH]
    prefix = "…" if start else ""
    suffix = "…" if start + WIDTH < len(text) else ""
    return prefix + shown + suffix, column - start + len(prefix)
