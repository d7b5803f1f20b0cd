"""Tab completion: sentence openings, `:commands`, every name the story has used so far, and,
after an agent's name, every form of every verb the grammar knows.

After "the", only names complete, the kind that fits the word before it: rooms after
`enters the`, containers and rooms after `in the`/`to the`, objects and containers elsewhere.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator
from functools import cache

from prompt_toolkit.completion import CompleteEvent, Completer, Completion, PathCompleter
from prompt_toolkit.document import Document

from tomcli.errors import TomError
from tomcli.interfaces.shell.commands import COMMANDS, find
from tomcli.language import vocabulary
from tomcli.story.story import Story
from tomcli.story.world import World

# The word before "the" says what may follow it; after a verb that moves a thing, a container.
ROOM_VERBS = frozenset({"enters", "enter", "entered", "leaves", "leave", "left", "exits", "exit"})
PLACE_WORDS = frozenset({"in", "into", "inside", "to", "from", "of", "onto", "out"})
MOVING_VERBS = ("PUT", "MOVE", "TAKE", "REMOVE")  # the grammar's terminals of verbs that move a thing
DEFAULT_ROOM = "room"
# Openings whose agent must be in the room (the rest of `AGENT_OPENINGS` have conditions of their own).
ACTIONS_IN_THE_ROOM = (" leaves ", " puts ", " moves ", " takes ", " reaches ")
_AFTER_THE = re.compile(r"^(?:.*\s)?(\S+)\s+the\s+([^.?!,:;]*)$", re.IGNORECASE)  # the last "the"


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
                *(
                    opening.format(agent)
                    for agent in story.world.agents
                    for opening in vocabulary.AGENT_OPENINGS
                    if _fits(opening, agent, story)
                ),
            ]
            yield from _prefixed(before.lstrip(), openings, "sentence")
            if before.strip():
                yield from _prefixed(before.lstrip(), [f":{name} " for name in COMMANDS], "command")
            return
        after_the = _names_after_the(before, story.world)
        if after_the is not None:
            yield from after_the
            return
        names = [(a, "agent") for a in story.world.agents]
        names += [(t, "container" if t in story.world.containers else "object") for t in story.world.things]
        names += [(j, "") for j in vocabulary.JOINERS]
        plain = _after_does(before, story.world.agents)
        for completion in (*_suffix_matches(before, names), *_verbs_after_agent(before, story.world.agents)):
            if not (plain and _inflected(completion.text)):
                yield completion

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


def _names_after_the(before: str, world: World) -> list[Completion] | None:
    """`Where is the ` + Tab: the objects and containers; `Anne enters the k`: the rooms.

    None where the cursor is not in a name after "the" (the words typed since are no part
    of a name): then the rest of the sentence completes as usual.
    """
    found = _AFTER_THE.search(before)
    if found is None:
        return None
    word, typed = found.group(1).lower(), found.group(2)
    containers = [(t, "container") for t in world.things if t in world.containers]
    rooms = [(room, "room") for room in sorted(world.rooms.known) or [DEFAULT_ROOM]]
    if word in ROOM_VERBS:
        names = rooms
    elif word in PLACE_WORDS and _moves_a_thing(before[: found.start(2)]):
        names = containers
    elif word in PLACE_WORDS:
        names = containers + rooms
    else:
        names = [(t, "container" if t in world.containers else "object") for t in world.things]
    low = typed.lower()
    if " " in low and not any(name.lower().startswith(low) for name, _ in names):
        return None
    return [
        Completion(name, start_position=-len(typed), display_meta=meta)
        for name, meta in names
        if name.lower().startswith(low) and name.lower() != low
    ]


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


def _fits(opening: str, agent: str, story: Story) -> bool:
    """Whether the story would take an opening of `AGENT_OPENINGS` for `agent` now: `enters` only
    from outside, `leaves` and the actions only inside, `is in the room.` only before the first event."""
    rest = opening.removeprefix("{}")
    inside = agent in story.world.present
    if rest == " enters the room.":
        return not inside and not story.world.rooms.named
    if rest == " is in the room.":
        return not story.started and not story.world.rooms.named
    return inside if rest.startswith(ACTIONS_IN_THE_ROOM) else True


def _moves_a_thing(before: str) -> bool:
    """The sentence so far has a verb that puts a thing somewhere (`puts`, `moves … to`, `takes`)."""
    return _moving_verb().search(re.split(r"[.?!]\s", before)[-1]) is not None


@cache
def _moving_verb() -> re.Pattern[str]:
    forms = sorted({form for verb in MOVING_VERBS for form in vocabulary.forms(verb)}, key=len, reverse=True)
    return re.compile(rf"\b(?:{'|'.join(map(re.escape, forms))})\b", re.IGNORECASE)


def _after_does(before: str, agents: Iterable[str]) -> bool:
    """The word being typed follows `does`/`do`/`did` and an agent: the verb comes in its plain form."""
    return any(
        re.search(rf"\b(?:does|do|did) {re.escape(agent)} \S*$", before, re.IGNORECASE) for agent in agents
    )


def _inflected(phrase: str) -> bool:
    """`thinks that`, `believes`, `saw`…: a first word that is not a verb's plain form."""
    first = phrase.split(" ", 1)[0].lower()
    return first.endswith(("s", "ed")) or first in ("saw", "thought", "knew")
