"""Tab completion: sentence openings, `:commands`, every name the story has used so far, and,
after an agent's name, every form of every verb the grammar knows."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator

from prompt_toolkit.completion import CompleteEvent, Completer, Completion, PathCompleter
from prompt_toolkit.document import Document

from tomcli.errors import TomError
from tomcli.interfaces.shell.commands import COMMANDS, find
from tomcli.language import vocabulary
from tomcli.story.story import Story


class StoryCompleter(Completer):
    """Completes from the story as it stands (`story()` is asked anew at every key)."""

    def __init__(self, story: Callable[[], Story]) -> None:
        self.story = story
        self.paths = PathCompleter(expanduser=True)

    def get_completions(self, document: Document, complete_event: CompleteEvent) -> Iterator[Completion]:
        before = document.text_before_cursor
        if before.lstrip().startswith(":"):
            yield from self._command(before.lstrip(), complete_event)
            return
        story = self.story()
        if " " not in before.strip():
            openings = [
                *vocabulary.QUESTION_OPENINGS,
                *(o.format(a) for a in story.world.agents for o in vocabulary.AGENT_OPENINGS),
            ]
            yield from _prefixed(before.lstrip(), openings, "sentence")
            if before.strip():
                yield from _prefixed(before.lstrip(), [f":{name} " for name in COMMANDS], "command")
            return
        names = [(a, "agent") for a in story.world.agents]
        names += [(t, "container" if t in story.world.containers else "object") for t in story.world.things]
        names += [(j, "") for j in vocabulary.JOINERS]
        yield from _suffix_matches(before, names)
        yield from _verbs_after_agent(before, story.world.agents)

    def _command(self, before: str, event: CompleteEvent) -> Iterator[Completion]:
        name, space, argument = before[1:].partition(" ")
        if not space:
            yield from _prefixed(before, [f":{n} " for n in COMMANDS], "command")
            return
        try:
            chosen = find(name)
        except TomError:  # an unknown command has nothing to complete
            return
        if chosen.path:
            yield from self.paths.get_completions(Document(argument.lstrip()), event)
        elif chosen.name == "help":
            yield from _prefixed(argument.lstrip(), list(COMMANDS), "command")
        elif chosen.name == "speaker":
            yield from _prefixed(argument.lstrip(), list(self.story().world.agents), "agent")
        else:
            yield from _prefixed(argument.lstrip(), list(chosen.choices), "")


def _prefixed(typed: str, candidates: Iterable[str], meta: str) -> Iterator[Completion]:
    low = typed.lower()
    for candidate in candidates:
        if candidate.lower().startswith(low) and candidate != typed:
            yield Completion(candidate, start_position=-len(typed), display_meta=meta)


def _suffix_matches(before: str, names: list[tuple[str, str]]) -> Iterator[Completion]:
    """A name completes the longest stretch of whole words before the cursor that begins it."""
    starts = [i + 1 for i, ch in enumerate(before) if ch == " "]
    for name, meta in names:
        low = name.lower()
        for start in starts:  # earliest start first: the longest suffix
            typed = before[start:]
            if typed and low.startswith(typed.lower()) and low != typed.lower():
                yield Completion(name, start_position=-len(typed), display_meta=meta)
                break


def _verbs_after_agent(before: str, agents: Iterable[str]) -> Iterator[Completion]:
    """`Sally pi` completes to `Sally picks up `: the words typed since an agent's name begin a verb."""
    for agent in agents:
        head, found, typed = before.rpartition(f"{agent} ")
        if not found or not typed or (head and not head.endswith((" ", ","))):
            continue
        for form in vocabulary.verb_forms():
            if form.startswith(typed.lower()) and form != typed.lower():
                yield Completion(f"{form} ", start_position=-len(typed), display_meta="verb")
