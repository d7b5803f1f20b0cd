"""What an explanation is: the literal an answer rests on, the decisive events, and the English.

A `Target` is a belief `B_i1 … B_ik [¬]In(o, c)`; `explain` reads its decisive events from the
records of the engine in use (`tomcli.story.explain.view` for the fast engine,
`tomcli.story.explain.general` for the general one).  Other answers rest on `Grounds` made of
targets or of the story's own records (`tomcli.story.explain.grounds`).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from tomcli.language import ast
from tomcli.logic.actions import Action, Witnessed
from tomcli.logic.formulas import Atom, Formula, Not, Var, believes_chain, in_atom, split_beliefs
from tomcli.story.story import Story

Placing = Callable[[int], tuple[int, str]]  # a statement's index -> its line number and the line's text
Clock = Sequence[int]  # per statement told, the fast engine's `time` after it (`clock` records it)
UNAVAILABLE = (
    "I cannot explain this: the engine in use keeps no records an explanation is read from "
    "(the fast and the general engine do)."
)


class Grounds(Protocol):
    """What an answer rests on: a `Target`, or a form of `tomcli.story.explain.grounds`."""

    @property
    def formula(self) -> Formula: ...

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation: ...


@dataclass(frozen=True)
class Target:
    """What an answer rests on: the literal φ = [¬]In(o, c) at the view of `believers`.

    `listener` is the agent an announcement was said to (Section 6.3): the robot explains it to
    them as well, in the second person (`You did not see Anne move …`).
    """

    believers: tuple[str, ...]
    atom: Atom[str]
    negated: bool = False
    listener: str | None = None

    @property
    def formula(self) -> Formula:
        return believes_chain(self.believers, Not(self.atom) if self.negated else self.atom)

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        return explain(story, self, placing, times)


@dataclass(frozen=True)
class Because:
    """One decisive event: the sentence that made it, and whether the whole view saw it (and why not).

    `times` are the engine's action times of that sentence's decisive assignments to the atom.
    """

    line: int
    sentence: str
    seen: bool
    reason: str
    times: tuple[int, ...] = ()

    def to_json(self) -> dict[str, object]:
        return {"line": self.line, "sentence": self.sentence, "seen": self.seen, "reason": self.reason}


@dataclass(frozen=True)
class Explanation:
    """The decisive events of a target, oldest first, and the English that says them: `say` names
    every event with its lines (for text), `short` only the last one, without line numbers (for a
    voice: the event that set the atom as it is now, and why the view missed it; None: `say`)."""

    target: Grounds
    because: tuple[Because, ...]
    say: str
    available: bool = True
    short: str | None = None
    holds: bool | None = None  # whether the target holds, as the records say (None: not read from them)

    @property
    def spoken(self) -> str:
        """What a voice says of it (`tomcli.interfaces.sinks`)."""
        return self.short or self.say


# Each engine's explanations, by engine name: read from its own records, imported when first used.
Explainer = Callable[[Story, "Target", Placing, Clock | None], "Explanation"]
EXPLAINERS = {
    "view": "tomcli.story.explain.view:explain_view",
    "general": "tomcli.story.explain.general:explain_general",
}


def explain(story: Story, target: Target, placing: Placing, times: Clock | None = None) -> Explanation:
    """The decisive events of `target`, read from the records of the engine in use, if it keeps them.

    `times` is the story's clock as recorded sentence by sentence (`tomcli.story.explain.view.clock`).
    """
    found = EXPLAINERS.get(story.engine_name)
    if found is None:
        return Explanation(target, (), UNAVAILABLE, available=False)
    module, name = found.split(":")
    explainer: Explainer = getattr(importlib.import_module(module), name)
    return explainer(story, target, placing, times)


def target_of(formula: Formula, value: object) -> Target | None:
    """The literal an answer rests on, if it is `B_… [¬]In(o, c)` (a found place filled in); else None."""
    agents, inner = split_beliefs(formula)
    negated = isinstance(inner, Not)
    literal = inner.operand if isinstance(inner, Not) else inner
    believers = tuple(agent for agent in agents if isinstance(agent, str))
    if len(believers) < len(agents) or not isinstance(literal, Atom) or literal.predicate != "In":
        return None
    found = value[0] if isinstance(value, tuple) and value and isinstance(value[0], str) else None
    obj, container = (found if isinstance(term, Var) else term for term in literal.args)
    if not (isinstance(obj, str) and isinstance(container, str)):
        return None
    return Target(believers, in_atom(obj, container), negated)


def clock_from_history(story: Story) -> list[int]:
    """The clock worked out afresh: the fast engine counts each `i:X` and `Witnessed` X it applies."""
    times, time = [], 0
    for told in story.history:
        time += sum(isinstance(action, (Action, Witnessed)) for action in told.actions)
        times.append(time)
    return times


def sentence_of(statement: ast.Statement, place: tuple[int, str]) -> tuple[int, str]:
    """The line number and the sentence as written on it."""
    line, text = place
    start, end = statement.span
    return line, (text[start - 1 : end - 1].strip() if start else text.strip())
