"""`tom listen`: speech recogniser transcripts in, answers out, as the utterances arrive.

    whisper-cli -nt -f story.wav | tom listen
    vosk-transcriber -i story.wav -t txt | tom listen --say console,espeak
    python vosk_mic.py | tom listen --input vosk --say pepper --robot tcp://pepper.local:9559

Each utterance is normalised (`tomcli.interfaces.transcripts`) and told to the story or
asked of it.  One that cannot be understood gets a short spoken apology, the reason on
stderr, and changes nothing: the stream goes on.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

import typer

from tomcli.interfaces.options import AnimatedOption, RobotOption, SayOption, StoryOption, checked_voice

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
) -> None:
    """Answer questions from a speech recogniser's transcript on standard input."""
    import io
    import sys

    from tomcli.errors import TomError
    from tomcli.interfaces.sinks import open_voice
    from tomcli.interfaces.stories import report, tell_lines
    from tomcli.interfaces.transcripts import normalise, utterances
    from tomcli.sources import STDIN_NAME, read_lines
    from tomcli.story.session import Session

    session = Session(STDIN_NAME, speaker=speaker)
    try:
        if story:
            list(tell_lines(session, story, read_lines(story)))  # its questions are not answered aloud
    except TomError as error:
        report(error)
        raise typer.Exit(1) from None
    stdin = io.TextIOWrapper(sys.stdin.buffer, encoding="utf-8", errors="replace")
    with open_voice(checked_voice(say, robot, animated)) as voice:
        for number, heard in utterances(stdin, input_format, _warn):
            text = normalise(heard, session.story.world.agents)
            if not text:
                continue
            try:
                voice.speak(session.feed(text, number))
            except TomError as error:
                report(error)
                voice.speak([Apology("<stdin>", number, heard, error.message)])


def _warn(message: str) -> None:
    import sys

    print(f"warning: {message}", file=sys.stderr, flush=True)
