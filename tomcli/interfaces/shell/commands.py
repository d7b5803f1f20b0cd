"""The shell's `:commands`, each registered with the `@command` decorator.

To add commands from another module::

    from tomcli.interfaces.shell.commands import command
    from tomcli.interfaces.shell.state import ShellState

    @command("draw", "[FILE]", "write the current state as a picture and print its path", path=True)
    def draw(shell: ShellState, argument: str) -> None:
        engine = shell.session.story.engine  # the epistemic state as it stands
        shell.note(f"wrote {argument or 'state.svg'}")

then add that module's dotted name to `COMMAND_MODULES` below: the shell imports each
one before it starts.  A handler gets the text after the command's name, stripped
(maybe empty).  It prints with `shell.console` (a rich Console) or `shell.note`, and
raises `TomError` for a bad argument: the shell prints the error and goes on.
`usage` names the arguments for `:help`; `choices` or `path=True` make the argument
complete on Tab; `changes_story=True` says the command changes the story in steps, so that
Ctrl-C in the middle of it puts the story back as it was.
"""

from __future__ import annotations

import difflib
import importlib
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from rich.table import Table

from tomcli.errors import TomError
from tomcli.interfaces.shell.state import ShellState
from tomcli.interfaces.stories import story_ranges
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.sources import read_lines
from tomcli.story.questions.registry import ask
from tomcli.story.render import show

Handler = Callable[..., None]  # (shell, argument), and `force=` for a `forcible` command

# Modules that register more commands (imported by `load_command_modules`).
COMMAND_MODULES: tuple[str, ...] = (
    "tomcli.interfaces.draw.shell",
    "tomcli.interfaces.shell.edit",
    "tomcli.interfaces.shell.plan",
)


@dataclass(frozen=True)
class Command:
    """A `:name` the shell understands, with its one line of help."""

    name: str
    usage: str
    help: str
    handler: Handler
    aliases: tuple[str, ...] = ()
    choices: tuple[str, ...] = ()
    path: bool = False
    changes_story: bool = False
    forcible: bool = False  # `:name! …` runs it with `force=True` (to overwrite a file)

    @property
    def synopsis(self) -> str:
        return f":{self.name} {self.usage}".rstrip()


COMMANDS: dict[str, Command] = {}
_BY_ALIAS: dict[str, str] = {}


def command(
    name: str,
    usage: str,
    help: str,
    *,
    aliases: tuple[str, ...] = (),
    choices: tuple[str, ...] = (),
    path: bool = False,
    changes_story: bool = False,
    forcible: bool = False,
) -> Callable[[Handler], Handler]:
    """Register the decorated function as `:name`; a second registration of a name is a bug."""

    def register(handler: Handler) -> Handler:
        for key in (name, *aliases):
            if key in COMMANDS or key in _BY_ALIAS:
                raise ValueError(f"the shell command ':{key}' is registered twice")
        COMMANDS[name] = Command(name, usage, help, handler, aliases, choices, path, changes_story, forcible)
        _BY_ALIAS.update(dict.fromkeys(aliases, name))
        return handler

    return register


def load_command_modules() -> None:
    for module in COMMAND_MODULES:
        importlib.import_module(module)


def find(name: str) -> Command:
    """The command called (or aliased) `name`, or a `TomError` that suggests the closest."""
    key = name.lower()
    found = COMMANDS.get(_BY_ALIAS.get(key, key))
    if found is None:
        close = difflib.get_close_matches(key, [*COMMANDS, *_BY_ALIAS], n=1, cutoff=0.5)
        hint = f"did you mean ':{_BY_ALIAS.get(close[0], close[0])}'? " if close else ""
        raise TomError(f"unknown command ':{name}'", hint=hint + "':help' lists the commands")
    return found


def run_command(shell: ShellState, line: str) -> None:
    """Run one `:command argument` line; errors are printed, never raised."""
    name, _, argument = line.strip()[1:].partition(" ")
    try:
        if not name:
            raise TomError("a ':' on its own is not a command", hint="':help' lists the commands")
        forced = name.endswith("!")
        chosen = find(name.removesuffix("!"))
        if forced and not chosen.forcible:
            raise TomError(f"':{chosen.name}' takes no '!'", hint=f"'{chosen.synopsis}'")
        if forced:
            chosen.handler(shell, argument.strip(), force=True)
        else:
            chosen.handler(shell, argument.strip())
    except TomError as error:
        shell.error(error)


def changes_story(line: str) -> bool:
    """Whether a line may change the story: every sentence, and the commands registered so."""
    text = line.strip()
    if not text.startswith(":"):
        return bool(text)
    try:
        return find(text[1:].partition(" ")[0].removesuffix("!")).changes_story
    except TomError:
        return False


# ---------------------------------------------------------------- the built-in commands


@command("help", "[COMMAND]", "list the commands, or explain one")
def _help(shell: ShellState, argument: str) -> None:
    chosen = [find(argument.lstrip(":"))] if argument else sorted(COMMANDS.values(), key=lambda c: c.name)
    table = Table(show_header=False, box=None, pad_edge=False)
    for entry in chosen:
        table.add_row(entry.synopsis, entry.help)
    shell.console.print(table)
    if not argument:
        shell.note("Type story sentences and questions as in a .tom file; Tab completes, Ctrl-D leaves.")


@command(
    "load",
    "FILE",
    "run a story file into the session (all of it, or nothing if a line is wrong)",
    path=True,
    changes_story=True,
)
def _load(shell: ShellState, argument: str) -> None:
    path = _path_argument(argument, "load")
    try:
        lines = read_lines(path)
    except TomError as error:
        if error.line is not None:  # the file opened, but its text is not a story's
            raise
        hint = "check the file's name (Tab completes it); ':load' reads one .tom story file"
        raise replace(error, hint=hint) from None
    empty = shell.session.mark() == 0
    try:
        told = shell.tell_file(path, lines)
    except TomError:
        shell.note("nothing was loaded", style="yellow")
        raise
    stories = len(story_ranges(lines))
    if empty and stories == 1:  # the story is all in that file (`:save` may write it back)
        shell.saved, shell.story_file = shell.session.accepted, Path(path)
    shell.note(f"loaded {told} line{'s' * (told != 1)} from {path}")
    if stories > 1:
        shell.note(
            f"the file holds {stories} stories ('---' between them): each before the last was told "
            "on its own; the session goes on with the last (':save FILE' writes that one)",
            style="yellow",
        )


@command(
    "save",
    "[FILE]",
    "write the story so far, with the questions and comments loaded, as a .tom file that replays "
    "to the same state (FILE: the file loaded or saved before; ':save!' overwrites another file)",
    path=True,
    forcible=True,
)
def _save(shell: ShellState, argument: str, force: bool = False) -> None:
    if not argument and shell.story_file is not None:
        path = shell.story_file
    else:
        path = Path(_path_argument(argument, "save"))
    if path != shell.story_file:
        refuse_overwrite(path, "save", force)
    shell.note(f"saved {shell.save(path)} lines to {path}")


def refuse_overwrite(path: Path, name: str, force: bool) -> None:
    """An existing file is replaced only with `:name!`: a typo in a name must not lose a story."""
    if path.exists() and not force:
        raise TomError(
            f"'{path}' exists: it was not overwritten",
            hint=f"':{name}! {path}' replaces it; or give another file name",
        )


@command("undo", "", "take back the last story sentence", changes_story=True)
def _undo(shell: ShellState, argument: str) -> None:
    session = shell.session
    if not session.accepted:
        raise TomError("nothing to undo: the story is empty")
    number, line = session.accepted[-1]
    kept, taken = _without_last_sentence(line)
    session.rollback(session.mark() - 1)
    if kept:
        session.feed(kept, number)  # the line's earlier sentences, which it told before
    shell.undone.append(taken)
    shell.note(f"took back: {taken}")


@command("redo", "", "tell again the sentence the last ':undo' took back", changes_story=True)
def _redo(shell: ShellState, argument: str) -> None:
    if not shell.undone:
        raise TomError("nothing to redo", hint="':redo' tells again what ':undo' took back, until a new line")
    *rest, sentence = shell.undone
    if shell.tell(sentence):
        shell.undone = rest
        shell.note(f"told again: {sentence}")


def _without_last_sentence(line: str) -> tuple[str, str]:
    """A told line split before its last story sentence: (what stays, what is taken back)."""
    statements = [item for item in parse_line(line) if not isinstance(item, ast.Asked | ast.Announcing)]
    start, end = statements[-1].span
    if len(statements) == 1:
        return "", line.strip()
    stop = "." if line[end - 1 : end] == "." else ""
    return line[: start - 1].rstrip(), line[start - 1 : end - 1].strip() + stop


@command("reset", "", "forget the whole story and start again")
def _reset(shell: ShellState, argument: str) -> None:
    shell.session = replace(shell.session)  # the same settings (containers, trust, limits, …), a new story
    shell.kept, shell.undone, shell.story_file = [], [], None
    shell.note("the story is empty again")


@command("history", "", "list the story sentences so far")
def _history(shell: ShellState, argument: str) -> None:
    if not shell.session.accepted:
        shell.note("the story is empty")
    for number, (_, text) in enumerate(shell.session.accepted, start=1):
        shell.console.print(f"{number:>4}  {text}", highlight=False, markup=False)


@command("formula", "on|off", "show the formal query behind every answer, or stop", choices=("on", "off"))
def _formula(shell: ShellState, argument: str) -> None:
    switch = argument.lower()
    if switch not in ("on", "off", ""):
        raise TomError(f"':formula' takes on or off, not '{argument}'", hint="':formula on'")
    if switch:
        shell.show_formula = switch == "on"
    shell.note(f"formulas are {'on' if shell.show_formula else 'off'}")


@command("why", "[QUESTION]", "why the last answer (or QUESTION's) is so: the events seen and missed")
def _why(shell: ShellState, argument: str) -> None:
    question = argument.strip()
    if question[:4].lower() == "why ":
        question = question[4:].lstrip()
        question = question[:1].upper() + question[1:]
    if question and not shell.tell(question if question.endswith("?") else f"{question}?"):
        return
    shell.tell("Why?")


@command("speaker", "[NAME|off]", "who says 'I have come to pick up …' when a line names nobody")
def _speaker(shell: ShellState, argument: str) -> None:
    if argument.lower() in ("off", "none", "nobody"):
        shell.session.speaker = None
    elif argument:
        if not (argument.isalnum() and argument[:1].isupper()):
            raise TomError(
                f"'{argument}' is not an agent's name",
                hint="agent names are capitalised words: ':speaker Sally'",
            )
        agents = shell.session.story.world.agents
        known = agents.get(argument)
        if known is None:
            closest = agents.closest(argument)
            raise TomError(
                f"'{argument}' is not an agent of the story",
                expected=", ".join(agents) or "an agent the story has named",
                hint=(f"did you mean ':speaker {closest}'? " if closest else "")
                + ("':speaker off' names nobody" if len(agents) else "tell the story first: 'Sally enters.'"),
            )
        shell.session.speaker = known
    shell.note(f"the speaker is {shell.session.speaker or 'not set'}")


@command(
    "beliefs", "", "a table: where each agent believes each object is, and what it thinks the others believe"
)
def _beliefs(shell: ShellState, argument: str) -> None:
    story = shell.session.story
    agents, objects = list(story.world.agents), sorted(story.world.objects)
    if not agents or not objects:
        shell.note("no agents and objects yet")
        return
    table = Table(title="Beliefs", title_justify="left")
    table.add_column("agent", style="bold")
    table.add_column("object")
    table.add_column("believes it is in", style="cyan")
    for other in agents:
        table.add_column(f"thinks {other} believes")
    table.add_column("really is in", style="green")
    really = {obj: _believed_place(shell, [], obj) for obj in objects}
    for agent in agents:
        for obj in objects:
            table.add_row(
                agent,
                obj,
                _believed_place(shell, [agent], obj),
                *("—" if other == agent else _believed_place(shell, [agent, other], obj) for other in agents),
                really[obj],
            )
    shell.console.print(table)


def _believed_place(shell: ShellState, believers: list[str], obj: str) -> str:
    question = ast.Where(tuple(ast.Name(b) for b in believers), ast.Name(obj))
    return show(ask(shell.session.story, question).value)


@command("names", "", "the story's names by kind: agents, objects, containers and rooms")
def _names(shell: ShellState, argument: str) -> None:
    named = {kind: names for kind, names in shell.session.story.world.names().items() if names}
    if not named:
        shell.note("the story names nothing yet")
    for kind, names in named.items():
        plural = f"{kind}s:"
        shell.console.print(f"{plural:<12}{', '.join(names)}", highlight=False, markup=False)


@command("quit", "", "leave the shell (so does Ctrl-D)", aliases=("q", "exit"))
def _quit(shell: ShellState, argument: str) -> None:
    shell.running = False


def _path_argument(argument: str, name: str) -> str:
    if not argument:
        raise TomError(f"':{name}' needs a file name", hint=f"':{name} story.tom'")
    return str(Path(argument).expanduser())
