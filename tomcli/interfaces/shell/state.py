"""What the shell's commands act on: the session, the screen, the voice and the settings."""

from __future__ import annotations

from dataclasses import dataclass, field

from rich.console import Console
from rich.text import Text

from tomcli.errors import TomError
from tomcli.interfaces.sinks import Spoken, Voice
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
    entries: int = 0  # lines typed so far: the line number in error messages
    failures: int = 0

    def tell(self, text: str) -> bool:
        """Tell or ask one line; if it is refused, print why, and nothing changes."""
        try:
            replies = self.session.feed(text, self.entries)
        except TomError as error:
            self.error(error)
            return False
        self.voice.speak(replies)
        return True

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
        line = Text(("» " if reply.kind == "announcement" else "") + reply.say, style=answer_style(reply))
        self.state.console.print(line)
        if self.state.show_formula and isinstance(reply, Reply):
            self.state.console.print(Text(f"  {reply.answer.formula}", style="dim"))

    def close(self) -> None:
        """The screen stays."""
