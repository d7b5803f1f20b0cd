"""The shell's main loop: a prompt with history and completion, or batch mode for pipes.

Every line is a story sentence, a question (the grammar of `.tom` files) or a
`:command`.  A refused line prints its error and changes nothing; Ctrl-C stops a long
line or command and leaves the story as it was before it.  Leaving with a story that was
not saved keeps it in the state directory, and says where.  When standard input is not a
terminal the shell reads it line by line: no prompt, no colours, errors on stderr, and
exit status 1 if any line was refused.
"""

from __future__ import annotations

import sys
from typing import BinaryIO

from prompt_toolkit import PromptSession
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.formatted_text import HTML
from prompt_toolkit.history import History
from prompt_toolkit.input import Input
from prompt_toolkit.output import Output

from tomcli.errors import TomError
from tomcli.interfaces.shell.commands import changes_story, find, load_command_modules, run_command
from tomcli.interfaces.shell.completer import StoryCompleter
from tomcli.interfaces.shell.history import autosave_path, newest_unsaved, open_history
from tomcli.interfaces.shell.state import SHELL_SOURCE, ScreenSink, ShellState, screen
from tomcli.interfaces.speech.registry import VoiceSettings
from tomcli.interfaces.speech.voice import open_voice
from tomcli.language.parser import parse_line
from tomcli.sources import (
    SHELL_INPUT,
    STDIN_NAME,
    InputLimits,
    Overlong,
    bounded_lines,
    decode_line,
    line_too_long,
    standard_input,
)
from tomcli.story.session import Session

PROMPT = HTML("<ansicyan><b>tom></b></ansicyan> ")
WELCOME = (
    "tom shell: tell a story and ask about it, one sentence per line. "
    ":help lists the commands, Tab completes, Ctrl-D leaves."
)


def handle(shell: ShellState, line: str) -> None:
    """One line typed or read: a `:command`, or a sentence or question for the story."""
    shell.entries += 1
    text = line.strip()
    if text.startswith(":"):
        run_command(shell, text)
    elif text:
        forgotten = forgotten_colon(text)
        if forgotten is None or parses(text):
            shell.tell(line.rstrip("\r\n"))
        else:
            shell.error(
                TomError(
                    f"'{text.split()[0]}' is not a story sentence or question",
                    column=1,
                    width=len(text.split()[0]),
                    hint=f"did you mean ':{forgotten}'? (the shell's commands begin with ':')",
                ).at(SHELL_SOURCE, shell.line_number, text)
            )


def forgotten_colon(text: str) -> str | None:
    """The command a line names in its first word, without the ':' (`help` for `:help`), if any."""
    word = text.split()[0].rstrip("?!.").lower()
    try:
        return find(word).name
    except TomError:
        return None


def parses(text: str) -> bool:
    try:
        parse_line(text)
    except TomError:
        return False
    return True


def handle_pasted(shell: ShellState, text: str) -> None:
    """Several lines at once (a paste): each run as if typed, up to the first one refused or
    interrupted (Ctrl-C)."""
    pasted = text.splitlines()
    for number, line in enumerate(pasted, start=1):
        failures = shell.failures
        finished = interruptible(shell, line)
        if not shell.running:
            return
        if (shell.failures > failures or not finished) and number < len(pasted):
            rest = len(pasted) - number
            shell.warn(
                f"pasted line {number} of {len(pasted)} was {'refused' if finished else 'interrupted'}: "
                f"the {rest} line{'s' * (rest != 1)} after it {'was' if rest == 1 else 'were'} not run"
            )
            return


def interruptible(shell: ShellState, line: str) -> bool:
    """`handle`, but Ctrl-C returns to the prompt with the story as it was before the line;
    whether the line ran to its end."""
    mark = shell.session.mark()
    try:
        handle(shell, line)
    except KeyboardInterrupt:
        if changes_story(line):
            shell.restore(mark)
        told = len(shell.session.accepted)
        shell.warn(f"interrupted: the story is as it was ({told} line{'s' * (told != 1)})")
        return False
    return True


def keep_unsaved(shell: ShellState) -> None:
    """On leaving: a story never saved goes to the state directory, and the shell says where."""
    if not (shell.unsaved and shell.session.accepted):
        return
    path = autosave_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        told = shell.save(path)
    except (OSError, TomError) as error:
        shell.warn(f"the story was not saved, and could not be kept: {error}")
        return
    shell.note(
        f"the story ({told} line{'s' * (told != 1)}) was not saved: it is kept in {path} "
        f"(':load {path}' or 'tom shell --story {path}' brings it back)",
        style="yellow",
    )


def rescued_notice() -> str | None:
    """At start-up: the newest story an earlier session left unsaved, waiting in the state directory."""
    kept = newest_unsaved()
    if kept is None:
        return None
    return f"a story left unsaved is kept in {kept} (':load {kept}' brings it back)"


def interactive(
    shell: ShellState,
    history: History | None = None,
    input: Input | None = None,
    output: Output | None = None,
) -> int:
    """The prompt loop; Ctrl-C drops the line being typed (or stops the one running), Ctrl-D
    (or `:quit`) leaves, keeping an unsaved story."""
    if history is None:
        history = open_history(shell.warn)
    prompt: PromptSession[str] = PromptSession(
        history=history,
        auto_suggest=AutoSuggestFromHistory(),
        completer=StoryCompleter(lambda: shell.session.story),
        input=input,
        output=output,
    )
    shell.note(WELCOME)
    notice = rescued_notice()
    if notice is not None:
        shell.note(notice, style="yellow")
    while shell.running:
        try:
            line = prompt.prompt(PROMPT)
        except KeyboardInterrupt:
            continue
        except EOFError:
            break
        handle_pasted(shell, line)
    keep_unsaved(shell)
    return 0


def batch(shell: ShellState, stream: BinaryIO) -> int:
    """Standard input that is not a terminal: every line in turn, answers only."""
    for raw in bounded_lines(stream):
        try:
            if isinstance(raw, Overlong):
                limit = InputLimits.from_environment().line_bytes
                raise line_too_long(STDIN_NAME, shell.entries + 1, limit, raw)
            line = decode_line(raw, STDIN_NAME, shell.entries + 1, SHELL_INPUT)
        except TomError as error:
            shell.entries += 1
            shell.error(error)
            continue
        handle(shell, line)
        if not shell.running:
            break
    return 1 if shell.failures else 0


def start(voice: VoiceSettings, story: str | None, session: Session) -> int:
    """`tom shell`: prompt on a terminal, batch mode otherwise, telling `session` (empty, with the
    settings of the command line)."""
    is_batch = sys.stdin is None or not sys.stdin.isatty()
    shell = ShellState(
        session=session,
        console=screen(is_batch),
        errors_to=screen(is_batch, stderr=True) if is_batch else None,
        batch=is_batch,
    )
    shell.voice = open_voice(voice, console=ScreenSink(shell), warn=shell.warn)
    load_command_modules()
    with shell.voice:
        if story:
            run_command(shell, f":load {story}")
        return batch(shell, standard_input()) if is_batch else interactive(shell)
