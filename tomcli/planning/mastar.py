"""mA* domains (Baral et al. 2015), as EFP and its successor deep write them, solved by tomcli.

A domain names its fluents, actions and agents, when each action can be done (`executable a if
φ`), what it does (`a causes l if φ`, `a determines f`, `a announces φ`) and who sees it
(`i observes a if φ`: fully; `i aware_of a if φ`: that it happened, not its outcome; otherwise
not at all), the initial state (`initially` literals for the actual world, `initially C([…], ψ)`
for what is common knowledge) and the goal (`goal φ`, every one of them).  Formulas are
literals (`f`, `-f`), `B(i, φ)`, `C([i, j], φ)`, `φ | ψ`, `φ, ψ` (and) and parentheses.

The initial state is the finitary S5 one of EFP: the worlds are the valuations that satisfy the
common knowledge, and an agent tells two apart exactly when they differ on a fluent it is
commonly known to know (`C([…], B(i, f) | B(i, -f))`).  Each action compiles to an event model
with edge conditions (`tomcli.logic.engines.general.event_models`): who observes it is decided in
each world.  `solve` is breadth-first search over the resulting states, bisimilar states merged
(each a product of small factors where the fluents fall into groups that nothing links: `groups`);
the plan it finds is replayed from the initial state before it is given (`Solution.replayed`).
"""

from __future__ import annotations

import re
import time
from collections import deque
from collections.abc import Callable, Hashable, Iterable, Iterator
from dataclasses import dataclass, field
from functools import cache, partial
from itertools import product as valuations
from pathlib import Path
from typing import Any, Protocol

from tomcli.errors import TomError
from tomcli.logic.engines.general.compact import (
    FULL,
    NONE,
    PARTIAL,
    Colours,
    Compact,
    Happening,
    contract,
    idle,
    update,
)
from tomcli.logic.engines.general.event_models import Event, EventModel, product
from tomcli.logic.engines.general.factored import Factors, Store
from tomcli.logic.formulas import Atom
from tomcli.logic.models import EpistemicModel, EpistemicState, Label, World

# ---------------------------------------------------------------------- formulas


@dataclass(frozen=True)
class Lit:
    fluent: str
    positive: bool = True


@dataclass(frozen=True)
class Neg:
    operand: Formula


@dataclass(frozen=True)
class All:
    operands: tuple[Formula, ...]


@dataclass(frozen=True)
class Any_:
    operands: tuple[Formula, ...]


@dataclass(frozen=True)
class B:
    agent: str
    operand: Formula


@dataclass(frozen=True)
class C:
    agents: tuple[str, ...]
    operand: Formula


Formula = Lit | Neg | All | Any_ | B | C
TRUE = All(())


@cache
def atom(fluent: str) -> Atom[str]:
    """The engine's atom for a fluent, made once: the replay reads it in every world."""
    return Atom(fluent, ())


def holds(model: EpistemicModel, world: World, formula: Formula) -> bool:
    """`(M, w) ⊨ φ`; `C(G, φ)`: φ in every world reachable in one or more steps of G's relations."""
    match formula:
        case Lit(fluent, positive):
            return (atom(fluent) in model.labels[world]) == positive
        case Neg(operand):
            return not holds(model, world, operand)
        case All(operands):
            return all(holds(model, world, f) for f in operands)
        case Any_(operands):
            return any(holds(model, world, f) for f in operands)
        case B(agent, operand):
            return all(holds(model, v, operand) for v in model.successors(world, agent))
        case C(agents, operand):
            return all(holds(model, v, operand) for v in _reachable(model, world, agents))
    raise TypeError(f"not a formula: {formula!r}")


def _reachable(model: EpistemicModel, world: World, agents: tuple[str, ...]) -> set[World]:
    """The worlds reachable in one or more steps; a successor list many worlds share is read once."""
    seen: set[World] = set()
    read: set[tuple[str, int]] = set()
    kept = []  # the lists whose ids are in `read`: alive until the end, so no id is reused
    frontier = [world]
    while frontier:
        w = frontier.pop()
        for agent in agents:
            successors = model.successors(w, agent)
            if (agent, id(successors)) in read:
                continue
            read.add((agent, id(successors)))
            kept.append(successors)
            for v in successors:
                if v not in seen:
                    seen.add(v)
                    frontier.append(v)
    return seen


def propositional(formula: Formula) -> bool:
    match formula:
        case Lit():
            return True
        case Neg(operand):
            return propositional(operand)
        case All(operands) | Any_(operands):
            return all(propositional(f) for f in operands)
    return False


def valued(formula: Formula, valuation: dict[str, bool]) -> bool:
    """A propositional formula's value under a valuation of the fluents."""
    match formula:
        case Lit(fluent, positive):
            return valuation[fluent] == positive
        case Neg(operand):
            return not valued(operand, valuation)
        case All(operands):
            return all(valued(f, valuation) for f in operands)
        case Any_(operands):
            return any(valued(f, valuation) for f in operands)
    raise TypeError(f"not propositional: {formula!r}")


# ---------------------------------------------------------------------- reading

_TOKEN = re.compile(r"\s*(?:(?P<name>[A-Za-z0-9_]+)|(?P<sym>[(),\[\]|;\-]))")


class _Tokens:
    """The tokens of one statement, read left to right."""

    def __init__(self, text: str, line: int) -> None:
        self.line, self.items, self.at = line, [], 0
        position = 0
        while position < len(text):
            found = _TOKEN.match(text, position)
            if found is None or found.end() == position:
                if text[position:].strip():
                    raise self.error(f"unexpected character {text[position:].strip()[0]!r}")
                break
            self.items.append(found["name"] or found["sym"])
            position = found.end()

    def peek(self) -> str | None:
        return self.items[self.at] if self.at < len(self.items) else None

    def take(self, expected: str | None = None) -> str:
        token = self.peek()
        if token is None or (expected is not None and token != expected):
            raise self.error(f"expected {expected or 'more'}, found {token or 'the end of the statement'}")
        self.at += 1
        return token

    def done(self) -> bool:
        return self.at >= len(self.items)

    def error(self, message: str) -> TomError:
        return TomError(
            message, line=self.line, column=None, hint="see the mA* grammar in docs/guide/planning.md"
        )


def _formula(tokens: _Tokens) -> Formula:
    """φ | ψ | …, each a conjunction `a, b` only inside parentheses (a statement's commas are its own)."""
    parts = [_unary(tokens)]
    while tokens.peek() == "|":
        tokens.take("|")
        parts.append(_unary(tokens))
    return parts[0] if len(parts) == 1 else Any_(tuple(parts))


def _unary(tokens: _Tokens) -> Formula:
    token = tokens.take()
    if token == "-":
        return Neg(_unary(tokens))
    if token == "(":
        parts = [_formula(tokens)]
        while tokens.peek() == ",":
            tokens.take(",")
            parts.append(_formula(tokens))
        tokens.take(")")
        return parts[0] if len(parts) == 1 else All(tuple(parts))
    if token == "B" and tokens.peek() == "(":
        tokens.take("(")
        agent = tokens.take()
        tokens.take(",")
        operand = _formulas(tokens, ")")  # `B(a, φ, ψ)`: a believes both
        tokens.take(")")
        return B(agent, operand)
    if token == "C" and tokens.peek() == "(":
        tokens.take("(")
        tokens.take("[")
        agents = [tokens.take()]
        while tokens.peek() == ",":
            tokens.take(",")
            agents.append(tokens.take())
        tokens.take("]")
        tokens.take(",")
        operand = _formulas(tokens, ")")
        tokens.take(")")
        return C(tuple(agents), operand)
    if not re.fullmatch(r"[A-Za-z0-9_]+", token):
        raise tokens.error(f"expected a fluent, B(…) or C(…), found {token!r}")
    return Lit(token)


def _formulas(tokens: _Tokens, end: str | None = None) -> Formula:
    """`φ, ψ, …` up to `end` (or the statement's end): their conjunction."""
    parts = [_formula(tokens)]
    while tokens.peek() == ",":
        tokens.take(",")
        parts.append(_formula(tokens))
    return parts[0] if len(parts) == 1 else All(tuple(parts))


def _literal(formula: Formula) -> Lit:
    if isinstance(formula, Lit):
        return formula
    if isinstance(formula, Neg) and isinstance(formula.operand, Lit):
        return Lit(formula.operand.fluent, not formula.operand.positive)
    raise TypeError(formula)


@dataclass
class Action:
    """What the domain says of one action."""

    name: str
    executable: Formula = TRUE
    effects: list[tuple[tuple[Lit, ...], Formula]] = field(default_factory=list)  # `causes … if …`
    senses: Formula | None = None  # `determines f`
    announces: Formula | None = None
    full: dict[str, list[Formula]] = field(default_factory=dict)  # agent -> `observes if` conditions
    partial: dict[str, list[Formula]] = field(default_factory=dict)  # agent -> `aware_of if` conditions


@dataclass
class Domain:
    """An mA* domain and problem, as read."""

    source: str
    fluents: list[str] = field(default_factory=list)
    agents: list[str] = field(default_factory=list)
    actions: dict[str, Action] = field(default_factory=dict)
    actual: list[Lit] = field(default_factory=list)  # `initially` literals
    common: list[Formula] = field(default_factory=list)  # `initially C(…)`
    goals: list[Formula] = field(default_factory=list)

    def action(self, name: str, tokens: _Tokens) -> Action:
        if name not in self.actions:
            raise tokens.error(f"no action called {name!r} was declared")
        return self.actions[name]


def read_domain(text: str, source: str = "<domain>") -> Domain:
    """The domain a file says; raises `TomError` (with its line) for what it cannot read."""
    domain = Domain(source)
    for line, statement in _statements(text):
        try:
            _statement(domain, _Tokens(statement, line))
        except TomError as error:
            raise error.at(source, line, statement) from None
    if not domain.goals:
        raise TomError(
            "the domain states no goal", column=None, source=source, hint="an mA* problem ends with 'goal φ;'"
        )
    return domain


def _statements(text: str) -> Iterator[tuple[int, str]]:
    """Each `;`-ended statement, comments (`%` to the end of a line) left out, with its first line."""
    buffer, first = "", 0
    for number, raw in enumerate(text.splitlines(), start=1):
        code = raw.split("%", 1)[0]
        while ";" in code:
            part, code = code.split(";", 1)
            if (buffer + part).strip():
                yield first or number, buffer + part
            buffer, first = "", 0
        if code.strip():
            first = first or number
            buffer += " " + code
    if buffer.strip():
        yield first, buffer


def _names(tokens: _Tokens) -> list[str]:
    names = [tokens.take()]
    while tokens.peek() == ",":
        tokens.take(",")
        names.append(tokens.take())
    return names


def _condition(tokens: _Tokens) -> Formula:
    if tokens.done():
        return TRUE
    tokens.take("if")
    return _formulas(tokens)


def _statement(domain: Domain, tokens: _Tokens) -> None:
    head = tokens.take()
    if head == "fluent":
        # CC names one twice in the same statement: each fluent is one fluent, however often named.
        domain.fluents += [name for name in dict.fromkeys(_names(tokens)) if name not in domain.fluents]
    elif head == "action":
        domain.actions.update((name, Action(name)) for name in _names(tokens))
    elif head == "agent":
        domain.agents += _names(tokens)
    elif head == "executable":
        action = domain.action(tokens.take(), tokens)
        action.executable = _condition(tokens)
    elif head == "initially":
        formula = _formulas(tokens)
        for part in formula.operands if isinstance(formula, All) else (formula,):
            if isinstance(part, C):
                domain.common.append(part)
            else:
                try:
                    domain.actual.append(_literal(part))
                except TypeError:
                    raise tokens.error("an 'initially' that is no C(…) lists literals only") from None
    elif head == "goal":
        domain.goals.append(_formulas(tokens))
    elif head in domain.agents:
        kind = tokens.take()
        if kind not in ("observes", "aware_of"):
            raise tokens.error(f"expected 'observes' or 'aware_of' after the agent {head}, found {kind!r}")
        action = domain.action(tokens.take(), tokens)
        conditions = action.full if kind == "observes" else action.partial
        conditions.setdefault(head, []).append(_condition(tokens))
    elif head in domain.actions:
        _effect(domain.actions[head], tokens)
    else:
        raise tokens.error(
            f"{head!r} opens no statement: not a keyword, an agent or an action declared so far"
        )
    if not tokens.done():
        raise tokens.error(f"unexpected {tokens.peek()!r} at the end of the statement")


def _effect(action: Action, tokens: _Tokens) -> None:
    kind = tokens.take()
    if kind == "causes":
        literals = [_literal(_formula(tokens))]
        while tokens.peek() == ",":
            tokens.take(",")
            literals.append(_literal(_formula(tokens)))
        action.effects.append((tuple(literals), _condition(tokens)))
    elif kind == "determines":
        action.senses = _formula(tokens)
        _condition(tokens)
    elif kind == "announces":
        action.announces = _formula(tokens)
        _condition(tokens)
    else:
        raise tokens.error(f"expected 'causes', 'determines' or 'announces', found {kind!r}")


# ---------------------------------------------------------------------- the initial state


@dataclass(frozen=True)
class _Start:
    """EFP's initial worlds: valuations, the actual one first, and each agent's classes of worlds
    it cannot tell apart (each world's class, and the classes' members)."""

    worlds: list[dict[str, bool]]
    classes: dict[str, tuple[list[int], list[list[int]]]]


def _start(domain: Domain) -> _Start:
    """The valuations of the common knowledge, told apart by who commonly knows what."""
    agents = tuple(domain.agents)
    facts: list[Formula] = []
    knows: dict[str, set[str]] = {agent: set() for agent in agents}
    for constraint in domain.common:
        assert isinstance(constraint, C)
        if set(constraint.agents) != set(agents):
            raise _unread(domain, f"common knowledge among some agents only is not read: {constraint}")
        known = _knowing_whether(constraint.operand)
        if known is not None:
            knows[known[0]].add(known[1])
        elif propositional(constraint.operand):
            facts.append(constraint.operand)
        else:
            raise _unread(domain, f"this initial condition is not read: {constraint}")
    fixed = {
        lit.fluent: lit.positive for fact in facts if isinstance(fact, Lit | Neg) for lit in [_literal(fact)]
    }
    # The actual world: as `initially` says, and where it says nothing, as common knowledge has it.
    actual = {**fixed, **{lit.fluent: lit.positive for lit in domain.actual}}
    missing = [f for f in domain.fluents if f not in actual]
    if missing:
        raise _unread(domain, f"'initially' leaves {', '.join(missing)} unsaid in the actual world")
    free = [f for f in domain.fluents if f not in fixed]
    worlds: list[dict[str, bool]] = []
    for values in valuations((True, False), repeat=len(free)):
        valuation = {**fixed, **dict(zip(free, values, strict=True))}
        if all(valued(fact, valuation) for fact in facts):
            worlds.append(valuation)
    if actual not in worlds:
        raise _unread(domain, "the actual world of 'initially' breaks its own common knowledge")
    worlds.remove(actual)
    worlds.insert(0, actual)
    classes = {}
    for agent in agents:
        known_fluents = sorted(knows[agent])
        number: dict[tuple[bool, ...], int] = {}
        own = [number.setdefault(tuple(w[f] for f in known_fluents), len(number)) for w in worlds]
        members: list[list[int]] = [[] for _ in number]
        for w, k in enumerate(own):
            members[k].append(w)
        classes[agent] = (own, members)
    return _Start(worlds, classes)


def initial_state(domain: Domain) -> EpistemicState:
    """EFP's finitary S5 initial state (actual world 0); the worlds of a class share one list."""
    start = _start(domain)
    index = {
        (agent, w): members[k] for agent, (own, members) in start.classes.items() for w, k in enumerate(own)
    }
    labels = {
        w: frozenset(atom(f) for f, value in valuation.items() if value)
        for w, valuation in enumerate(start.worlds)
    }
    worlds = tuple(range(len(start.worlds)))
    return EpistemicState(EpistemicModel.indexed(worlds, domain.agents, labels, index), 0)


def _unread(domain: Domain, message: str) -> TomError:
    """An initial state the reader cannot build, placed in its file."""
    return TomError(
        message, column=None, source=domain.source, hint="EFP's finitary S5 initial states are read"
    )


def _knowing_whether(formula: Formula) -> tuple[str, str] | None:
    """`B(i, f) | B(i, -f)` (either way round): i knows whether f; its agent and fluent."""
    if not (isinstance(formula, Any_) and len(formula.operands) == 2):
        return None
    found = set()
    for part in formula.operands:
        if not isinstance(part, B):
            return None
        try:
            lit = _literal(part.operand)
        except TypeError:
            return None
        found.add((part.agent, lit.fluent, lit.positive))
    (agent, fluent, _), (other, same, _) = sorted(found) if len(found) == 2 else (("", "", 1), ("-", "", 0))
    return (agent, fluent) if agent == other and fluent == same else None


# ---------------------------------------------------------------------- fluents that nothing links


def fluents_of(formula: Formula) -> set[str]:
    """The fluents a formula names."""
    match formula:
        case Lit(fluent):
            return {fluent}
        case Neg(operand) | B(_, operand) | C(_, operand):
            return fluents_of(operand)
        case All(operands) | Any_(operands):
            return set().union(*map(fluents_of, operands))
    raise TypeError(f"not a formula: {formula!r}")


def _read(action: Action) -> list[Formula]:
    """What the action's events read in each world: its effects' conditions, and what it senses or
    announces."""
    told = action.senses if action.senses is not None else action.announces
    return [condition for _, condition in action.effects] + ([told] if told is not None else [])


def touched(action: Action) -> set[str]:
    """The fluents the action's events read or write in each world."""
    written = {lit.fluent for literals, _ in action.effects for lit in literals}
    return written.union(*map(fluents_of, _read(action)))


def _constrained(constraint: Formula) -> set[str]:
    """The fluents an `initially C(…)` ties together: one, for who knows whether it; all it names,
    for a fact."""
    operand = constraint.operand if isinstance(constraint, C) else constraint
    known = _knowing_whether(operand)
    return {known[1]} if known is not None else fluents_of(operand)


def groups(domain: Domain) -> list[list[str]]:
    """The fluents split into groups that no action and no initial fact links, in the order declared.

    Each action's events read and write one group (`touched`), and the initial state is the
    product of one model per group (`parts`), so the search's states are products too
    (`tomcli.logic.engines.general.factored`).  Where an action's events read a belief in each
    world, or the initial state is not one that `_start` reads fluent by fluent, all fluents are
    one group.
    """
    whole = [list(domain.fluents)]
    declared = set(domain.fluents)
    if not all(propositional(f) for action in domain.actions.values() for f in _read(action)):
        return whole
    for constraint in domain.common:
        operand = constraint.operand if isinstance(constraint, C) else constraint
        if _knowing_whether(operand) is None and not propositional(operand):
            return whole
    constrained = [_constrained(constraint) for constraint in domain.common]
    if not all(names <= declared for names in constrained) or any(
        lit.fluent not in declared for lit in domain.actual
    ):
        return whole  # `_start` refuses it, as a whole
    # A fluent that is not declared is false, and stays so: it links nothing.
    links = [touched(action) & declared for action in domain.actions.values()] + constrained
    group = {fluent: frozenset([fluent]) for fluent in domain.fluents}
    for link in links:
        merged = frozenset().union(*(group[fluent] for fluent in link))
        group.update(dict.fromkeys(merged, merged))
    return [[f for f in domain.fluents if f in members] for members in dict.fromkeys(group.values())]


def parts(domain: Domain, fluents: list[list[str]]) -> list[Domain]:
    """The domain's initial state on each group of fluents: its literals and common knowledge
    (what names no fluent goes with the first group)."""
    constrained = [_constrained(c) for c in domain.common]
    found = []
    for number, group in enumerate(fluents):
        names = set(group)
        common = [
            c for c, on in zip(domain.common, constrained, strict=True) if (on <= names if on else not number)
        ]
        actual = [lit for lit in domain.actual if lit.fluent in names]
        found.append(Domain(domain.source, list(group), domain.agents, {}, actual, common, domain.goals))
    return found


# ---------------------------------------------------------------------- actions as event models


def event_model(domain: Domain, action: Action, state: EpistemicState) -> EventModel:
    """The action as an event model on this state's worlds: its events, then ε (nothing happened)."""
    model = state.model

    def unchanged(world: World) -> Label:
        return model.labels[world]

    def caused(world: World) -> Label:
        label = set(model.labels[world])
        for literals, condition in action.effects:
            if holds(model, world, condition):
                for lit in literals:
                    (label.add if lit.positive else label.discard)(atom(lit.fluent))
        return frozenset(label)

    told = action.senses if action.senses is not None else action.announces
    events: tuple[Event, ...]
    if told is not None:
        truth = {w: holds(model, w, told) for w in model.worlds}
        events = (
            Event(f"{action.name}+", truth.__getitem__, unchanged),
            Event(f"{action.name}-", lambda w: not truth[w], unchanged),
        )
    else:
        events = (Event(action.name, lambda w: True, caused),)
    nothing = len(events)
    happened = tuple(range(nothing))

    # mA* decides who observes in the actual world (its frame of reference), as Definition 3 does;
    # the event model could decide it in each world (an edge condition), which mA* does not.
    observing = {agent: _observing(model, state.actual, action, agent) for agent in model.agents}

    def seen(agent: str, world: World, event: int) -> tuple[int, ...]:
        if event == nothing:
            return (nothing,)
        how = observing[agent]
        if how == FULL:
            return (event,)
        return happened if how == PARTIAL else (nothing,)

    designated = (0,) if action.announces is not None else happened
    return EventModel((*events, Event("ε", lambda w: True, unchanged)), designated, seen)


def _observing(model: EpistemicModel, world: World, action: Action, agent: str) -> str:
    if any(holds(model, world, c) for c in action.full.get(agent, ())):
        return FULL
    if any(holds(model, world, c) for c in action.partial.get(agent, ())):
        return PARTIAL
    return NONE


def executable(action: Action, state: EpistemicState) -> bool:
    return holds(state.model, state.actual, action.executable)


def apply(
    domain: Domain, action: Action, state: EpistemicState, contracted: bool = True
) -> EpistemicState | None:
    """The state after the action, or None if it cannot be done there."""
    if not executable(action, state):
        return None
    return product(state, event_model(domain, action, state), contracted)


def achieved(domain: Domain, state: EpistemicState) -> bool:
    return all(holds(state.model, state.actual, goal) for goal in domain.goals)


# ---------------------------------------------------------------------- the search's compact states

Test = Callable[[Compact, int], bool]  # a formula, at one world of a compact state


Observing = tuple[str, ...]  # how each agent observes an action: `FULL`, `PARTIAL` or `NONE`


@dataclass(frozen=True)
class Move:
    """One action on compact states: where it can be done (at world 0), how each agent observes it
    there, and its event model laid out on a state's worlds, given how it is observed."""

    executable: Test
    observers: Callable[[Compact], Observing]
    event: Callable[[Compact, Observing], Happening]

    def happening(self, state: Compact) -> Happening:
        return self.event(state, self.observers(state))


class Compiled:
    """The domain on compact states (`tomcli.logic.engines.general.compact`): fluents as bits of a
    world's label, agents as numbers, formulas as tests, actions as `Move`s.  It means what
    `holds`, `initial_state` and `event_model` mean, on states that are cheaper to make and compare."""

    def __init__(self, domain: Domain) -> None:
        self.domain = domain
        self.bits = {fluent: 1 << i for i, fluent in enumerate(domain.fluents)}
        self.agents = {agent: i for i, agent in enumerate(domain.agents)}
        self.goals = [self.test(goal) for goal in domain.goals]
        self.moves = [(name, self._move(action)) for name, action in domain.actions.items()]

    def initial(self, part: Domain | None = None) -> Compact:
        """`initial_state`, compact: one successor set per class; on one group of fluents only, if
        given the domain's part for it (`parts`)."""
        start = _start(part or self.domain)
        labels = tuple(sum(self.bits[f] for f, value in w.items() if value) for w in start.worlds)
        classes = [start.classes[agent] for agent in self.domain.agents]
        points = tuple(tuple(own) for own, _ in classes)
        sets = tuple(tuple(tuple(members) for members in sets) for _, sets in classes)
        return Compact(labels, points, sets)

    def achieved(self, state: Compact) -> bool:
        return all(goal(state, 0) for goal in self.goals)

    def test(self, formula: Formula) -> Test:
        """`holds`, compiled.  An agent the domain does not declare considers nothing (so believes
        everything), and a fluent it does not declare is false, as in `holds`."""
        match formula:
            case Lit(fluent, positive):
                bit = self.bits.get(fluent, 0)
                return lambda m, w: bool(m.labels[w] & bit) == positive
            case Neg(operand):
                inner = self.test(operand)
                return lambda m, w: not inner(m, w)
            case All(operands):
                parts = [self.test(f) for f in operands]
                return lambda m, w: all(part(m, w) for part in parts)
            case Any_(operands):
                parts = [self.test(f) for f in operands]
                return lambda m, w: any(part(m, w) for part in parts)
            case B(agent, operand):
                number = self.agents.get(agent)
                if number is None:
                    return lambda m, w: True
                if propositional(operand):  # read by label: a large class at the speed of a map
                    by_label = _ByLabel(self._on_label(operand))
                    return lambda m, w: all(
                        map(
                            by_label.__getitem__,
                            map(m.labels.__getitem__, m.sets[number][m.points[number][w]]),
                        )
                    )
                inner = self.test(operand)
                return lambda m, w: all(inner(m, v) for v in m.sets[number][m.points[number][w]])
            case C(agents, operand):
                numbers = [self.agents[a] for a in agents if a in self.agents]
                if propositional(operand):
                    by_label = _ByLabel(self._on_label(operand))
                    return lambda m, w: all(
                        map(
                            by_label.__getitem__, map(m.labels.__getitem__, _compact_reachable(m, w, numbers))
                        )
                    )
                inner = self.test(operand)
                return lambda m, w: all(inner(m, v) for v in _compact_reachable(m, w, numbers))
        raise TypeError(f"not a formula: {formula!r}")

    def _on_label(self, formula: Formula) -> Callable[[int], bool]:
        """A propositional formula as a test of a world's label."""
        match formula:
            case Lit(fluent, positive):
                bit = self.bits.get(fluent, 0)
                return lambda label: bool(label & bit) == positive
            case Neg(operand):
                inner = self._on_label(operand)
                return lambda label: not inner(label)
            case All(operands):
                parts = [self._on_label(f) for f in operands]
                return lambda label: all(part(label) for part in parts)
            case Any_(operands):
                parts = [self._on_label(f) for f in operands]
                return lambda label: any(part(label) for part in parts)
        raise TypeError(f"not propositional: {formula!r}")

    def _tests(self, formulas: list[Formula] | tuple[()]) -> list[Test]:
        return [self.test(f) for f in formulas]

    def _everywhere(self, formula: Formula) -> Callable[[Compact], list[bool]]:
        """The formula's value in each world of a state; where it is propositional, a function of the
        label, each label worked out once for the whole search."""
        if propositional(formula):
            by_label = _ByLabel(self._on_label(formula))
            return lambda m: list(map(by_label.__getitem__, m.labels))
        test = self.test(formula)
        return lambda m: [test(m, w) for w in range(m.size)]

    def _move(self, action: Action) -> Move:
        told = action.senses if action.senses is not None else action.announces
        observing = [
            (self._tests(action.full.get(agent, ())), self._tests(action.partial.get(agent, ())))
            for agent in self.domain.agents
        ]

        def observers(m: Compact) -> Observing:
            """Decided at the actual world, as `event_model` does."""
            return tuple(
                FULL if any(t(m, 0) for t in full) else PARTIAL if any(t(m, 0) for t in partial) else NONE
                for full, partial in observing
            )

        if told is not None:
            truth = self._everywhere(told)
            designated = (0,) if action.announces is not None else (0, 1)

            def told_happening(m: Compact, seen: Observing) -> Happening:
                values = truth(m)
                return Happening((values, [not v for v in values]), (m.labels, m.labels), designated, seen)

            return Move(self.test(action.executable), observers, told_happening)
        caused = self._caused(action)

        def ontic_happening(m: Compact, seen: Observing) -> Happening:
            return Happening(([True] * m.size,), (caused(m),), (0,), seen)

        return Move(self.test(action.executable), observers, ontic_happening)

    def _caused(self, action: Action) -> Callable[[Compact], list[int]]:
        """Each world's label after the action's `causes` (conditions read in the old state, the
        literals set in the order written)."""
        bit = self.bits.get
        changes = [[(bit(lit.fluent, 0), lit.positive) for lit in literals] for literals, _ in action.effects]

        def changed(label: int, applying: list[bool]) -> int:
            for applies, literals in zip(applying, changes, strict=True):
                if applies:
                    for bit, positive in literals:
                        label = label | bit if positive else label & ~bit
            return label

        conditions = [condition for _, condition in action.effects]
        if all(propositional(condition) for condition in conditions):
            tests = [self._on_label(condition) for condition in conditions]
            by_label = _ByLabel(lambda label: changed(label, [test(label) for test in tests]))
            return lambda m: list(map(by_label.__getitem__, m.labels))
        where = [self._everywhere(condition) for condition in conditions]

        def caused(m: Compact) -> list[int]:
            applying = list(zip(*(w(m) for w in where), strict=True)) or [()] * m.size
            return [changed(label, list(a)) for label, a in zip(m.labels, applying, strict=True)]

        return caused


class _ByLabel(dict[int, Any]):
    """A function of a world's label, worked out once for each label."""

    def __init__(self, compute: Callable[[int], Any]) -> None:
        super().__init__()
        self.compute = compute

    def __missing__(self, label: int) -> Any:
        value = self[label] = self.compute(label)
        return value


def _on_every_label(test: Callable[[int], bool], model: Compact, worlds: Iterable[int]) -> bool:
    """Does the test hold of every one of the worlds' labels?"""
    return all(map(test, map(model.labels.__getitem__, worlds)))


def _compact_reachable(model: Compact, world: int, agents: list[int]) -> set[int]:
    """The worlds reachable from `world` in one or more steps of the agents' relations; a successor
    set many worlds share is read once."""
    seen: set[int] = set()
    read: list[set[int]] = [set() for _ in agents]
    frontier = [world]
    while frontier:
        w = frontier.pop()
        for agent, done in zip(agents, read, strict=True):
            k = model.points[agent][w]
            if k not in done:
                done.add(k)
                new = set(model.sets[agent][k]) - seen
                seen |= new
                frontier += new
    return seen


# ---------------------------------------------------------------------- planning


@dataclass(frozen=True)
class Solution:
    """What breadth-first search found for one problem."""

    source: str
    solved: bool
    plan: tuple[str, ...]
    seconds: float
    explored: int
    replayed: bool
    limit: str | None = None
    cost: int | None = None  # what the plan costs, where actions cost more than one each

    def to_json(self) -> dict:
        """The record `tom plan FILE --json` prints: the issue's shape."""
        return {
            "file": self.source,
            "solved": self.solved,
            "length": len(self.plan),
            "cost": len(self.plan) if self.cost is None else self.cost,
            "plan": list(self.plan),
            "seconds": round(self.seconds, 3),
            "explored": self.explored,
            "replayed": self.replayed,
            **({} if self.solved else {"reason": self.limit}),
        }


DOMAIN_STEPS = 12  # the longest plan looked for, by default
DOMAIN_STATES = 200_000  # the most states a search keeps before it gives up


class _Space(Protocol):
    """The states a breadth-first search goes through: each with a key that two states share only
    if they are bisimilar, and (the search's states being canonical) always when they are."""

    names: list[str]  # the actions, in the order they are tried

    def start(self) -> tuple[Hashable, Any]: ...

    def after(self, state: Any, move: int) -> tuple[Hashable, Any] | None: ...

    def achieved(self, state: Any) -> bool: ...


class _Whole:
    """Each state one compact model, kept as its contraction."""

    def __init__(self, compiled: Compiled) -> None:
        self.compiled = compiled
        self.names = [name for name, _ in compiled.moves]
        self.colours: Colours = {}

    def start(self) -> tuple[Hashable, Compact]:
        return contract(self.compiled.initial(), self.colours)

    def after(self, state: Compact, move: int) -> tuple[Hashable, Compact] | None:
        _, action = self.compiled.moves[move]
        if not action.executable(state, 0):
            return None
        happening = action.happening(state)
        if idle(state, happening):  # the state itself, up to bisimulation: seen already
            return None
        product = update(state, happening)
        return None if product is None else contract(product, self.colours)

    def achieved(self, state: Compact) -> bool:
        return self.compiled.achieved(state)


class _Factored:
    """Each state a product of factors, one per group of fluents (`groups`), kept as the tuple of
    their numbers: an action updates its own group's factor, and a formula is read on the product
    of the factors of the groups it names (`tomcli.logic.engines.general.factored`)."""

    def __init__(self, compiled: Compiled, split: list[list[str]]) -> None:
        domain = compiled.domain
        self.compiled, self.split = compiled, split
        self.names = [name for name, _ in compiled.moves]
        self.store = Store(len(domain.agents))
        self.group = {fluent: number for number, group in enumerate(split) for fluent in group}
        self.goals = [
            (test, self.about(goal)) for test, goal in zip(compiled.goals, domain.goals, strict=True)
        ]
        self.actions = []  # each move, the groups its executability names, its group, who observes it
        for name, move in compiled.moves:
            action = domain.actions[name]
            conditions = [c for both in (action.full, action.partial) for cs in both.values() for c in cs]
            own = {self.group[f] for f in touched(action) if f in self.group}
            self.actions.append(
                (move, self.about(action.executable), min(own, default=0), self.about(*conditions))
            )
        self.values: dict[tuple[Hashable, Factors], Any] = {}

    def about(self, *formulas: Formula) -> tuple[int, ...]:
        """The groups whose fluents the formulas name."""
        return tuple(
            sorted({self.group[f] for formula in formulas for f in fluents_of(formula) if f in self.group})
        )

    def _value(
        self, which: Hashable, state: Factors, groups: tuple[int, ...], of: Callable[[Compact], Any]
    ) -> Any:
        """`of` (a formula's value, or what depends on one) read on the factors of `groups`, once
        for each such tuple of factors."""
        kept = self.store.kept(state, groups)
        found = self.values.get((which, kept), self)
        if found is self:
            found = self.values[which, kept] = of(self.store.expanded(kept))
        return found

    def holds(self, state: Factors, formula: Formula) -> bool:
        """`holds` at the state's actual world, read on the factors of the groups the formula names."""
        test = partial(_at_actual, self.compiled.test(formula))
        return bool(self._value(formula, state, self.about(formula), test))

    def start(self) -> tuple[Hashable, Factors]:
        try:
            initial = [self.compiled.initial(part) for part in parts(self.compiled.domain, self.split)]
        except TomError:
            _start(self.compiled.domain)  # refused as a whole, with all that is wrong with it named
            raise
        state = tuple(self.store.number(model) for model in initial)
        return state, state

    def after(self, state: Factors, move: int) -> tuple[Hashable, Factors] | None:
        compiled, executable, group, observed = self.actions[move]
        if not self._value(("can", move), state, executable, partial(_at_actual, compiled.executable)):
            return None
        seen = self._value(("seen", move), state, observed, compiled.observers)
        factor = self.store.updated(state[group], (move, seen), lambda m: compiled.event(m, seen))
        if factor is None:
            return None
        after = (*state[:group], factor, *state[group + 1 :])
        return after, after

    def achieved(self, state: Factors) -> bool:
        return all(
            self._value(("goal", number), state, groups, partial(_at_actual, test))
            for number, (test, groups) in enumerate(self.goals)
        )


def _at_actual(test: Test, state: Compact) -> bool:
    return test(state, 0)


def space(domain: Domain) -> _Whole | _Factored:
    """The search's states for the domain: products of factors where its fluents fall into groups
    that nothing links, one compact model each otherwise."""
    compiled = Compiled(domain)
    split = groups(domain)
    return _Factored(compiled, split) if len(split) > 1 else _Whole(compiled)


def solve(domain: Domain, max_depth: int = DOMAIN_STEPS, max_states: int = DOMAIN_STATES) -> Solution:
    """A shortest plan, by breadth-first search over compact states (`space`), each kept in a
    canonical form (so bisimilar states are one); a state is checked against the goal as soon as it
    is reached, and the plan found is replayed in the general engine before it is given."""
    began = time.perf_counter()
    states: _Space = space(domain)
    key, start = states.start()
    seen = {key}
    queue: deque[tuple[Any, tuple[str, ...]]] = deque([(start, ())])
    explored, limit = 0, None
    found: tuple[str, ...] | None = () if states.achieved(start) else None
    while queue and found is None:
        state, plan = queue.popleft()
        explored += 1
        if len(plan) >= max_depth:
            continue
        if len(seen) >= max_states:
            limit = f"the search stopped at {max_states:,} states"
            break
        for move, name in enumerate(states.names):
            reached = states.after(state, move)
            if reached is None:
                continue
            key, after = reached
            if key in seen:
                continue
            seen.add(key)
            if states.achieved(after):
                found = (*plan, name)
                break
            queue.append((after, (*plan, name)))
    seconds = time.perf_counter() - began
    if found is None:
        return Solution(
            domain.source,
            False,
            (),
            seconds,
            explored,
            False,
            limit or f"no plan of at most {max_depth} actions",
        )
    return Solution(domain.source, True, found, seconds, explored, replays(domain, found))


def replays(domain: Domain, plan: tuple[str, ...]) -> bool:
    """Done from the initial state, is every action of the plan executable, and the goal true after?"""
    state: EpistemicState | None = initial_state(domain)
    for name in plan:
        assert state is not None
        state = apply(domain, domain.actions[name], state)
        if state is None:
            return False
    return state is not None and achieved(domain, state)


def read_file(path: str) -> Domain:
    return read_domain(Path(path).read_text(encoding="utf-8"), path)


def known_length(path: str) -> int | None:
    """The plan length an instance's name carries (`…__pl_7.txt`), if it does."""
    found = re.search(r"__pl_(\d+)", Path(path).name)
    return int(found[1]) if found else None
