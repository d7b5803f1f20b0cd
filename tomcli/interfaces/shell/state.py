"""What the shell's commands act on: the session, the screen, the voice and the settings."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from pathlib import Path

from rich.console import Console
from rich.text import Text

from tomcli.errors import TomError, printable
from tomcli.interfaces.replace_file import replace_file
from tomcli.interfaces.speech.protocol import Spoken
from tomcli.interfaces.speech.voice import Voice
from tomcli.story.lookalikes import as_warning
from tomcli.story.session import Reply, Session

SHELL_SOURCE = "<shell>"


def screen(batch: bool, stderr: bool = False) -> Console:
    """A rich console; in batch mode plain text only, whatever the output is."""
    if batch:
        return Console(
            stderr=stderr,
            color_system=None,
            force_terminal=False,
            highlight=False,
            soft_wrap=True,
            emoji=False,
        )
    return Console(stderr=stderr, highlight=False, soft_wrap=True, emoji=False)


@dataclass
class ShellState:
    """The story so far plus how the shell shows it; one per shell."""

    session: Session = field(default_factory=lambda: Session(SHELL_SOURCE))
    console: Console = field(default_factory=lambda: screen(batch=False))
    errors_to: Console | None = None  # where errors go (stderr in batch mode); None: `console`
    voice: Voice = field(default_factory=lambda: Voice([]))
    show_formula: bool = False
    running: bool = True
    batch: bool = False  # reading a pipe: lines are numbered as the input numbers them
    entries: int = 0  # lines read so far, `:commands` included
    failures: int = 0
    saved: list[tuple[int, str]] = field(default_factory=list)  # the story as last saved or loaded

    @property
    def line_number(self) -> int:
        """The number of the line being told: in batch mode its line in the input; at the prompt
        the number it takes in `:history` (so `:commands` typed in between do not count)."""
        return self.entries if self.batch else len(self.session.accepted) + 1

    @property
    def unsaved(self) -> bool:
        return self.session.accepted != self.saved

    def tell(self, text: str) -> bool:
        """Tell or ask one line; if it is refused, print why, and nothing changes."""
        try:
            replies = self.session.feed(text, self.line_number)
        except TomError as error:
            self.error(error)
            return False
        for slip in self.session.warnings:
            (self.errors_to or self.console).print(Text(as_warning(slip), style="yellow"))
        self.voice.speak(replies)
        return True

    def restore(self, mark: int) -> None:
        """After Ctrl-C: the session with its first `mark` lines, retold from their text, since an
        interrupted sentence may have left the story half changed."""
        fresh = replace(self.session)  # the same settings, an empty story
        for number, text in self.session.accepted[:mark]:
            fresh.feed(text, number)
        self.session = fresh

    def save(self, path: Path) -> int:
        """Write the story so far as a `.tom` file, whole or not at all; the number of lines written."""
        stamp = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
        lines = list(self.session.accepted)
        text = "".join(f"{line}\n" for _, line in lines)
        try:
            replace_file(path, f"# Saved by the tom shell, {stamp}.\n{text}".encode())
        except OSError as error:
            raise TomError(
                f"cannot write '{path}': {error.strerror}",
                hint="check that the folder exists and is writable (the old file, if any, is unchanged)",
            ) from None
        self.saved = lines
        return len(lines)

    def error(self, error: TomError) -> None:
        self.failures += 1
        if error.line is None and error.source is None:
            lines = [f"error: {error.message}"]
            lines += [
                f"  {label}: {value}"
                for label, value in (("expected", error.expected), ("hint", error.hint))
                if value
            ]
            rendered = "\n".join(lines)
        else:
            rendered = error.render()
        (self.errors_to or self.console).print(Text(rendered, style="bold red"))

    def note(self, message: str, style: str = "dim") -> None:
        """A remark of the shell's own, not an answer (in batch mode on stderr, with the errors)."""
        (self.errors_to or self.console).print(Text(message, style=style))

    def warn(self, message: str) -> None:
        (self.errors_to or self.console).print(Text(f"warning: {message}", style="yellow"))


def answer_style(reply: Spoken) -> str:
    """Announcements magenta; yes green, no red, names cyan; anything else not an answer, plain."""
    if reply.kind == "announcement":
        return "bold magenta"
    if not isinstance(reply, Reply):
        return ""
    value = reply.answer.value
    if isinstance(value, bool):
        return "bold green" if value else "bold red"
    return "bold cyan" if value else "cyan"


class ScreenSink:
    """The shell's `console` sink: each answer in colour, and its formula when asked to."""

    name = "console"

    def __init__(self, state: ShellState) -> None:
        self.state = state

    def speak(self, reply: Spoken) -> None:
        said = printable(reply.say)
        line = Text(("» " if reply.kind == "announcement" else "") + said, style=answer_style(reply))
        self.state.console.print(line)
        if self.state.show_formula and isinstance(reply, Reply):
            self.state.console.print(Text(f"  {reply.answer.formula}", style="dim"))

    def close(self) -> None:
        """The screen stays."""
