"""One error type for everything a user can get wrong, rendered as `FILE:LINE:COL: error:`."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace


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
        place = ":".join(
            str(part) for part in (self.source or "<input>", self.line, self.column) if part is not None
        )
        out = [f"{place}: error: {self.message}"]
        if self.text is not None and self.line is not None:
            shown, column = _window(self.text.rstrip("\n"), self.column or 1)
            gutter = f"{self.line:>5} | "
            out.append(gutter + shown)
            if self.column is not None:
                out.append(" " * (len(gutter) - 2) + "| " + " " * (column - 1) + "^" * max(1, self.width))
        if self.expected:
            out.append(f"  expected: {self.expected}")
        if self.hint:
            out.append(f"  hint: {self.hint}")
        return "\n".join(out)


WIDTH = 100


def pointing_at(message: str, name: object = None, hint: str | None = None, **extra) -> TomError:
    """An error under the words a name spans (anything with a 1-based `span`, or nothing)."""
    start, end = getattr(name, "span", (0, 0))
    column, width = (start, end - start) if start else (None, 1)
    return TomError(message, column=column, width=max(1, width), hint=hint, **extra)


def _window(text: str, column: int) -> tuple[str, int]:
    """At most WIDTH characters of a long line around the column, so an error fits one screen."""
    if len(text) <= WIDTH:
        return text, column
    start = max(0, min(column - WIDTH // 2, len(text) - WIDTH))
    shown = text[start : start + WIDTH]
    prefix = "…" if start else ""
    suffix = "…" if start + WIDTH < len(text) else ""
    return prefix + shown + suffix, column - start + len(prefix)
