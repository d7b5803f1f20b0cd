"""What the sinks say and how they fail: a `Spoken` reply, a `Sink`, a `SinkFailure`."""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from tomcli.story.explain.explanation import Explanation


UNANSWERED = "unanswered"  # the kind of a record for a question refused or not read: never spoken


class SinkFailure(Exception):
    """A sink could not say something: the message says why and what to do about it."""


class Spoken(Protocol):
    """Anything the robot says: an answer or an announcement (a `Reply`), or an apology."""

    @property
    def question(self) -> str: ...  # what it responds to: a question, a sentence, an utterance

    @property
    def kind(self) -> str: ...

    @property
    def say(self) -> str: ...

    @property
    def because(self) -> Explanation | None: ...  # the explanation `say` ends with (`Why?`, `--explain`)

    def to_json(self) -> dict: ...


class Sink(Protocol):
    """Says each reply somewhere; raises `SinkFailure` when it cannot."""

    name: str

    def speak(self, reply: Spoken) -> None: ...

    def close(self) -> None: ...


def spoken(reply: Spoken) -> str:
    """What a voice says: the reply with its explanation in the short form (the last decisive event
    and why it was missed, no line numbers), where text gives every event with its lines.  A reply's
    text ends with its explanation: a `Why?` answer is its explanation (after "No. …" for a false
    premise), and `--explain` puts it after the answer."""
    because = reply.because
    if because is None or not reply.say.endswith(because.say):
        return reply.say
    return reply.say.removesuffix(because.say) + because.spoken
