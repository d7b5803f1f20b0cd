"""What `tom listen` hears and says back: the recogniser's lines as text, and the apology for an
utterance it could not understand."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import BinaryIO

from tomcli.errors import TomError
from tomcli.interfaces.stories import Unanswered
from tomcli.language import ast
from tomcli.language.parser import parse_line

SORRY = "Sorry, I did not understand that."


@dataclass(frozen=True)
class Apology(Unanswered):
    """What the robot says to an utterance it could not understand (a `Spoken` for the sinks):
    an unanswered line that, unlike a story's, is said aloud."""

    kind: str = "not understood"
    say: str = SORRY

    @classmethod
    def to(cls, text: str, source: str, line: int, heard: str, reason: str) -> Apology:
        """The apology for `text` (what was `heard`, normalised): a line of story sentences that
        parses was understood, and refused as impossible, so the robot says why."""
        try:
            items = parse_line(text)
        except TomError:
            return cls(source, line, heard, reason)
        if any(isinstance(item, ast.Asked | ast.Announcing) for item in items):
            return cls(source, line, heard, reason)  # a name misheard in a question, most likely
        return cls(source, line, heard, reason, "refused", f"Sorry, {reason}.")


def heard_lines(stream: BinaryIO, warn: Callable[[str], None]) -> Iterator[str]:
    """The recogniser's lines as text, each with its line break; bytes that are not UTF-8 become
    U+FFFD (the utterance is then not understood), and a line past the limit is a warning and an
    empty line, so that the lines after it keep their numbers."""
    from tomcli.sources import LINE_ENV, InputLimits, Overlong, bounded_lines

    for number, raw in enumerate(bounded_lines(stream), start=1):
        if isinstance(raw, Overlong):
            limit = InputLimits.from_environment().line_bytes
            skipped = "no line break follows: reading stopped" if raw.endless else "skipped"
            warn(f"line {number}: longer than {limit} bytes; {skipped} (set {LINE_ENV} to read longer lines)")
            yield "\n"
        else:
            yield raw.decode("utf-8", errors="replace")


def warn_on_stderr(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr, flush=True)
