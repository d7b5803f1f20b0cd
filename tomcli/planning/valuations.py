"""Exact classical costs over valuations: a lower bound for policy search that sees interactions.

Every branch of an implicitly coordinated policy is a sequence of actions, and the one on which a
global state's designated world is what happens is a classical plan from that world's valuation
(where every agent considers the actual world possible, its outcome is one of the branches).  So
the cheapest classical plan from a valuation to the goal's objective content is a lower bound on
what any policy from a state designated there costs.  Unlike a delete relaxation it sees what one
actor's action takes from another (a corridor cell taken, a door closed).

Formulas are read on valuations alone (`objective`): literals as they are, belief `B_i φ` and
common belief `C_G φ` as φ where relations are reflexive (then they imply φ in the world itself),
and every other modal part, and any negation of one, as true; each is then implied by the formula
it stands for, so preconditions and goal are weaker and a plan of the original is a plan here.

`Distances` finds the costs by exploring, from each valuation asked about, every valuation it
reaches that no earlier question has settled, then Dijkstra backwards from the goal valuations and
from the settled ones at the edge: once settled a valuation's cost is final (everything it reaches
is settled too), so the work of a whole planning run is at most one visit to each valuation.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from tomcli.planning.mastar import All, Any_, B, C, Formula, Lit, Neg

Valued = Callable[[int], bool]  # a formula's truth on a valuation (a bit mask)
LIMIT = 2_000_000  # the most valuations a run settles before it stops looking (the bound is then 0)


@dataclass(frozen=True, slots=True)
class Rule:
    """One way a valuation changes: what it needs true and false (and any other test), what it
    adds and deletes, and what it costs."""

    positive: int
    negative: int
    other: Valued | None
    adds: int
    deletes: int
    cost: int


def objective(formula: Formula, bit: Callable[[str], int], truthful: bool) -> Valued | None:
    """A test on valuations that every world where the formula holds passes (None: always true):
    its objective content, belief read as truth where `truthful` (relations reflexive)."""
    positive, negative, rest = _parts(formula, bit, truthful)
    if not positive and not negative and not rest:
        return None
    return lambda v: v & positive == positive and not v & negative and all(t(v) for t in rest)


def _parts(formula: Formula, bit: Callable[[str], int], truthful: bool) -> tuple[int, int, list[Valued]]:
    """A conjunction's literals as masks (needed true, needed false) and its other tests."""
    match formula:
        case Lit(fluent, sign):
            return (bit(fluent), 0, []) if sign else (0, bit(fluent), [])
        case All(operands):
            positive = negative = 0
            rest: list[Valued] = []
            for part in operands:
                more, less, tests = _parts(part, bit, truthful)
                positive, negative = positive | more, negative | less
                rest += tests
            return positive, negative, rest
        case Any_(operands):
            each = [objective(part, bit, truthful) for part in operands]
            options = [t for t in each if t is not None]
            if len(options) < len(each):  # a disjunct always true: so is the disjunction
                return 0, 0, []
            return 0, 0, [lambda v: any(t(v) for t in options)]
        case B(_, operand) | C(_, operand):
            return _parts(operand, bit, truthful) if truthful else (0, 0, [])
        case Neg(Lit(fluent, sign)):
            return _parts(Lit(fluent, not sign), bit, truthful)
        case Neg(operand) if _objective(operand):
            inner = objective(operand, bit, truthful)
            return (0, 0, [lambda v: not inner(v)]) if inner is not None else (0, 0, [lambda v: False])
    return 0, 0, []  # a negated belief: true, as far as this bound knows


def _objective(formula: Formula) -> bool:
    """Does the formula speak of the valuation only (no belief in it)?"""
    match formula:
        case Lit():
            return True
        case Neg(operand):
            return _objective(operand)
        case All(operands) | Any_(operands):
            return all(_objective(part) for part in operands)
    return False


def rule(
    precondition: Formula, adds: int, deletes: int, cost: int, bit: Callable[[str], int], truthful: bool
) -> Rule:
    """An event's change of valuation, its precondition read objectively."""
    positive, negative, rest = _parts(precondition, bit, truthful)
    other: Valued | None = (lambda v: all(t(v) for t in rest)) if rest else None
    return Rule(positive, negative, other, adds, deletes, cost)


class Distances:
    """The cheapest classical plan's cost from each valuation asked about (None: no plan), each
    valuation settled once for the whole run; past `limit` valuations it stops (`exhausted`)."""

    def __init__(self, rules: Sequence[Rule], goal: Valued | None, limit: int = LIMIT) -> None:
        self.goal = goal or (lambda v: True)
        self.limit = limit
        self.known: dict[int, int | None] = {}
        self.exhausted = False
        # Each rule is filed under one atom it needs true, the one fewest rules need (a valuation
        # then tries only the rules filed under its atoms); a rule that needs none, everywhere.
        need: dict[int, int] = {}
        for r in rules:
            for b in _bits(r.positive):
                need[b] = need.get(b, 0) + 1
        self.filed: dict[int, list[Rule]] = {}
        self.everywhere: list[Rule] = []
        for r in rules:
            atoms = _bits(r.positive)
            if atoms:
                self.filed.setdefault(1 << min(atoms, key=need.__getitem__), []).append(r)
            else:
                self.everywhere.append(r)
        self.keys = sum(self.filed)

    def __call__(self, valuation: int) -> int | None:
        if valuation not in self.known and not self._settle(valuation):
            return 0
        return self.known[valuation]

    def successors(self, valuation: int) -> list[tuple[int, int]]:
        """(cost, valuation) for each rule that applies."""
        found = []
        keys = valuation & self.keys
        candidates = list(self.everywhere)
        while keys:
            low = keys & -keys
            keys ^= low
            candidates += self.filed[low]
        for r in candidates:
            if (
                valuation & r.positive == r.positive
                and not valuation & r.negative
                and (r.other is None or r.other(valuation))
            ):
                found.append((r.cost, (valuation & ~r.deletes) | r.adds))
        return found

    def _settle(self, start: int) -> bool:
        """Every valuation reached from `start` and not settled before, settled; False if there are
        more than the limit allows (nothing is then kept)."""
        if self.exhausted:
            return False
        known, goal = self.known, self.goal
        fresh: dict[int, list[tuple[int, int]]] = {}  # unsettled valuation -> its predecessors
        best: dict[int, int] = {}
        frontier = [start]
        fresh[start] = []
        while frontier:
            here = frontier.pop()
            if goal(here):
                best[here] = 0
                continue
            for cost, there in self.successors(here):
                if there in known:
                    settled = known[there]
                    if settled is not None and cost + settled < best.get(here, cost + settled + 1):
                        best[here] = cost + settled
                    continue
                if there not in fresh:
                    if len(fresh) + len(known) >= self.limit:
                        self.exhausted = True
                        return False
                    fresh[there] = []
                    frontier.append(there)
                fresh[there].append((cost, here))
        queue = [(cost, v) for v, cost in best.items()]
        heapq.heapify(queue)
        while queue:
            cost, v = heapq.heappop(queue)
            if v in known:
                continue
            known[v] = cost
            for step, u in fresh[v]:
                if u not in known and cost + step < best.get(u, cost + step + 1):
                    best[u] = cost + step
                    heapq.heappush(queue, (cost + step, u))
        for v in fresh:
            known.setdefault(v, None)
        return True


def _bits(mask: int) -> list[int]:
    """The positions of a mask's set bits, lowest first."""
    return [b for b in range(mask.bit_length()) if mask >> b & 1]
