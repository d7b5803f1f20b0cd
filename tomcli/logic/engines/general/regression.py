"""Answering on a model too large to build: regression through the updates since the last one built.

Some stories make the general engine's minimal model grow exponentially (each private telling
a bystander sees but does not hear multiplies it: README, "Where it is still exponential").
Past `--max-worlds` the engine keeps the last model it built, M, and the updates since,
u_1 … u_n, and asks a formula φ of M ⊗ u_1 ⊗ … ⊗ u_n at its actual world by rewriting it,
update by update from the last, into a formula of M — the reduction axioms of each update
(van Benthem, van Eijck and Kooi 2006; for the plausibility orders, Baltag and Smets 2008):

- a world of M ⊗ u is a pair (w, e) of a world of M and an event of u; an atom at (w, e) is
  its value at w changed by e's assignments;
- `B_a^χ ψ` at (w, e) — ψ in a's most plausible χ-worlds — is a formula at w, read off the
  ranking `edge_conditioned.py` gives agent a at (w, e): which copies of its worlds it
  considers, and in what order (for a trusting hearer, by whether the speaker was sincere).

Each rule below mirrors one branch of those updates, and nothing else: the answers are
the explicit engine's (tests/logic/engines/general/test_regression.py asks both on generated stories).
Formulas are nodes of a shared graph (`tomcli.logic.engines.general.formula_graph`), so that the subformulas
many rewritings share are rewritten, and evaluated on M, once.  The work can still grow
exponentially with the updates; the graph counts it against a bound (`ModelTooLarge`).
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

from tomcli.logic.actions import (
    Assignment,
    Claim,
    GeneralSpec,
    PresenceChange,
    Tell,
    WatchAction,
    Witnessed,
    obs,
)
from tomcli.logic.engines import ModelTooLarge
from tomcli.logic.engines.general.edge_conditioned import Watched
from tomcli.logic.engines.general.formula_graph import (
    AND,
    ATOM,
    CHOICE,
    FALSE,
    NOT,
    TRUE,
    Budget,
    Node,
    Nodes,
    WorldSets,
    at_only_world,
)
from tomcli.logic.formulas import Formula, GroundAtom, Sees
from tomcli.logic.plausibility import PlausibilityModel, World

Copy = object  # which copy of a world an update made: each update names its own (SKIP: None)
SKIP = None  # the copy where nothing happened: every formula there is as it was before


Rewrite = Callable[[Node, Copy], Node]  # a formula at a copy of the new model, as one at the old


class Update:
    """One update as reduction axioms: a formula at a copy `(w, copy)` as a formula at w."""

    actual: Copy  # the copy the actual world is

    def alike(self, copy: Copy, believers: frozenset[str]) -> Copy:
        """A copy where a formula about these agents' beliefs rewrites as it does at `copy`."""
        return copy

    def atom(self, nodes: Nodes, atom: GroundAtom, copy: Copy) -> Node:
        return nodes.atom(atom)

    def belief(self, nodes: Nodes, agent: str, condition: Node, body: Node, copy: Copy, at: Rewrite) -> Node:
        raise NotImplementedError


def changed(nodes: Nodes, atom: GroundAtom, assignments: Iterable[Assignment]) -> Node:
    """The atom after the assignments (`histories.copies`: a removal wins over an addition)."""
    values = {a.positive for a in assignments if a.atom == atom}
    if not values:
        return nodes.atom(atom)
    return TRUE if values == {True} else FALSE


@dataclass(frozen=True)
class Ontic(Update):
    """Definition 3's two copies (`edge_conditioned._product`): SKIP, and DONE where the
    assignments happened; an agent at DONE observes it where `observes[agent]` holds (a
    formula of the old world: a constant, or `a ◁ actor` for a watched pair)."""

    assignments: frozenset[Assignment]
    observes: dict[str, Node]
    actual: Copy = "done"

    def atom(self, nodes: Nodes, atom: GroundAtom, copy: Copy) -> Node:
        return nodes.atom(atom) if copy is SKIP else changed(nodes, atom, self.assignments)

    def belief(self, nodes: Nodes, agent: str, condition: Node, body: Node, copy: Copy, at: Rewrite) -> Node:
        observes = self.observes[agent]
        if copy is SKIP or observes == FALSE:
            return nodes.belief(agent, condition, body)
        seen = nodes.belief(agent, at(condition, copy), at(body, copy))
        return (
            seen if observes == TRUE else nodes.choice(observes, seen, nodes.belief(agent, condition, body))
        )


class SaidCopy(NamedTuple):
    """A copy a telling made: claim `said` (an index) said, `accepting` believed it, made true
    by a missed change if `hidden` (`edge_conditioned.tell_update`'s DONE and HIDDEN copies).
    (A tuple: it is half of the key of every rewriting, and tuples hash fast.)"""

    said: int
    accepting: frozenset[str]
    hidden: bool


@dataclass(frozen=True)
class Telling(Update):
    """`edge_conditioned.tell_update` as reduction axioms.

    Per agent, formulas of the old world: `hears` (a hearer or the speaker) and `sees_only`
    (a bystander: sees the speaker, does not hear).  `claims` are the claim and its
    alternatives (formula, repair); `sincere[c]` is "c holds and the speaker believes it".
    """

    speaker: str
    claims: tuple[tuple[Node, frozenset[Assignment]], ...]
    sincere: tuple[Node, ...]
    hears: dict[str, Node]
    sees_only: dict[str, Node]
    presumed: Callable[[str, frozenset[str]], frozenset[str]]
    hearing: frozenset[str]  # who hears it in some world: the agents `hears` is not ⊥ for
    actual: SaidCopy  # the claim said, believed by those who did

    def alike(self, copy: Copy, believers: frozenset[str]) -> Copy:
        """Which claim was said matters only to those who heard it (and the atoms, if made true)."""
        if type(copy) is SaidCopy and copy.said and not copy.hidden and self.hearing.isdisjoint(believers):
            return SaidCopy(0, copy.accepting, False)
        return copy

    def atom(self, nodes: Nodes, atom: GroundAtom, copy: Copy) -> Node:
        if isinstance(copy, SaidCopy) and copy.hidden:
            return changed(nodes, atom, self.claims[copy.said][1])
        return nodes.atom(atom)

    def belief(self, nodes: Nodes, agent: str, condition: Node, body: Node, copy: Copy, at: Rewrite) -> Node:
        hears, sees_only = self.hears[agent], self.sees_only[agent]
        if not isinstance(copy, SaidCopy) or hears == sees_only == FALSE:
            return nodes.belief(agent, condition, body)
        presumed = self.presumed(agent, copy.accepting)
        kept = hearer = bystander = FALSE  # (what the agent cannot be is never built)
        if TRUE not in (hears, sees_only):
            kept = nodes.belief(agent, condition, body)
        if hears != FALSE:
            if agent == self.speaker or agent not in presumed:  # tells the claims apart, keeps its mind
                seen = SaidCopy(copy.said, presumed, copy.hidden and agent == self.speaker)
                hearer = nodes.belief(agent, at(condition, seen), at(body, seen))
            else:
                hearer = self._accepting(
                    nodes, agent, condition, body, SaidCopy(copy.said, presumed, False), at
                )
        if sees_only != FALSE:
            bystander = self._bystander(nodes, agent, condition, body, presumed, at)
        return nodes.choice(sees_only, bystander, nodes.choice(hears, hearer, kept))

    def _bystander(
        self, nodes: Nodes, agent: str, condition: Node, body: Node, presumed: frozenset[str], at: Rewrite
    ) -> Node:
        """Each world's "said" copy for every claim, as plausible as the world was."""
        said = [SaidCopy(c, presumed, False) for c in range(len(self.claims))]
        pairs = {(at(condition, copy), at(body, copy)) for copy in said}  # most claims rewrite alike
        either = nodes.disj(condition for condition, _ in pairs)
        each = nodes.conj(nodes.implies(condition, body) for condition, body in pairs)
        return nodes.belief(agent, either, each)

    def _accepting(
        self, nodes: Nodes, agent: str, condition: Node, body: Node, done: SaidCopy, at: Rewrite
    ) -> Node:
        """Sincere "said" copies first, then "missed change" copies, then the rest: the first
        of these three kinds that has a condition-world decides."""
        hidden = SaidCopy(done.said, done.accepting, True)
        sincere = self.sincere[done.said]
        kinds = [
            (nodes.conj((sincere, at(condition, done))), at(body, done)),
            (at(condition, hidden), at(body, hidden)),
            (nodes.conj((nodes.neg(sincere), at(condition, done))), at(body, done)),
        ]
        answer = TRUE  # no condition-world at all
        for kind, kind_body in reversed(kinds):
            answer = nodes.choice(nodes.possible(agent, kind), nodes.belief(agent, kind, kind_body), answer)
        return answer


@dataclass(frozen=True)
class Joined(Update):
    """An agent named late (`GeneralEngine.add_agent`): at every world it considers only a new
    world `unaware`, labelled `label`, that every agent takes to be the only one."""

    agent: str
    label: frozenset[GroundAtom]
    actual: Copy = "joined"

    def belief(self, nodes: Nodes, agent: str, condition: Node, body: Node, copy: Copy, at: Rewrite) -> Node:
        if agent == self.agent:
            return nodes.constant(at_only_world(nodes, self.label, nodes.implies(condition, body)))
        return nodes.belief(agent, at(condition, copy), at(body, copy))  # the old worlds, but its beliefs


class Regression:
    """A built model M with the updates since: formulas are asked of M ⊗ u_1 ⊗ … ⊗ u_n."""

    def __init__(
        self, model: PlausibilityModel, actual: World, bound: int | None = None, steps: int | None = None
    ) -> None:
        """`bound`: the formula nodes a question may build; `steps`: the steps it may take (`Budget`)."""
        self.model, self.actual = model, actual
        self.nodes = Nodes(bound)
        self.budget = Budget(steps)
        self.updates: list[Update] = []
        self._kept = len(self.nodes)  # the nodes the updates hold: each question starts from them alone
        self._now = set(model.labels[actual])  # the actual world's atoms, kept as the updates come
        self.made_true: set[GroundAtom] = set()  # every atom an update since may make true somewhere
        self._rewritten: dict[int, Node] = {}  # (node, update, copy) as one int: what `_at` made of it
        self._copies: dict[Copy, int] = {}  # each copy an update has named, numbered
        self._worlds = WorldSets(model, self.budget)

    def fresh(self) -> None:
        """Forget what earlier questions built, so that a question costs (and is answered or refused)
        the same whatever was asked before it; the updates' own nodes, and the rankings, stay.
        (`GeneralEngine.new_question`; the formulas of one question share what they build.)"""
        if len(self.nodes) > self._kept:
            self.nodes.forget_from(self._kept)
            self._worlds.forget_from(self._kept)
        self._rewritten.clear()
        self.budget.spent = 0

    def add(self, update: Update) -> None:
        """Keep an update (its nodes built by `update_of` after `fresh`, so that none is a question's)."""
        self.updates.append(update)
        self._kept = len(self.nodes)
        made_true: Iterable[GroundAtom] = ()
        if isinstance(update, Ontic):  # its actual copy is where it happened; a telling's changes nothing
            made_true = {a.atom for a in update.assignments if a.positive}
            self._now |= made_true
            self._now -= {a.atom for a in update.assignments if not a.positive}
        elif isinstance(update, Telling):
            made_true = {a.atom for _, repair in update.claims for a in repair if a.positive}
        elif isinstance(update, Joined):
            made_true = update.label
        self.made_true.update(made_true)

    def now(self, atom: GroundAtom) -> bool:
        """An atom at the actual world, without rewriting (it is where every update's actual copy leads)."""
        return (isinstance(atom, Sees) and atom.observer == atom.observed) or atom in self._now

    def holds(self, formula: Formula) -> bool:
        """φ at the actual world of M ⊗ u_1 ⊗ … ⊗ u_n."""
        return self._holds_node(self.nodes.of(formula))

    def believes_given(self, agent: str, condition: Formula, formula: Formula) -> bool:
        """`B_a^ψ φ` at the actual world of M ⊗ u_1 ⊗ … ⊗ u_n."""
        nodes = self.nodes
        return self._holds_node(nodes.belief(agent, nodes.of(condition), nodes.of(formula)))

    def _holds_node(self, node: Node) -> bool:
        limit = sys.getrecursionlimit()
        sys.setrecursionlimit(max(limit, 20_000))  # rewritten formulas nest as deep as the updates
        try:
            for step in reversed(range(len(self.updates))):
                node = self._at(node, step, self.updates[step].actual)
            return self._worlds.holds(self.nodes, node, self.actual)
        except ModelTooLarge:  # what this question built goes: the next one starts with the room
            self.fresh()
            raise
        finally:
            sys.setrecursionlimit(limit)

    def _at(self, node: Node, step: int, copy: Copy) -> Node:
        """`node` at copy `copy` of update `step`'s worlds, as a formula of the worlds before it."""
        if node <= TRUE or copy is SKIP:
            return node
        number = self._copies.get(copy)
        if number is None:
            number = self._copies[copy] = len(self._copies)
        key = node | step << 32 | number << 64  # one int: a memo of millions of entries stays small
        done = self._rewritten.get(key)
        if done is not None:
            return done
        self.budget.spend(1)
        nodes, update = self.nodes, self.updates[step]
        alike = update.alike(copy, nodes.believers(node))
        if alike != copy:
            result = self._rewritten[key] = self._at(node, step, alike)
            return result
        shape = nodes.shapes[node]
        if shape[0] == ATOM:
            result = update.atom(nodes, shape[1], copy)
        elif shape[0] == NOT:
            result = nodes.neg(self._at(shape[1], step, copy))
        elif shape[0] == AND:
            result = nodes.conj(self._at(part, step, copy) for part in shape[1])
        elif shape[0] == CHOICE:
            condition, then, otherwise = (self._at(part, step, copy) for part in shape[1:])
            result = nodes.choice(condition, then, otherwise)
        else:
            result = update.belief(
                nodes, shape[1], shape[2], shape[3], copy, lambda n, c: self._at(n, step, c)
            )
        self._rewritten[key] = result
        return result


# ---------------------------------------------------------------------- the updates of the general engine


def update_of(
    nodes: Nodes,
    spec: GeneralSpec,
    agents: Sequence[str],
    watched: Watched,
    now: Callable[[GroundAtom], bool],
) -> Update:
    """The reduction axioms of one of `GeneralEngine`'s updates, made with `watched` the watched
    pairs and `now` an atom's value at the actual world, both as they are when it is applied."""
    if isinstance(spec, Tell):
        return _telling(nodes, spec, agents, watched, now)
    if isinstance(spec, Witnessed):
        return Ontic(spec.assignments, {a: nodes.constant(a in spec.observers) for a in agents})
    secret = isinstance(spec, WatchAction) and spec.secret
    action = spec.action if isinstance(spec, WatchAction) else spec
    if isinstance(action, PresenceChange):
        action = action.expand(list(agents))
    extra = obs(action.assignments) | {action.actor}
    if secret:
        observes = {a: nodes.constant(a == action.actor) for a in agents}
    else:
        observes = {a: TRUE if a in extra else _sight(nodes, a, action.actor, watched, now) for a in agents}
    return Ontic(action.assignments, observes)


def _sight(nodes: Nodes, agent: str, actor: str, watched: Watched, now: Callable[[GroundAtom], bool]) -> Node:
    """`edge_conditioned.sees`: `agent ◁ actor` in each world for a watched pair, else at the actual one."""
    if agent == actor:
        return TRUE
    if (agent, actor) in watched:
        return nodes.atom(Sees(agent, actor))
    return nodes.constant(now(Sees(agent, actor)))


def _telling(
    nodes: Nodes, tell: Tell, agents: Sequence[str], watched: Watched, now: Callable[[GroundAtom], bool]
) -> Telling:
    claims = [Claim(tell.claim, tell.repair)]
    claims += [c for c in tell.alternatives if c != claims[0]]  # unreachable where no one is a bystander
    sees = {a: _sight(nodes, a, tell.speaker, watched, now) for a in agents}
    if tell.listeners is None:  # an announcement: whoever sees the speaker hears it
        hears, sees_only = sees, dict.fromkeys(agents, FALSE)
    else:
        hearing = tell.listeners | {tell.speaker}
        hears = {a: nodes.constant(a in hearing) for a in agents}
        sees_only = {a: FALSE if a in hearing or tell.secret else sees[a] for a in agents}
    formulas = [nodes.of(c.formula) for c in claims]
    return Telling(
        speaker=tell.speaker,
        claims=tuple((f, c.repair) for f, c in zip(formulas, claims, strict=True)),
        sincere=tuple(nodes.conj((f, nodes.belief(tell.speaker, TRUE, f))) for f in formulas),
        hears=hears,
        sees_only=sees_only,
        presumed=tell.presumed,
        hearing=frozenset(a for a in agents if hears[a] != FALSE),
        actual=SaidCopy(0, tell.accepting, False),
    )
