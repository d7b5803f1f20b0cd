"""Why an answer is what it is: the events each point of view saw and missed (issue 15).

For `B_i1 … B_ik φ` with φ a literal `In(o, c)` or `¬In(o, c)`, the point of evaluation
is the view V = {i1, …, ik} (`tomcli.logic.engines.view`): the initial state changed by
exactly the actions every agent of V observed.  So φ at V is decided by

- the last assignment to `In(o, c)` that every agent of V observed (or s0, if none did), and
- every later assignment to it that some agent of V did not observe, with the reason.

Both come from the engine's own records (the atom's log, each agent's observation flips);
the story's history says which sentence made each action and why an agent missed one (it
had left the room, was in another room, looked away, or a witness sentence left it out).
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Protocol, cast

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.actions import Action, Witnessed
from tomcli.logic.formulas import (
    And,
    Atom,
    Believes,
    Formula,
    GroundAtom,
    Not,
    Var,
    believes_chain,
    in_atom,
    split_beliefs,
)
from tomcli.story import english
from tomcli.story.story import Story

Placing = Callable[[int], tuple[int, str]]  # a statement's index -> its line number and the line's text
Clock = Sequence[int]  # per statement told, the fast engine's `time` after it (`clock` records it)
UNAVAILABLE = (
    "I cannot explain this yet: the story has watching or telling, and only the fast engine "
    "keeps the records an explanation is read from."
)


class Records(Protocol):
    """What an explanation reads of the fast engine (`view`): its clock, an atom's log, who observed what."""

    @property
    def time(self) -> int: ...

    def assignments(self, atom: GroundAtom) -> Iterator[tuple[int, bool]]: ...

    def observed(self, agent: str, time: int) -> bool: ...


@dataclass(frozen=True)
class Target:
    """What an answer rests on: the literal φ = [¬]In(o, c) at the view of `believers`."""

    believers: tuple[str, ...]
    atom: Atom[str]
    negated: bool = False

    @property
    def formula(self) -> Formula:
        return believes_chain(self.believers, Not(self.atom) if self.negated else self.atom)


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
    """The decisive events of a target, oldest first, and the English that says them."""

    target: Target
    because: tuple[Because, ...]
    say: str
    available: bool = True


def clock(story: Story) -> int:
    """The fast engine's `time` now (-1 on another engine): recorded after each sentence, it says
    which sentence made each action time without reading the whole history."""
    engine = _records(story)
    return -1 if engine is None else engine.time


def _records(story: Story) -> Records | None:
    """The engine's records, if the story is on the fast engine (a name compare: this runs every sentence)."""
    return cast("Records", story.engine) if story.engine_name == "view" else None


def explain(story: Story, target: Target, placing: Placing, times: Clock | None = None) -> Explanation:
    """The decisive events of `target`, read from the fast engine's records.

    `times` is the story's clock as recorded sentence by sentence; without it (or if it does not
    match the story) it is worked out from the history, which costs a pass over every action.
    """
    engine = _records(story)
    if engine is None:
        return Explanation(target, (), UNAVAILABLE, available=False)
    told = story.mark()
    if times is None or len(times) != told or (times and times[-1] != engine.time):
        times = _clock_from_history(story)
    if (times[-1] if times else 0) != engine.time:
        return Explanation(target, (), UNAVAILABLE, available=False)

    def owner(time: int) -> int:
        return bisect_right(times, time)

    view = tuple(dict.fromkeys(target.believers))
    seen_time, missed = None, []
    for time, _value in engine.assignments(target.atom):
        if all(engine.observed(agent, time) for agent in view):
            seen_time = time
            break
        missed.append(time)
    because: list[Because] = []
    said: list[str] = []
    if seen_time is None:
        said.append(_from_the_start(story, target.atom, bool(missed), placing, times))
    else:
        index = owner(seen_time)
        line, sentence = _sentence(story.statement(index), placing(index))
        base, past = _event(story.statement(index), target.atom, sentence)
        who = _together(view)
        reason = f"{who} saw it" if view else "it happened"
        because.append(Because(line, sentence, True, reason, (seen_time,)))
        said.append(
            f"{who} saw {base} (line {line})." if view else f"{english.capitalise(past)} (line {line})."
        )
    whereabouts = _Whereabouts(story)
    by_sentence: dict[int, list[int]] = {}  # one sentence may make several actions (taken out, put in)
    for time in reversed(missed):
        by_sentence.setdefault(owner(time), []).append(time)
    for index, made in by_sentence.items():
        line, sentence = _sentence(story.statement(index), placing(index))
        base, _past = _event(story.statement(index), target.atom, sentence)
        missing = [agent for agent in view if not engine.observed(agent, made[0])]
        reasons = "; ".join(_reason(story, agent, index, placing, whereabouts) for agent in missing)
        because.append(Because(line, sentence, False, reasons, tuple(made)))
        said.append(f"{english.listing(missing)} did not see {base} (line {line}): {reasons}.")
    return Explanation(target, tuple(because), " ".join(said))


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


def announced(story: Story, formula: Formula, value: object) -> Target | None:
    """What an announcement (Section 6.3) rests on: the listener's belief `B_i In(o, c)`.

    A reach `¬In(x, b) ∧ B_i In(x, b)` found o (`value`): i believes o is in b.  A pick-up
    `In(c, x) ∧ ¬B_i In(c, x)` rests on where i does believe c is (if i believes it nowhere,
    on `B_i ¬In(c, x)` at the place x where c is).
    """
    if not isinstance(formula, And):
        return None
    if isinstance(formula.right, Believes):  # a reach: B_i In(x, b), x found
        return target_of(formula.right, value)
    wrong = formula.right.operand if isinstance(formula.right, Not) else None
    if not (isinstance(wrong, Believes) and isinstance(wrong.agent, str) and isinstance(formula.left, Atom)):
        return None
    from tomcli.story.questions import X, solutions  # questions imports nothing of this module

    obj = formula.left.args[0]
    places = solutions(story, Believes(wrong.agent, in_atom(str(obj), X)))
    if places:
        return Target((wrong.agent,), in_atom(str(obj), places[0]))
    return target_of(Believes(wrong.agent, Not(formula.left)), value)


@dataclass(frozen=True)
class Why:
    """A `Why …?` answered: whether its premise holds, the English, and the explanation given."""

    formula: Formula
    holds: bool
    say: str
    explanation: Explanation | None


def why(
    story: Story, question: ast.Why, last: Sequence[Target], placing: Placing, times: Clock | None = None
) -> Why:
    """`Why does A believe p?` (or, with no proposition, what the answer or announcement before it
    rests on, one target per object announced): the premise, then why."""
    if question.proposition is None:
        if not last:
            raise TomError(
                "there is no answer before this 'Why?' that I can explain",
                column=None,
                hint="ask where something is, or whether someone believes it is somewhere, first",
            )
        explanation = _joined([explain(story, target, placing, times) for target in last])
        formula = explanation.target.formula
        for target in last[1:]:
            formula = And(formula, target.formula)
        return Why(formula, story.holds(formula), explanation.say, explanation)
    proposition = question.proposition
    if not isinstance(proposition, ast.InProp):
        raise TomError(
            "I can explain beliefs about where things are, not yet about who sees whom",
            column=None,
            hint="ask e.g. 'Why does Sally believe the cube is in box 1?'",
        )
    believers = tuple(story.world.resolve_agent(name) for name in question.believers)
    obj, container = (
        story.world.resolve_thing(proposition.obj),
        story.world.resolve_thing(proposition.container),
    )
    target = Target(believers, in_atom(obj, container), proposition.negated)
    if story.holds(target.formula):
        explanation = explain(story, target, placing, times)
        return Why(target.formula, True, explanation.say, explanation)
    return _false_premise(story, target, placing, times)


def _joined(explanations: Sequence[Explanation]) -> Explanation:
    """Several explanations said one after the other (a reach announces each object it found)."""
    first, *others = explanations
    if not others:
        return first
    return Explanation(
        first.target,
        tuple(event for explanation in explanations for event in explanation.because),
        " ".join(explanation.say for explanation in explanations),
        all(explanation.available for explanation in explanations),
    )


def _false_premise(story: Story, target: Target, placing: Placing, times: Clock | None) -> Why:
    """Say the premise is false, what the view does believe, and why."""
    from tomcli.story.questions import X, solutions  # questions imports nothing of this module

    obj = str(target.atom.args[0])
    places = solutions(story, believes_chain(target.believers, in_atom(obj, X)))
    believed = english.where(target.believers, obj, places, story.world.containers, sure=bool(places))
    decisive = Target(target.believers, in_atom(obj, places[0])) if places else target
    explanation = explain(story, decisive, placing, times)
    return Why(target.formula, False, f"No. {believed} {explanation.say}", explanation)


# ------------------------------------------------------------------ the story's records


def _clock_from_history(story: Story) -> list[int]:
    """The clock worked out afresh: the fast engine counts each `i:X` and `Witnessed` X it applies."""
    times, time = [], 0
    for told in story.history:
        time += sum(isinstance(action, (Action, Witnessed)) for action in told.actions)
        times.append(time)
    return times


def _sentence(statement: ast.Statement, place: tuple[int, str]) -> tuple[int, str]:
    """The line number and the sentence as written on it."""
    line, text = place
    start, end = statement.span
    return line, (text[start - 1 : end - 1].strip() if start else text.strip())


def _flat(statement: ast.Statement) -> tuple[ast.Statement, ...]:
    return statement.statements if isinstance(statement, ast.Together) else (statement,)


Outing = ast.Leave | ast.Gaze | ast.Enter  # a sentence that can take an agent out of sight


class _Whereabouts:
    """Each agent's last sentence before a point that took it out of sight (left, looked, entered).

    The missed sentences are asked about oldest first, so each agent's search back stops where
    its search for the sentence before began: one pass per agent, not one per missed sentence.
    """

    def __init__(self, story: Story) -> None:
        self._story = story
        self._known: dict[str, tuple[int, tuple[int, Outing] | None]] = {}  # searched before, found

    def before(self, agent: str, index: int) -> tuple[int, Outing] | None:
        searched, found = self._known.get(agent, (0, None))
        if index < searched:
            searched, found = 0, None
        for earlier in range(index - 1, searched - 1, -1):
            outing = self._outing(agent, earlier)
            if outing is not None:
                found = (earlier, outing)
                break
        self._known[agent] = (index, found)
        return found

    def _outing(self, agent: str, index: int) -> Outing | None:
        agents = self._story.world.agents
        for sentence in _flat(self._story.statement(index)):
            if (
                isinstance(sentence, (ast.Leave, ast.Gaze, ast.Enter))
                and agents.get(sentence.agent.text) == agent
            ):
                return sentence
        return None


def _reason(story: Story, agent: str, index: int, placing: Placing, whereabouts: _Whereabouts) -> str:
    """Why `agent` did not observe the action of sentence `index`, from the sentences before it."""
    told = story.statement(index)
    if isinstance(told, (ast.Observed, ast.Noticed)):
        named = {story.world.agents.get(name.text) for name in told.witnesses}
        seen = told.seen if isinstance(told, ast.Observed) else True
        if (agent in named) != seen:
            return f"{agent} did not witness it (line {placing(index)[0]})"
    found = whereabouts.before(agent, index)
    if found is None:
        return f"{agent} was not there"
    earlier, sentence = found
    if isinstance(sentence, ast.Leave):
        room = english.the(sentence.room.text) if sentence.room else "the room"
        return f"{agent} had left {room} (line {placing(earlier)[0]})"
    if isinstance(sentence, ast.Gaze) and sentence.away:
        return f"{agent} had looked away (line {placing(earlier)[0]})"
    if isinstance(sentence, ast.Enter) and sentence.room is not None:
        return f"{agent} was in {english.the(sentence.room.text)} (line {placing(earlier)[0]})"
    return f"{agent} did not see {_actor(told) or 'it'}"


def _actor(statement: ast.Statement) -> str | None:
    """Who acts in a sentence, as written (None for a narrated fact, or several agents)."""
    if isinstance(statement, ast.Observed):
        statement = statement.action
    if isinstance(statement, (ast.Put, ast.Move, ast.Remove, ast.Look, ast.Enter)):
        return statement.agent.text
    return None


def _event(statement: ast.Statement, atom: Atom[str], sentence: str) -> tuple[str, str]:
    """The event in words: after "saw" (`Sally put the cube in box 1`) and on its own (`… put …`)."""
    if isinstance(statement, ast.Observed):
        statement = statement.action
    obj, container = english.the(str(atom.args[0])), english.the(str(atom.args[1]))
    if isinstance(statement, ast.Put):
        done = f"{statement.agent} put {obj} in {english.the(statement.container.text)}"
        return done, done
    if isinstance(statement, ast.Move):
        target = english.the(statement.target.text)
        return f"{statement.agent} move {obj} to {target}", f"{statement.agent} moved {obj} to {target}"
    if isinstance(statement, ast.Remove):  # as the sentence said it: the atom's container may be another
        if statement.container is None:
            return f"{statement.agent} pick up {obj}", f"{statement.agent} picked up {obj}"
        source = english.the(statement.container.text)
        return (
            f"{statement.agent} take {obj} out of {source}",
            f"{statement.agent} took {obj} out of {source}",
        )
    if isinstance(statement, ast.Look):
        return f"{statement.agent} look in {container}", f"{statement.agent} looked in {container}"
    if isinstance(statement, (ast.Enter, ast.Together)):  # open containers: entering shows them
        entering = statement.statements if isinstance(statement, ast.Together) else (statement,)
        who = english.listing(str(sentence.agent) for sentence in entering)
        return f"{who} come in and see inside {container}", f"{who} came in and saw inside {container}"
    if isinstance(statement, (ast.Fact, ast.Noticed)):
        return f"that {obj} was in {container}", f"{obj} was in {container}"
    return f'"{sentence}"', f'"{sentence}"'


def _together(view: tuple[str, ...]) -> str:
    if len(view) <= 1:
        return english.listing(view)
    return f"{english.listing(view)} {'both' if len(view) == 2 else 'all'}"


def _from_the_start(story: Story, atom: Atom[str], changed: bool, placing: Placing, times: Clock) -> str:
    """φ's value in s0, when the view saw no assignment to it (with the set-up line that said so)."""
    initially = atom in story.initial_facts
    obj, container = english.the(str(atom.args[0])), english.the(str(atom.args[1]))
    start = f"At the start, {obj} was {'' if initially else 'not '}in {container}"
    if initially:
        line = _setup_line(story, atom, placing, times)
        start += f" (line {line})" if line else ""
    return start + ("." if changed else ", and nothing has changed that.")


def _setup_line(story: Story, atom: Atom[str], placing: Placing, times: Clock) -> int | None:
    """The line of the set-up sentence (`The cube is in box 1.`, before any event) that placed the object."""
    things = story.world.things
    for index in range(story.mark()):
        fact = story.statement(index)
        if times[index]:
            return None
        if (
            isinstance(fact, ast.Fact)
            and (things.get(fact.obj.text), things.get(fact.container.text)) == atom.args
        ):
            return placing(index)[0]
    return None
