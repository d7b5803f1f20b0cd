"""`.maepl` domains of the KR 2021 DEL planner (Bolander, Dissing & Herrmann), solved by tomcli.

A file holds a `_domain` (types, propositions, actions) and a `_problem` (objects, explicit
worlds, designated worlds, goal).  An action has parameters, an owner (the agent who does it), a
cost, events (each a precondition and the atoms it adds and deletes), the events that may really
happen (`_designated_events`) and, per agent, which events it cannot tell apart (`_reachability`;
`_rest` for every agent not named).  The problem's `_reachability` groups, per agent, the worlds
it cannot tell apart; `_initial_state` lists the atoms true in every world.

`grammar/maepl.lark` is the grammar; `_Reader` builds frozen dataclasses of its rules.  Each
grounded action compiles to event models of the general DEL update
(`tomcli.logic.engines.general.event_models`), one per designated event, so that an action's
possible outcomes are the updates of its designated events.  With `_announce_enabled = true`, each
agent may also announce an atom it believes (`announcements`: the KR 2021 planner's own reading,
with tomcli's choices where its code leaves it open, which `reading` states for the output).

`tomcli.planning.policies` solves a compiled problem: AND/OR search for the cheapest implicitly
coordinated policy, which branches where an agent's next action depends on what it learns.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from itertools import product
from pathlib import Path
from typing import Any

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import (
    UnexpectedCharacters,
    UnexpectedEOF,
    UnexpectedInput,
    UnexpectedToken,
    VisitError,
)

from tomcli.errors import TomError
from tomcli.language.vocabulary import grammar_path
from tomcli.logic.engines.general.event_models import Event, EventModel
from tomcli.logic.models import EpistemicModel, EpistemicState, World
from tomcli.planning.mastar import All, Any_, B, Formula, Lit, Neg, atom, holds

GRAMMAR = "maepl.lark"
HINT = "see the .maepl format in docs/guide/planning.md"
REST = "_rest"

# ---------------------------------------------------------------------- what a file says


@dataclass(frozen=True)
class Pred:
    """`adj(from, to)`: a proposition, its arguments objects or the action's parameters."""

    name: str
    args: tuple[str, ...]


@dataclass(frozen=True)
class Not:
    operand: Pattern


@dataclass(frozen=True)
class And:
    operands: tuple[Pattern, ...]


@dataclass(frozen=True)
class Or:
    operands: tuple[Pattern, ...]


@dataclass(frozen=True)
class Believes:
    agent: str
    operand: Pattern


Pattern = Pred | Not | And | Or | Believes


@dataclass(frozen=True)
class EventSpec:
    name: str
    precondition: Pattern
    adds: tuple[Pred, ...]
    deletes: tuple[Pred, ...]


@dataclass(frozen=True)
class Classes:
    """For one agent (or `_rest`), the groups of events or worlds it cannot tell apart."""

    agent: str
    groups: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class ActionSpec:
    name: str
    parameters: tuple[tuple[str, str], ...]  # (type, variable)
    owner: tuple[str, str]  # (type, variable or agent)
    cost: int
    designated: tuple[str, ...]
    events: tuple[EventSpec, ...]
    reachability: tuple[Classes, ...]
    line: int


@dataclass(frozen=True)
class WorldSpec:
    name: str
    atoms: tuple[Pred, ...]


@dataclass(frozen=True)
class Problem:
    """A domain and its problem, as read."""

    source: str
    domain: str
    name: str
    announce: bool
    actions: tuple[ActionSpec, ...]
    objects: tuple[tuple[str, tuple[str, ...]], ...]  # type -> its objects
    everywhere: tuple[Pred, ...]  # `_initial_state`: true in every world
    worlds: tuple[WorldSpec, ...]
    designated: tuple[str, ...]
    reachability: tuple[Classes, ...]
    goals: tuple[Pattern, ...]
    propositions: tuple[tuple[str, int], ...] = ()  # declared: name and arity
    reflexive: bool = False  # `_reflexivity = true`: every world is also possible from itself


def _items(tree_items: list[Any], kind: type) -> list[Any]:
    return [item for item in tree_items if isinstance(item, kind)]


@dataclass(frozen=True)
class _Field:
    """One `_key = value` of a domain, action or problem, before it is put in its place."""

    key: str
    value: Any


@v_args(inline=True)
class _Reader(Transformer):
    """The one Transformer of `grammar/maepl.lark`: each rule to a dataclass or a field."""

    def __init__(self, source: str) -> None:
        super().__init__()
        self.source = source

    def NAME(self, token: Token) -> str:
        return str(token)

    REST = NAME

    def INT(self, token: Token) -> int:
        return int(token)

    def BOOL(self, token: Token) -> bool:
        return str(token) == "true"

    def names(self, *names: str) -> tuple[str, ...]:
        return names

    def atoms(self, *atoms: Pred) -> tuple[Pred, ...]:
        return atoms

    def atom(self, name: str, *args: str) -> Pred:
        return Pred(name, args)

    def conjunction(self, *parts: Pattern) -> Pattern:
        return And(parts)

    def disjunction(self, *parts: Pattern) -> Pattern:
        return Or(parts)

    def negation(self, part: Pattern) -> Pattern:
        return Not(part)

    def believes(self, agent: str, part: Pattern) -> Pattern:
        return Believes(agent, part)

    def typed(self, kind: str, name: str) -> tuple[str, str]:
        return (kind, name)

    def group(self, names: tuple[str, ...]) -> tuple[str, ...]:
        return names

    def classes(self, agent: str, *groups: tuple[str, ...]) -> Classes:
        return Classes(agent, groups)

    def reachability(self, *classes: Classes) -> _Field:
        return _Field("reachability", classes)

    def announce(self, value: bool) -> _Field:
        return _Field("announce", value)

    def types(self, names: tuple[str, ...]) -> _Field:
        return _Field("types", names)

    def signature(self, name: str, *typed: tuple[str, str]) -> tuple[str, tuple[tuple[str, str], ...]]:
        return (name, typed)

    def propositions(self, *signatures: tuple[str, Any]) -> _Field:
        return _Field("propositions", signatures)

    def cost(self, value: int) -> _Field:
        return _Field("cost", value)

    def owner(self, kind: str, name: str) -> _Field:
        return _Field("owner", (kind, name))

    def designated(self, names: tuple[str, ...]) -> _Field:
        return _Field("designated", names)

    def preconditions(self, formula: Pattern) -> Pattern:
        return formula

    def adds(self, atoms: tuple[Pred, ...]) -> tuple[str, tuple[Pred, ...]]:
        return ("adds", atoms)

    def deletes(self, atoms: tuple[Pred, ...]) -> tuple[str, tuple[Pred, ...]]:
        return ("deletes", atoms)

    def event(self, name: str, precondition: Pattern, adds: tuple, deletes: tuple) -> _Field:
        return _Field("event", EventSpec(name, precondition, adds[1], deletes[1]))

    @v_args(meta=True, inline=False)
    def action(self, meta: Any, children: list[Any]) -> ActionSpec:
        name = children[0]
        parameters = tuple(c for c in children[1:] if isinstance(c, tuple))
        fields = _fields(children)
        events = tuple(f.value for f in _items(children, _Field) if f.key == "event")
        owner = fields.get("owner")
        if owner is None:
            raise self._error(f"the action {name!r} has no _owner", meta.line, meta.column)
        known = {e.name for e in events}
        classes = fields.get("reachability", ())
        named = [*fields.get("designated", ()), *(n for c in classes for g in c.groups for n in g)]
        for event in named:
            if event not in known:
                raise self._error(
                    f"the action {name!r} names {event!r}, which is none of its events",
                    meta.line,
                    meta.column,
                )
        if owner[1] not in {p[1] for p in parameters}:
            parameters = (*parameters, owner)  # an owner named by a variable of its own is a parameter
        return ActionSpec(
            name,
            parameters,
            owner,
            fields.get("cost", 1),
            fields.get("designated", tuple(e.name for e in events)),
            events,
            fields.get("reachability", ()),
            meta.line,
        )

    def domain(self, name: str, *items: Any) -> tuple[str, dict[str, Any], tuple[ActionSpec, ...]]:
        return (name, _fields(list(items)), tuple(_items(list(items), ActionSpec)))

    def typed_objects(self, kind: str, names: tuple[str, ...]) -> tuple[str, tuple[str, ...]]:
        return (kind, names)

    def objects(self, *typed: tuple[str, tuple[str, ...]]) -> _Field:
        return _Field("objects", typed)

    def initial(self, atoms: tuple[Pred, ...]) -> _Field:
        return _Field("everywhere", atoms)

    def world(self, name: str, atoms: tuple[Pred, ...]) -> WorldSpec:
        return WorldSpec(name, atoms)

    def goal(self, *formulas: Pattern) -> _Field:
        return _Field("goal", formulas)

    def designated_worlds(self, names: tuple[str, ...]) -> _Field:
        return _Field("designated_worlds", names)

    def reflexivity(self, value: bool) -> _Field:
        return _Field("reflexivity", value)

    def problem(self, name: str, *items: Any) -> tuple[str, dict[str, Any], tuple[WorldSpec, ...]]:
        return (name, _fields(list(items)), tuple(_items(list(items), WorldSpec)))

    def start(self, domain: tuple, problem: tuple) -> Problem:
        domain_name, domain_fields, actions = domain
        name, fields, worlds = problem
        return Problem(
            self.source,
            domain_name,
            name,
            domain_fields.get("announce", False),
            actions,
            fields.get("objects", ()),
            fields.get("everywhere", ()),
            worlds,
            fields.get("designated_worlds", ()),
            fields.get("reachability", ()),
            fields.get("goal", ()),
            tuple((name, len(typed)) for name, typed in domain_fields.get("propositions", ())),
            fields.get("reflexivity", False),
        )

    def _error(self, message: str, line: int, column: int) -> TomError:
        return TomError(message, line=line, column=column, source=self.source, hint=HINT)


def _fields(items: list[Any]) -> dict[str, Any]:
    return {f.key: f.value for f in _items(items, _Field)}


@cache
def _parser() -> Lark:
    grammar = grammar_path(GRAMMAR).read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", lexer="contextual", propagate_positions=True)


def read_problem(text: str, source: str = "<maepl>") -> Problem:
    """The domain and problem a `.maepl` text says; raises `TomError` (file, line, column, what was
    expected, a hint) for what it cannot read."""
    try:
        tree = _parser().parse(text)
    except UnexpectedInput as error:
        raise _syntax(error, text, source) from None
    try:
        problem = _Reader(source).transform(tree)
    except VisitError as error:  # what a rule's callback raised, wrapped by Lark
        if isinstance(error.orig_exc, TomError):
            raise error.orig_exc.at(source, error.orig_exc.line, _line(text, error.orig_exc.line)) from None
        raise
    _check(problem, text)
    return problem


def _line(text: str, line: int | None) -> str | None:
    lines = text.splitlines()
    return lines[line - 1] if line is not None and 0 < line <= len(lines) else None


def _syntax(error: UnexpectedInput, text: str, source: str) -> TomError:
    lines = text.splitlines() or [""]
    line = min(max(error.line, 1), len(lines)) if error.line > 0 else len(lines)
    column = error.column if error.column > 0 else len(lines[line - 1]) + 1
    expected: list[str] = sorted(str(name) for name in getattr(error, "expected", None) or ())
    if isinstance(error, UnexpectedEOF):
        found = "end of file"
    elif isinstance(error, UnexpectedToken) and error.token.type == "$END":
        found = "end of file"
        expected = sorted(str(name) for name in error.accepts or error.expected)
    elif isinstance(error, UnexpectedToken):
        found = repr(str(error.token))
        expected = sorted(str(name) for name in error.accepts or error.expected)
    elif isinstance(error, UnexpectedCharacters):
        found = f"character {error.char!r}"
        expected = ["NAME", "LBRACE", "RBRACE", "LSQB", "RSQB", "LPAR", "RPAR", "COMMA", "EQUAL"]
    else:
        found = "this"
    words = ", ".join(_terminal(name) for name in expected[:8]) or "something else"
    return TomError(
        f"unexpected {found}",
        line=line,
        column=column,
        expected=words,
        hint=HINT,
        source=source,
        text=lines[line - 1],
    )


def _terminal(name: str) -> str:
    """A grammar terminal as a person would write it."""
    try:
        pattern = _parser().get_terminal(name).pattern
    except KeyError:
        return name.lower()
    return repr(pattern.value) if pattern.type == "str" else name.lower()


def _check(problem: Problem, text: str) -> None:
    """What the grammar cannot say: every world, agent and proposition a file names must be
    declared (else it would be read as false, which its writer did not mean)."""
    worlds = {w.name for w in problem.worlds}
    named = [*problem.designated, *(n for c in problem.reachability for g in c.groups for n in g)]
    for name in named:
        if name not in worlds:
            message = f"the world {name!r} is named but not declared"
            raise _placed(message, text, _word(name), problem, "_world NAME [ atoms ] before it is named")
    agents = {c.agent for c in problem.reachability}
    for agent in (b.agent for goal in problem.goals for b in _parts(goal) if isinstance(b, Believes)):
        if agent not in agents:
            message = f"{agent!r} is no agent of the problem: none has a _reachability"
            raise _placed(
                message, text, rf"BELIEVES\s*\(\s*{re.escape(agent)}\b", problem, ", ".join(sorted(agents))
            )
    declared = dict(problem.propositions)
    for pred in _predicates(problem):
        if declared and declared.get(pred.name) != len(pred.args):
            if pred.name in declared:
                message = f"{pred.name!r} takes {declared[pred.name]} argument(s), not {len(pred.args)}"
            else:
                message = f"the proposition {pred.name!r} is not declared"
            where = r"[\s,]*".join([rf"{re.escape(pred.name)}\s*\(", *map(re.escape, pred.args), r"\)"])
            raise _placed(message, text, where, problem, "a proposition of _propositions, as declared")
    if problem.announce and (differs := _hearing(problem)[1]) is not None:
        agent, owner = differs
        message = f"whether {agent} hears what {owner} announces differs between worlds or changes"
        where = rf"(?:{PERCEIVES}|{OBSERVES})\s*\(\s*{re.escape(agent)}\s*,\s*{re.escape(owner)}\s*\)"
        fixed = f"{PERCEIVES}({agent}, {owner}) in every world or in none, and no action changing it"
        where = where if re.search(where, text) else r"_announce_enabled"
        raise _placed(message, text, where, problem, fixed)
    if not problem.designated:
        raise _placed("the problem designates no world", text, r"_problem", problem, "_designated_worlds")
    if not problem.goals:
        raise _placed("the problem states no goal", text, r"_problem", problem, "_goal = [ … ]")


def _word(name: str) -> str:
    """A name as a whole word after the problem begins."""
    return rf"_problem[\s\S]*?(?<!\w)(?P<at>{re.escape(name)})(?!\w)"


def _parts(pattern: Pattern) -> list[Pattern]:
    """The pattern and every pattern inside it."""
    match pattern:
        case Not(operand) | Believes(_, operand):
            return [pattern, *_parts(operand)]
        case And(operands) | Or(operands):
            return [pattern, *(p for o in operands for p in _parts(o))]
    return [pattern]


def _predicates(problem: Problem) -> list[Pred]:
    """Every proposition the file uses: in goals, worlds and actions' events."""
    patterns = [*problem.goals, *(e.precondition for a in problem.actions for e in a.events)]
    atoms = [*problem.everywhere, *(p for w in problem.worlds for p in w.atoms)]
    atoms += [p for a in problem.actions for e in a.events for p in (*e.adds, *e.deletes)]
    return [*atoms, *(p for pattern in patterns for p in _parts(pattern) if isinstance(p, Pred))]


def _placed(message: str, text: str, where: str, problem: Problem, expected: str) -> TomError:
    """An error at the first place the pattern matches (its group `at`, if it has one)."""
    found = re.search(where, text)
    at = (found.start("at") if "at" in found.groupdict() else found.start()) if found else 0
    line = text.count("\n", 0, at) + 1
    return TomError(
        message,
        line=line,
        column=at - (text.rfind("\n", 0, at) + 1) + 1,
        source=problem.source,
        text=text.splitlines()[line - 1] if text else "",
        expected=expected,
        hint=HINT,
    )


def read_file(path: str) -> Problem:
    return read_problem(Path(path).read_text(encoding="utf-8"), path)


# ---------------------------------------------------------------------- compiled


def ground_atom(pred: Pred, binding: dict[str, str]) -> str:
    """`adj(c0,c1)`: the fluent a proposition names once its parameters are bound."""
    return f"{pred.name}({','.join(binding.get(a, a) for a in pred.args)})"


def ground(pattern: Pattern, binding: dict[str, str]) -> Formula:
    """The pattern as a formula of the engine (`tomcli.planning.mastar`'s), parameters bound."""
    match pattern:
        case Pred():
            return Lit(ground_atom(pattern, binding))
        case Not(operand):
            return Neg(ground(operand, binding))
        case And(operands):
            return All(tuple(ground(p, binding) for p in operands))
        case Or(operands):
            return Any_(tuple(ground(p, binding) for p in operands))
        case Believes(agent, operand):
            return B(binding.get(agent, agent), ground(operand, binding))
    raise TypeError(f"not a pattern: {pattern!r}")


@dataclass(frozen=True)
class GroundEvent:
    precondition: Formula
    adds: frozenset
    deletes: frozenset


@dataclass(frozen=True)
class Grounded:
    """One action with its parameters bound: its name as a plan step, owner, cost and events."""

    step: str
    owner: str
    cost: int
    events: tuple[GroundEvent, ...]
    designated: tuple[int, ...]
    cannot_tell: tuple[tuple[tuple[str, int], tuple[int, ...]], ...]  # (agent, event) -> events

    def models(self, model: EpistemicModel) -> tuple[EventModel, ...]:
        """The action on this model's worlds: one event model per designated event."""

        def event(spec: GroundEvent) -> Event:
            return Event(
                self.step,
                lambda w: holds(model, w, spec.precondition),
                lambda w: (model.labels[w] - spec.deletes) | spec.adds,
            )

        events = tuple(event(e) for e in self.events)
        table = dict(self.cannot_tell)

        def seen(agent: str, world: World, index: int) -> tuple[int, ...]:
            return table.get((agent, index), (index,))

        return tuple(EventModel(events, (d,), seen) for d in self.designated)

    def known(self, state: EpistemicState) -> bool:
        """Does the owner know it can act: some designated event applies in every world it considers?"""
        model = state.model
        return all(
            any(holds(model, w, self.events[d].precondition) for d in self.designated)
            for w in (state.actual, *model.successors(state.actual, self.owner))
        )


@dataclass(frozen=True)
class Compiled:
    problem: Problem
    starts: tuple[EpistemicState, ...]  # one pointed state per world anyone may consider
    actions: tuple[Grounded, ...]
    goal: Formula


def compile_problem(problem: Problem) -> Compiled:
    """The initial states, the grounded actions, and the goal."""
    model = _initial_model(problem)
    names = [w.name for w in problem.worlds]
    points = _perspectives(model, [names.index(d) for d in problem.designated])
    agents = tuple(c.agent for c in problem.reachability)
    actions = tuple(a for spec in problem.actions for a in _grounded(problem, spec, agents))
    if problem.announce:
        actions += announcements(problem, agents, actions)
    goal = All(tuple(ground(g, {}) for g in problem.goals))
    return Compiled(problem, tuple(EpistemicState(model, w) for w in points), actions, goal)


def _initial_model(problem: Problem) -> EpistemicModel:
    everywhere = {ground_atom(p, {}) for p in problem.everywhere}
    labels = {
        w: frozenset(atom(f) for f in everywhere | {ground_atom(p, {}) for p in spec.atoms})
        for w, spec in enumerate(problem.worlds)
    }
    names = {spec.name: w for w, spec in enumerate(problem.worlds)}
    itself = {(w, w) for w in names.values()} if problem.reflexive else set()
    relations = {
        c.agent: frozenset((names[u], names[v]) for group in c.groups for u in group for v in group) | itself
        for c in problem.reachability
    }
    return EpistemicModel(tuple(range(len(problem.worlds))), relations, labels)


def _perspectives(model: EpistemicModel, designated: list[World]) -> list[World]:
    """The designated worlds and every world reachable from them by any agents' relations."""
    seen, frontier = list(designated), list(designated)
    while frontier:
        world = frontier.pop()
        for agent in model.agents:
            for other in model.successors(world, agent):
                if other not in seen:
                    seen.append(other)
                    frontier.append(other)
    return seen


def _grounded(problem: Problem, spec: ActionSpec, agents: tuple[str, ...]) -> list[Grounded]:
    """Every binding of the action's parameters to objects, but those no world can ever allow."""
    objects = dict(problem.objects)
    kinds = [kind for kind, _ in spec.parameters]
    missing = [kind for kind in kinds if kind not in objects]
    if missing:
        raise TomError(
            f"the action {spec.name!r} takes a {missing[0]}, and the problem lists no objects of that type",
            line=spec.line,
            source=problem.source,
            hint=HINT,
        )
    never = _never_true(problem)
    names = [e.name for e in spec.events]
    designated = tuple(names.index(d) for d in spec.designated)
    found = []
    for values in product(*(objects[kind] for kind in kinds)):
        binding = dict(zip((v for _, v in spec.parameters), values, strict=True))
        events = tuple(
            GroundEvent(
                ground(e.precondition, binding),
                frozenset(atom(ground_atom(p, binding)) for p in e.adds),
                frozenset(atom(ground_atom(p, binding)) for p in e.deletes),
            )
            for e in spec.events
        )
        if all(_impossible(events[d].precondition, never) for d in designated):
            continue
        found.append(
            Grounded(
                f"{spec.name}({','.join(values)})",
                binding.get(spec.owner[1], spec.owner[1]),
                spec.cost,
                events,
                designated,
                _cannot_tell(spec, binding, agents),
            )
        )
    return found


def _never_true(problem: Problem) -> tuple[set[str], set[str]]:
    """The propositions some action changes, and the atoms true in some world: an atom of neither
    is false forever."""
    changed = {p.name for a in problem.actions for e in a.events for p in (*e.adds, *e.deletes)}
    true = {ground_atom(p, {}) for p in problem.everywhere}
    true |= {ground_atom(p, {}) for w in problem.worlds for p in w.atoms}
    return changed, true


def _impossible(formula: Formula, never: tuple[set[str], set[str]]) -> bool:
    """A precondition that asks for an atom which is false forever (as a conjunct)."""
    changed, true = never
    parts = formula.operands if isinstance(formula, All) else (formula,)
    return any(
        isinstance(p, Lit) and p.positive and p.fluent not in true and p.fluent.split("(")[0] not in changed
        for p in parts
    )


def _cannot_tell(
    spec: ActionSpec, binding: dict[str, str], agents: tuple[str, ...]
) -> tuple[tuple[tuple[str, int], tuple[int, ...]], ...]:
    """For each agent and event, the events it cannot tell from it (`_rest` for agents not named)."""
    names = [e.name for e in spec.events]
    groups = {binding.get(c.agent, c.agent): c.groups for c in spec.reachability}
    table = []
    for agent in agents:
        for group in groups.get(agent, groups.get(REST, ())):
            indices = tuple(names.index(n) for n in group)
            table += [((agent, i), indices) for i in indices]
    return tuple(table)


# ---------------------------------------------------------------------- announcements

ANNOUNCE = "announce"  # an announcement's step: `announce(owner,atom)`
ANNOUNCE_COST = 100  # the KR 2021 planner's own cost of an announcement
PERCEIVES, OBSERVES = "perceives", "observes"  # `perceives(hearer, owner)`: who hears what is said
ANNOUNCED = (
    f"announcements (_announce_enabled): each agent may announce, at cost {ANNOUNCE_COST}, an atom "
    "it believes true (never a negation), heard by whoever perceives it, as the KR 2021 planner's "
    "code makes them; tomcli's own reading: a hearer learns that the owner believes it, and "
    "everyone hears where the file has no perceives/observes atoms"
)


def reading(problem: Problem) -> str | None:
    """The line `tom plan` prints, and its `--json` record holds, about how announcements are
    read: only where the domain enables them (some of it is tomcli's choice, so it says so)."""
    return ANNOUNCED if problem.announce else None


def announcements(
    problem: Problem, agents: tuple[str, ...], actions: tuple[Grounded, ...]
) -> tuple[Grounded, ...]:
    """What `_announce_enabled = true` lets each agent do: announce an atom it believes true.

    The KR 2021 planner's code (where it makes them: its published code has that part commented
    out) makes, in each state, one announcement per agent and atom true in every world the agent
    considers possible, at cost 100, with events "p" and "not p" and a third for agents who do not
    notice it: an agent that perceives the owner (`perceives(agent, owner)`) tells the first two
    apart, one that only observes it (`observes(agent, owner)`) does not, any other is unaware.
    Here each is one action compiled once, its precondition "the owner believes p" (so the owner
    can do it only when it does, and a hearer learns that it does); the owner always hears
    itself.  Atoms true in every world that no action changes are left out (saying them tells no
    one anything)."""
    changed, true = _never_true(problem)
    worlds = _world_atoms(problem)
    possible = set(true) | {a.predicate for g in actions for e in g.events for a in e.adds}
    said = sorted(f for f in possible if f.split("(")[0] in changed or not all(f in w for w in worlds))
    hearing, _ = _hearing(problem)  # `_check` refused a file where it depends on the world
    return tuple(_announcement(owner, fluent, hearing[owner]) for owner in agents for fluent in said)


def _world_atoms(problem: Problem) -> list[set[str]]:
    """Each world's atoms as ground fluents, those of `_initial_state` included."""
    return [{ground_atom(p, {}) for p in (*problem.everywhere, *w.atoms)} for w in problem.worlds]


# What an agent makes of an announcement: what is said, only that something is said, nothing.
HEARS, SEES, UNAWARE = 0, 1, 2
Hearing = dict[str, dict[str, int]]  # owner -> agent -> HEARS, SEES or UNAWARE


def _hearing(problem: Problem) -> tuple[Hearing, tuple[str, str] | None]:
    """Who hears each agent's announcements, from the perceives and observes atoms (everyone, where
    the file names neither); and the first (agent, owner) for whom that differs between worlds or
    an action changes it (then who hears would depend on the world: refused, not guessed)."""
    agents = tuple(c.agent for c in problem.reachability)
    worlds = _world_atoms(problem)
    named = {name for name, _ in problem.propositions} | {f.split("(")[0] for w in worlds for f in w}
    if not named & {PERCEIVES, OBSERVES}:
        return {owner: dict.fromkeys(agents, HEARS) for owner in agents}, None
    changing = bool(_never_true(problem)[0] & {PERCEIVES, OBSERVES})
    table: Hearing = {}
    for owner in agents:
        table[owner] = {}
        for agent in agents:
            kinds = {
                HEARS
                if agent == owner or f"{PERCEIVES}({agent},{owner})" in world
                else SEES
                if f"{OBSERVES}({agent},{owner})" in world
                else UNAWARE
                for world in worlds
            }
            if len(kinds) > 1 or (agent != owner and changing):
                return table, (agent, owner)
            table[owner][agent] = kinds.pop()
    return table, None


def _announcement(owner: str, fluent: str, hearing: dict[str, int]) -> Grounded:
    """`announce(owner,p)`: one designated event, "the owner believes p", with no effect; beside it
    "the owner believes not p" for those who see only that something is said, and "nothing" for
    those who do not notice, where anyone does."""
    speaking = [GroundEvent(B(owner, Lit(fluent)), frozenset(), frozenset())]
    if SEES in hearing.values():
        speaking.append(GroundEvent(B(owner, Lit(fluent, False)), frozenset(), frozenset()))
    silent = [GroundEvent(All(()), frozenset(), frozenset())] if UNAWARE in hearing.values() else []
    events = (*speaking, *silent)
    said, nothing = tuple(range(len(speaking))), len(speaking)
    table = []
    for agent, kind in hearing.items():
        for index in range(len(events)):
            if kind == HEARS or index == nothing:
                seen: tuple[int, ...] = (index,)
            else:
                seen = said if kind == SEES else (nothing,)
            table.append(((agent, index), seen))
    return Grounded(f"{ANNOUNCE}({owner},{fluent})", owner, ANNOUNCE_COST, events, (0,), tuple(table))
