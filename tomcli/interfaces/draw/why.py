"""`tom draw --why QUESTION`: the worlds and edges a question's belief chain follows, for a picture.

The answer is the one `tom run` gives: the question is asked of a session told the same lines
(`tomcli.story.questions`, through `Session.feed`).  The path is followed on the drawn model
itself (`tomcli.logic.paths`), so the picture shows where that answer is decided.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from itertools import groupby

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.formulas import variables
from tomcli.logic.models import EpistemicState, World
from tomcli.logic.paths import Edge, Followed, follow
from tomcli.story.questions.registry import off_the_model
from tomcli.story.render import show
from tomcli.story.session import Reply, Session

MOST_RUNS = 3  # step labels list this many runs of steps, then "…"
LONGEST = 300  # characters of the question and answer in a caption


@dataclass(frozen=True)
class Highlight:
    """A question, the reply it got, and the path its query follows through the drawn state."""

    question: str
    reply: Reply
    followed: Followed

    @property
    def say(self) -> str:
        return self.reply.say

    def caption(self) -> list[str]:
        """The question, its answer, and what the highlighting means."""
        chain = self.followed.chain
        steps = " then ".join(f"B_{agent}" for agent in chain[:MOST_RUNS]) + (
            " …" if len(chain) > MOST_RUNS else ""
        )
        route = f"bold red: from the actual world, {steps}" if chain else "bold red: the actual world"
        open_vars = variables(self.followed.inner)
        some = f" for some {', '.join(map(str, open_vars))}" if open_vars else ""
        return [
            _shortened(f"{self.question} {self.say}"),
            f"{route}; green where φ = {self.followed.inner} holds{some}, pink where it does not",
        ]

    def verdict(self, world: World) -> str | None:
        """`φ true` / `φ false`, or `φ for x = box 1` at a world the path ends in; None elsewhere."""
        found = self.followed.found.get(world)
        if found is None:
            return None
        open_vars = variables(self.followed.inner)
        if not open_vars:
            return f"φ {'true' if found else 'false'}"
        names = ", ".join(map(str, open_vars))
        shown = show(sorted(found)) if found else "none"
        return f"φ for {names if len(open_vars) == 1 else f'({names})'} = {shown}"

    def holds_at(self, world: World) -> bool:
        return bool(self.followed.found.get(world))

    def visits(self, world: World) -> str:
        """When the chain stands at a world: `start, 1: B, 2–3: A` (empty if never)."""
        return self._runs(self.followed.path.visits(world))

    def uses(self, edge: Edge) -> str:
        """The steps that follow an edge, with their agents: `1: B`, `2–4: A` (empty if none)."""
        return self._runs(self.followed.path.uses(edge))

    def _runs(self, numbers: list[int]) -> str:
        """Steps as runs of consecutive numbers with one agent, the first few of them."""
        chain = self.followed.chain
        runs = []
        for _, run in groupby(enumerate(numbers), key=lambda pair: (pair[1] - pair[0], self._agent(pair[1]))):
            numbered = [k for _, k in run]
            first, last = numbered[0], numbered[-1]
            if first == 0:
                runs.append("start")
                continue
            span = f"{first}" if first == last else f"{first}–{last}"
            runs.append(f"{span}: {chain[first - 1]}")
        return ", ".join(runs[:MOST_RUNS]) + (", …" if len(runs) > MOST_RUNS else "")

    def _agent(self, step: int) -> str | None:
        return self.followed.chain[step - 1] if step else None


def _shortened(text: str) -> str:
    """At most `LONGEST` characters: a question thousands of beliefs deep is cut in the middle."""
    if len(text) <= LONGEST:
        return text
    half = LONGEST // 2
    return f"{text[:half]} … {text[-half:]}"


def highlight(
    state: EpistemicState,
    session: Session,
    question: str,
    source: str = "--why",
    engines: tuple[str, ...] | None = None,
) -> Highlight:
    """Ask `question` as `session` would (of a copy told the same lines, on `engines` if given, so
    `session` is left as it was) and follow its query through `state`, the drawn model of the story.

    Raises `TomError`, placed in `question` under the name `source`, for anything but one
    question that the model decides.
    """
    answering = replace(session, engines=engines or session.engines)
    for number, text in session.accepted:
        answering.feed(text, number)
    try:
        _check_question(question)
        (reply,) = answering.feed(question)
    except TomError as error:
        raise error.at(source, 1, question) from None
    world = answering.story.world
    followed = follow(state.model, state.actual, reply.answer.formula, world.things, world.agents)
    return Highlight(question, reply, followed)


def _check_question(text: str) -> None:
    """One question the drawn model decides, with no expectation; else a `TomError`."""
    items = parse_line(text)
    asked = items[0] if len(items) == 1 else None
    example = "a question, e.g. 'Where does A believe the red cube is?'"
    if not isinstance(asked, ast.Asked):
        told = [item for item in items if not isinstance(item, ast.Asked)]
        start, end = told[0].span if told else (1, len(text.strip()) + 1)
        raise TomError(
            "--why takes a question, not a story sentence"
            if told
            else ("--why takes one question" if items else "--why needs a question"),
            column=start,
            width=max(1, end - start),
            expected=example,
            hint="tell the story in the file; ask --why about it, one question at a time",
        )
    if asked.expected is not None:
        raise TomError(
            "--why draws a question's path; an expectation ('=> …') has no place here",
            column=text.find("=>") + 1 or None,
            width=2,
            expected=example,
            hint="'tom check' checks expectations",
        )
    question = asked.question
    reason = off_the_model(question)
    if isinstance(question, ast.Why) and question.proposition is None:
        reason = "'Why?' alone explains the answer before it, and here there is none"
    if reason is not None:
        start, end = asked.span
        raise TomError(
            f"there is no path of worlds to draw for this question: {reason}",
            column=start,
            width=max(1, end - start),
            hint="ask where something is or who believes what, e.g. 'Where does A think that B believes the "
            "red cube is?'",
        )
