"""`tom listen`: speech recogniser transcripts in, answers out, as the utterances arrive.

    whisper-cli -nt -f story.wav | tom listen
    vosk-transcriber -i story.wav -t txt | tom listen --say console,espeak
    python vosk_mic.py | tom listen --input vosk --say pepper --robot tcp://pepper.local:9559

Each utterance is normalised (`tomcli.interfaces.transcripts`) and told to the story or
asked of it.  One that cannot be understood gets a short spoken apology, the reason on
stderr, and changes nothing: the stream goes on.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Annotated, BinaryIO

import typer

from tomcli.interfaces.commands.options import (
    AnimatedOption,
    MaxWorldsOption,
    RobotOption,
    SayOption,
    StoryOption,
    StrictOption,
    TimeoutOption,
    checked_voice,
)
from tomcli.logic.engines import MAX_WORLDS

SORRY = "Sorry, I did not understand that."


@dataclass(frozen=True)
class Apology:
    """What the robot says to an utterance it could not understand (a `Spoken` for the sinks)."""

    source: str
    line: int
    question: str
    reason: str
    kind: str = "not understood"
    say: str = SORRY
    because: None = None  # an apology explains nothing

    @classmethod
    def to(cls, text: str, source: str, line: int, heard: str, reason: str) -> Apology:
        """The apology for `text` (what was `heard`, normalised): a line of story sentences that
        parses was understood, and refused as impossible, so the robot says why."""
        from tomcli.errors import TomError
        from tomcli.language import ast
        from tomcli.language.parser import parse_line

        try:
            items = parse_line(text)
        except TomError:
            return cls(source, line, heard, reason)
        if any(isinstance(item, ast.Asked | ast.Announcing) for item in items):
            return cls(source, line, heard, reason)  # a name misheard in a question, most likely
        return cls(source, line, heard, reason, "refused", f"Sorry, {reason}.")

    def to_json(self) -> dict:
        return {
            "file": self.source,
            "line": self.line,
            "question": self.question,
            "say": self.say,
            "kind": self.kind,
            "error": self.reason,
        }


def _check_input(value: str) -> str:
    from tomcli.interfaces.transcripts import INPUT_FORMATS

    if value not in INPUT_FORMATS:
        raise typer.BadParameter(f"unknown input format '{value}'; choose from {', '.join(INPUT_FORMATS)}")
    return value


def listen(
    input_format: Annotated[
        str,
        typer.Option(
            "--input",
            callback=_check_input,
            metavar="FORMAT",
            help="text (one utterance a line), jsonl (objects with a 'text' field) or vosk (Vosk's JSON).",
        ),
    ] = "text",
    story: StoryOption = None,
    speaker: Annotated[
        str | None,
        typer.Option(
            "--speaker", metavar="NAME", help="Who says 'I have come to pick up …' when no name is given."
        ),
    ] = None,
    say: SayOption = "console",
    robot: RobotOption = None,
    animated: AnimatedOption = False,
    strict: StrictOption = False,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
) -> None:
    """Answer questions from a speech recogniser's transcript on standard input."""
    import sys

    from tomcli.errors import TomError
    from tomcli.interfaces.speech.sinks import open_voice
    from tomcli.interfaces.stories import print_warnings, report, tell_lines
    from tomcli.interfaces.transcripts import normalise, utterances
    from tomcli.sources import STDIN_NAME, read_lines
    from tomcli.story.session import Limits, Session

    session = Session(
        STDIN_NAME, speaker=speaker, log_silence=True, strict=strict, limits=Limits(max_worlds, timeout)
    )
    try:
        if story:
            list(tell_lines(session, story, read_lines(story)))  # its questions are not answered aloud
    except TomError as error:
        report(error)
        raise typer.Exit(1) from None
    with open_voice(checked_voice(say, robot, animated)) as voice:
        for number, heard in utterances(heard_lines(sys.stdin.buffer), input_format, _warn):
            text = normalise(heard, session.story.world.agents)
            if not text:
                continue
            try:
                replies = session.feed(text, number)
                print_warnings(session)
                voice.speak(replies)
            except TomError as error:
                report(error)
                voice.speak([Apology.to(text, "<stdin>", number, heard, error.message)])
    raise typer.Exit(voice.exit_code())


def heard_lines(stream: BinaryIO) -> Iterator[str]:
    """The recogniser's lines as text, each with its line break; bytes that are not UTF-8 become
    U+FFFD (the utterance is then not understood), and a line past the limit is a warning and an
    empty line, so that the lines after it keep their numbers."""
    from tomcli.sources import LINE_ENV, InputLimits, Overlong, bounded_lines

    for number, raw in enumerate(bounded_lines(stream), start=1):
        if isinstance(raw, Overlong):
            limit = InputLimits.from_environment().line_bytes
            _warn(f"line {number}: longer than {limit} bytes; skipped (set {LINE_ENV} to read longer lines)")
            yield "\n"
        else:
            yield raw.decode("utf-8", errors="replace")


def _warn(message: str) -> None:
    import sys

    print(f"warning: {message}", file=sys.stderr, flush=True)
