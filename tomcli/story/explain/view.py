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

import importlib
from bisect import bisect_left, bisect_right
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Protocol, cast
from weakref import WeakKeyDictionary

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
    "I cannot explain this: the engine in use keeps no records an explanation is read from "
    "(the fast and the general engine do)."
)
EXPLAINED = (  # the answers `tomcli.story.explain.grounds` finds what they rest on
    "where something is (or was at the beginning), what is in a container, whether or who believes "
    "it is somewhere, whether someone knows where it is or knows that it is there, who is where and "
    "who sees whom"
)


class Records(Protocol):
    """What an explanation reads of the fast engine (`view`): its clock, and an atom's log down to the
    last assignment a view observed, with who missed each later one (`ViewEngine.unobserved`)."""

    @property
    def time(self) -> int: ...

    def unobserved(
        self, atom: GroundAtom, agents: Sequence[str]
    ) -> tuple[list[tuple[int, int]], tuple[int, bool] | None]: ...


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


def clock(story: Story) -> int:
    """The fast engine's `time` now (-1 on another engine): recorded after each sentence, it says
    which sentence made each action time without reading the whole history."""
    return cast("Records", story.engine).time if story.engine_name == "view" else -1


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
        return _elsewhere(story, target, placing)
    told = story.mark()
    if times is None or len(times) != told or (times and times[-1] != engine.time):
        times = clock_from_history(story)
    if (times[-1] if times else 0) != engine.time:
        return Explanation(target, (), UNAVAILABLE, available=False)

    view = tuple(dict.fromkeys(target.believers))
    unobserved, all_saw = engine.unobserved(target.atom, view)
    # The sentences of the assignments some agent of the view did not observe, newest first: one
    # sentence may make several actions (taken out, put in), and tells who missed the first.
    by_sentence: dict[int, tuple[int, list[int]]] = {}
    index = len(times)  # an older assignment's sentence is no later than a newer one's
    for time, who in unobserved:
        index = bisect_right(times, time, 0, index)
        later = by_sentence.get(index)
        by_sentence[index] = (who, [time] if later is None else [time, *later[1]])
    words = _Words(story, target)
    because: list[Because] = []
    said: list[str] = []
    if all_saw is None:
        value = target.atom in story.initial_facts
        said.append(from_the_start(story, target.atom, bool(by_sentence), placing, times))
        short = from_the_start(story, target.atom, bool(by_sentence), placing, times, lines=False)
    else:
        seen_time, value = all_saw
        index = bisect_right(times, seen_time, 0, index)  # the sentence that made it
        statement = story.statement(index)
        line, sentence = sentence_of(statement, placing(index))
        seen = words.seen(view, words.event(statement, sentence))
        reason = f"{together(view)} saw it" if view else "it happened"
        because.append(Because(line, sentence, True, reason, (seen_time,)))
        said.append(f"{seen} (line {line}).")
        short = f"{seen}."
    if by_sentence:
        why_missed = _Reasons(story, placing, engine)
        agents: dict[int, tuple[list[str], str]] = {}  # each set of agents of the view, named and listed
        for index, (who, made) in reversed(by_sentence.items()):
            missing, listed = agents.get(who) or agents.setdefault(who, _members(view, who))
            statement = story.statement(index)
            line, sentence = sentence_of(statement, placing(index))
            event = words.event(statement, sentence)
            reasons, recorded = why_missed.all(missing, index, statement)
            because.append(Because(line, sentence, False, recorded, tuple(made)))
            said.append(words.missed(missing, event, reasons, line, recorded, listed))
        short = words.missed(missing, event, reasons, listed=listed)  # the newest missed sentence's, short
    return Explanation(target, tuple(because), " ".join(said), short=short, holds=value != target.negated)


def _members(agents: Sequence[str], chosen: int) -> tuple[list[str], str]:
    """The agents a set names (bit j: `agents[j]`), in their order, and listed in English."""
    named = [agent for position, agent in enumerate(agents) if chosen >> position & 1]
    return named, english.listing(named)


# Explanations read from other engines' records, by engine name; imported when first used, as engines are.
EXPLAINERS = {"general": "tomcli.story.explain.general:explain_general"}


def _elsewhere(story: Story, target: Target, placing: Placing) -> Explanation:
    """The explanation from the records of the engine in use, if it keeps them (`EXPLAINERS`)."""
    found = EXPLAINERS.get(story.engine_name)
    if found is None:
        return Explanation(target, (), UNAVAILABLE, available=False)
    module, name = found.split(":")
    explainer: Callable[[Story, Target, Placing], Explanation] = getattr(
        importlib.import_module(module), name
    )
    return explainer(story, target, placing)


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
    on `B_i ¬In(c, x)` at the place x where c is).  The robot said it to i, so i is the listener.
    """
    target = _announced(story, formula, value)
    return None if target is None else replace(target, listener=target.believers[0])


def _announced(story: Story, formula: Formula, value: object) -> Target | None:
    if not isinstance(formula, And):
        return None
    if isinstance(formula.right, Believes):  # a reach: B_i In(x, b), x found
        return target_of(formula.right, value)
    wrong = formula.right.operand if isinstance(formula.right, Not) else None
    if not (isinstance(wrong, Believes) and isinstance(wrong.agent, str) and isinstance(formula.left, Atom)):
        return None
    from tomcli.story.questions.forms import X, solutions  # questions imports nothing of this module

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
    story: Story, question: ast.Why, last: Sequence[Grounds], placing: Placing, times: Clock | None = None
) -> Why:
    """`Why does A believe p?` (or, with no proposition, what the answer or announcement before it
    rests on, one target per object announced): the premise, then why."""
    if question.proposition is None:
        if not last:
            raise TomError(
                "there is no answer before this 'Why?' that I can explain",
                column=None,
                hint=f"'Why?' explains an answer to {EXPLAINED}; ask one of those first",
            )
        explanations = [grounds.explained(story, placing, times) for grounds in last]
        explanation = _joined(explanations)
        formula = explanation.target.formula
        for target in last[1:]:
            formula = And(formula, target.formula)
        holds = [explained.holds for explained in explanations]
        answer = all(holds) if None not in holds else story.holds(formula)  # the records say it
        return Why(formula, answer, explanation.say, explanation)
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


def explain_all(
    story: Story, grounds: Sequence[Grounds], placing: Placing, times: Clock | None
) -> Explanation:
    """What an answer rests on, explained, one after the other (`--explain`)."""
    return _joined([each.explained(story, placing, times) for each in grounds])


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
        " ".join(explanation.spoken for explanation in explanations),
    )


def _false_premise(story: Story, target: Target, placing: Placing, times: Clock | None) -> Why:
    """Say the premise is false, what the view does believe, and why."""
    from tomcli.story.questions.forms import X, solutions  # questions imports nothing of this module

    obj = str(target.atom.args[0])
    places = solutions(story, believes_chain(target.believers, in_atom(obj, X)))
    believed = english.where(target.believers, obj, places, story.world.containers, sure=bool(places))
    decisive = Target(target.believers, in_atom(obj, places[0])) if places else target
    explanation = explain(story, decisive, placing, times)
    return Why(target.formula, False, f"No. {believed} {explanation.say}", explanation)


# ------------------------------------------------------------------ the story's records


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


Outing = ast.Leave | ast.Gaze | ast.Enter  # a sentence that can take an agent out of sight
OUTINGS = (ast.Leave, ast.Gaze, ast.Enter)
_OUTING_KINDS = frozenset({*OUTINGS, ast.Together})  # the sentences that may hold an outing


class _Outings:
    """Where each agent's outings are among the story's sentences (leaving, looking away or back,
    entering: what can take it out of sight), read only as far as explanations have looked.

    Kept between explanations, one per engine (`outings`): the sentences low…high-1 have been
    read, from the first sentence asked about on; asked about a later one, it reads up to it,
    and it reads back twice as far each time it must look further back.  So explaining costs
    the missed events it names, not the sentences between them, however many agents the view
    has (the first explanation that reaches a sentence reads it once).
    """

    def __init__(self) -> None:
        self.low = self.high = 0
        self._at: dict[str, tuple[list[int], list[Outing]]] = {}  # agent -> its outings read, in order
        self._names: dict[str, str | None] = {}  # each name as written, resolved once (names repeat)

    def last(self, story: Story, agent: str, index: int) -> tuple[int, int, Outing] | None:
        """The agent's last outing before sentence `index`: its index, the index up to which it
        is the last (the agent's next outing, or as far as read), and the sentence."""
        if self.low == self.high:  # nothing read yet: start reading where asked
            self.low = self.high = index
        if index > self.high:
            self._read(story, self.high, index)
            self.high = index
        while True:
            indexes, sentences = self._at.get(agent, ([], []))
            before = bisect_left(indexes, index)
            if before:
                until = indexes[before] if before < len(indexes) else self.high
                return indexes[before - 1], until, sentences[before - 1]
            if self.low == 0:
                return None
            low = max(0, self.low - max(64, self.high - self.low))
            self._read(story, low, self.low)
            self.low = low

    def _read(self, story: Story, start: int, end: int) -> None:
        """Note every agent's outings among sentences start…end-1 (before or after those read)."""
        read: dict[str, tuple[list[int], list[Outing]]] = {}
        statement, agents, names = story.statement, story.world.agents, self._names
        for index in range(start, end):
            told = statement(index)
            if type(told) not in _OUTING_KINDS:  # most sentences: a set look-up says so fastest
                continue
            for sentence in told.statements if isinstance(told, ast.Together) else (told,):
                if isinstance(sentence, OUTINGS):
                    text = sentence.agent.text
                    if text not in names:
                        names[text] = agents.get(text)
                    agent = names[text]
                    if agent is not None:
                        indexes, sentences = read.setdefault(agent, ([], []))
                        indexes.append(index)
                        sentences.append(sentence)
        later = start >= self.high
        for agent, (indexes, sentences) in read.items():
            known, outings = self._at.get(agent, ([], []))
            self._at[agent] = (
                ([*known, *indexes], [*outings, *sentences])
                if later
                else ([*indexes, *known], [*sentences, *outings])
            )


_OUTINGS: WeakKeyDictionary[object, _Outings] = WeakKeyDictionary()  # engine -> its story's outings


def outings(story: Story, engine: Records) -> _Outings:
    """The outings read so far of the story on this engine: a story told again (taken back, re-read)
    has a new engine (`Story._begin`), so a story's outings are never read from another history."""
    known = _OUTINGS.get(engine)
    if known is None or known.high > story.mark():
        known = _OUTINGS[engine] = _Outings()
    return known


Reason = tuple[str, str, int | None]  # who missed it, what kept them from seeing it, and its line


class _Reasons:
    """Why an agent did not observe the action of a sentence, from the sentences before it.

    For one explanation: an agent that stayed out misses many sentences for one outing, found
    once, with its words and line, for all the sentences up to the agent's next outing."""

    def __init__(self, story: Story, placing: Placing, engine: Records) -> None:
        self._story, self._placing = story, placing
        self._outings = outings(story, engine)
        # agent -> its last outing found, the sentence up to which it is the last, and what it says
        # (the reason and the records' words for it, if it says why the agent was away)
        self._stays: dict[str, tuple[int, int, tuple[Reason, str] | None]] = {}
        # the agents `all` was last asked about, the sentences after and up to which their stays
        # hold (the latest outing among them, the earliest next one), and what it said of them
        self._last: tuple[Sequence[str], int, int, tuple[list[Reason], str]] | None = None

    def all(self, missing: Sequence[str], index: int, told: ast.Statement) -> tuple[list[Reason], str]:
        """Why each of `missing` did not observe the action of `told`, and as the records say it."""
        if isinstance(told, (ast.Observed, ast.Noticed)):
            reasons = [self.of(agent, index, told) for agent in missing]
            return reasons, "; ".join(map(_clause, reasons))
        last = self._last  # the same agents, still in the stays found last: the same reasons
        if last is not None and last[1] < index <= last[2] and last[0] == missing:
            return last[3]
        since, until, said = -1, index, []
        for agent in missing:
            stay = self._stays.get(agent)  # most sentences an agent missed are in the stay found last
            if stay is None or not stay[0] < index <= stay[1]:
                stay = self._stay(agent, index)
            if stay is None or stay[2] is None:  # not away: why depends on the sentence
                reasons = [self.of(agent, index, told) for agent in missing]
                return reasons, "; ".join(map(_clause, reasons))
            said.append(stay[2])
            since, until = max(since, stay[0]), stay[1] if len(said) == 1 else min(until, stay[1])
        found = (
            ([said[0][0]], said[0][1])
            if len(said) == 1
            else ([reason for reason, _ in said], "; ".join(recorded for _, recorded in said))
        )
        self._last = (missing, since, until, found)
        return found

    def of(self, agent: str, index: int, told: ast.Statement) -> Reason:
        """Why `agent` did not observe the action of `told`, the sentence told `index`-th."""
        story = self._story
        if isinstance(told, (ast.Observed, ast.Noticed)):
            named = {story.world.agents.get(name.text) for name in told.witnesses}
            seen = told.seen if isinstance(told, ast.Observed) else True
            if (agent in named) != seen:
                return agent, "did not witness it", self._placing(index)[0]
        stay = self._stay(agent, index)
        if stay is None:
            return agent, "was not there", None
        if stay[2] is None:
            return agent, f"did not see {_actor(told) or 'it'}", None
        return stay[2][0]

    def _stay(self, agent: str, index: int) -> tuple[int, int, tuple[Reason, str] | None] | None:
        """The agent's last outing before sentence `index`, as far as it is the last, and what it says."""
        stay = self._stays.get(agent)
        if stay is None or not stay[0] < index <= stay[1]:
            found = self._outings.last(self._story, agent, index)
            if found is None:
                return None
            earlier, until, sentence = found
            away = self._absence(earlier, sentence)
            reason = None if away is None else (agent, *away)
            stay = self._stays[agent] = (
                earlier,
                until,
                None if reason is None else (reason, _clause(reason)),
            )
        return stay

    def _absence(self, earlier: int, sentence: Outing) -> tuple[str, int] | None:
        """What an outing says of an agent's absence (`had left the room`) and its line, if anything."""
        if isinstance(sentence, ast.Leave):
            room = english.the(sentence.room.text) if sentence.room else "the room"
            return f"had left {room}", self._placing(earlier)[0]
        if isinstance(sentence, ast.Gaze) and sentence.away:
            return "had looked away", self._placing(earlier)[0]
        if isinstance(sentence, ast.Enter) and sentence.room is not None:
            return f"was in {english.the(sentence.room.text)}", self._placing(earlier)[0]
        return None


def _clause(reason: Reason, listener: str | None = None, lines: bool = True) -> str:
    """`Sally had left the room (line 3)`; said to Sally, `you had left the room …`."""
    agent, why, line = reason
    if listener is None and lines and line is not None:  # as the records say it: the common case
        return f"{agent} {why} (line {line})"
    said = english.clause(agent, why, listener)
    return f"{said} (line {line})" if lines and line is not None else said


def _actor(statement: ast.Statement) -> str | None:
    """Who acts in a sentence, as written (None for a narrated fact, or several agents)."""
    if isinstance(statement, ast.Observed):
        statement = statement.action
    if isinstance(statement, (ast.Put, ast.Move, ast.Remove, ast.Look, ast.Enter)):
        return statement.agent.text
    return None


Event = tuple[str | None, str, str]  # who did it (None: a fact), after "saw" (`move …`), done (`moved …`)


def event_words(
    statement: ast.Statement, atom: Atom[str], sentence: str, name: Callable[[ast.Name], str] = str
) -> tuple[str | None, str, str]:
    """The event in words: who did it (None: a fact), after "saw" (`Sally put the cube in box 1`)
    and on its own (`… put …`), its agents said by `name` (as written, by default)."""
    obj, container = (english.the(str(arg)) for arg in atom.args)
    subject, base, past = _event(statement, obj, container, sentence, name)
    return subject, _whole(subject, base), _whole(subject, past)


def _event(
    statement: ast.Statement, obj: str, container: str, sentence: str, name: Callable[[ast.Name], str]
) -> Event:
    """The event of a sentence about the atom `In(obj, container)`, its agents said by `name`."""
    if isinstance(statement, ast.Observed):
        statement = statement.action
    if isinstance(statement, ast.Put):
        done = f"put {obj} in {english.the(statement.container.text)}"
        return name(statement.agent), done, done
    if isinstance(statement, ast.Move):
        target = english.the(statement.target.text)
        return name(statement.agent), f"move {obj} to {target}", f"moved {obj} to {target}"
    if isinstance(statement, ast.Remove):  # as the sentence said it: the atom's container may be another
        if statement.container is None:
            return name(statement.agent), f"pick up {obj}", f"picked up {obj}"
        source = english.the(statement.container.text)
        return name(statement.agent), f"take {obj} out of {source}", f"took {obj} out of {source}"
    if isinstance(statement, ast.Look):
        return name(statement.agent), f"look in {container}", f"looked in {container}"
    if isinstance(statement, ast.Together) and not isinstance(statement.statements[0], ast.Enter):
        # `… puts the marble in the basket and leaves`, `While Sally is away, …`: the action is the event
        return _event(statement.statements[0], obj, container, sentence, name)
    if isinstance(statement, (ast.Enter, ast.Together)):  # open containers: entering shows them
        parts = statement.statements if isinstance(statement, ast.Together) else (statement,)
        who = english.listing(name(part.agent) for part in parts if isinstance(part, ast.Enter))
        return who, f"come in and see inside {container}", f"came in and saw inside {container}"
    if isinstance(statement, (ast.Fact, ast.Noticed)):
        return None, f"that {obj} was in {container}", f"{obj} was in {container}"
    return None, f'"{sentence}"', f'"{sentence}"'


def _whole(subject: str | None, predicate: str) -> str:
    return predicate if subject is None else f"{subject} {predicate}"


class _Words:
    """The English of one explanation: the atom's names worked out once, and every agent named as
    the listener hears it (`you` for the one an announcement was said to, if any)."""

    def __init__(self, story: Story, target: Target) -> None:
        self._agents = story.world.agents
        self._listener = target.listener
        obj, container = target.atom.args
        self._obj, self._container = english.the(str(obj)), english.the(str(container))

    def event(self, statement: ast.Statement, sentence: str) -> Event:
        return _event(statement, self._obj, self._container, sentence, self._name)

    def seen(self, view: tuple[str, ...], event: Event) -> str:
        """`Sally saw Sally put the cube in box 1` (to Sally: `You put …`), or `Anne moved …` for no view."""
        subject, base, past = event
        if not view:
            return english.capitalise(_whole(subject, past))
        if subject == "you" and view == (self._listener,):
            return f"You {past}"
        return self._sentence(f"{together(view, self._listener)} saw {_whole(subject, base)}")

    def missed(
        self,
        missing: Sequence[str],
        event: Event,
        reasons: Sequence[Reason],
        line: int | None = None,
        recorded: str = "",
        listed: str = "",
    ) -> str:
        """`Sally did not see Anne move the cube to box 2 (line 4): Sally had left the room (line 3).`;
        without a `line`, the short form: no line numbers.  `recorded` is the reasons as the records
        say them (in the third person, with lines), said as they are if there is no listener, and
        `listed` the missing listed (`Sally and Anne`), both worked out once by the caller."""
        subject, base, _past = event
        if recorded and listed and self._listener is None and line is not None:  # the common case
            return f"{listed} did not see {_whole(subject, base)} (line {line}): {recorded}."
        if listed and self._listener is None:
            who = listed
        else:
            who = english.listing([english.addressed(agent, self._listener) for agent in missing])
        heard = "; ".join(_clause(reason, self._listener, line is not None) for reason in reasons)
        at = "" if line is None else f" (line {line})"
        return self._sentence(f"{who} did not see {_whole(subject, base)}{at}: {heard}.")

    def _name(self, name: ast.Name) -> str:
        """An agent as its sentence wrote it, or `you`."""
        if self._listener is not None and self._agents.get(name.text) == self._listener:
            return "you"
        return name.text

    def _sentence(self, text: str) -> str:
        """Said to a listener, a sentence may start with `you`."""
        return text if self._listener is None else english.capitalise(text)


def together(view: Sequence[str], listener: str | None = None) -> str:
    """`Sally`, `Sally and Anne both`, `A, B and C all` (the listener among them: `you`)."""
    named = view if listener is None else [english.addressed(agent, listener) for agent in view]
    if len(named) <= 1:
        return english.listing(named)
    return f"{english.listing(named)} {'both' if len(named) == 2 else 'all'}"


def from_the_start(
    story: Story, atom: Atom[str], changed: bool, placing: Placing, times: Clock, *, lines: bool = True
) -> str:
    """φ's value in s0, when the view saw no assignment to it (with the set-up line that said so)."""
    initially = atom in story.initial_facts
    obj, container = english.the(str(atom.args[0])), english.the(str(atom.args[1]))
    start = f"At the start, {obj} was {'' if initially else 'not '}in {container}"
    if initially and lines:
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
