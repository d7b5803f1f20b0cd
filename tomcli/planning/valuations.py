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

`Distances` settles, from each valuation asked about, every valuation it reaches that no earlier
question settled (Dijkstra backwards from the goal valuations and from the settled ones at the
edge): cheap per valuation, and most of a small problem's valuations are asked about sooner or
later.  Where that would make too many (they grow with the fourth power of the cells in path
finding with four agents), it answers by A* instead, remembering for the whole run what each
search learns: the exact cost of every valuation on the plan it finds (a later search
that reaches one stops there), and a better lower bound for every valuation it expanded (as
Adaptive A* does).  The valuations a policy search asks about are mostly one action apart, so most
searches end within a few steps on a plan found before.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from tomcli.planning.mastar import All, Any_, B, C, Formula, Lit, Neg, propositional

Valued = Callable[[int], bool]  # a formula's truth on a valuation (a bit mask)
LIMIT = 50_000  # the most valuations one search expands before it answers a lower bound instead
SETTLED = 1_500_000  # the most valuations settled whole-component before A* takes over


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
        case Neg(operand) if propositional(operand):
            inner = objective(operand, bit, truthful)
            return (0, 0, [lambda v: not inner(v)]) if inner is not None else (0, 0, [lambda v: False])
    return 0, 0, []  # a negated belief: true, as far as this bound knows


def rule(
    precondition: Formula, adds: int, deletes: int, cost: int, bit: Callable[[str], int], truthful: bool
) -> Rule:
    """An event's change of valuation, its precondition read objectively."""
    positive, negative, rest = _parts(precondition, bit, truthful)
    other: Valued | None = (lambda v: all(t(v) for t in rest)) if rest else None
    return Rule(positive, negative, other, adds, deletes, cost)


class Distances:
    """The cheapest classical plan's cost from each valuation asked about (None: no plan), settled
    whole-component up to `settled` valuations in all, then by A*; answers are kept for the whole
    run.  `estimate` is A*'s admissible heuristic (None: no plan).  A search past `limit`
    expansions stops and answers the least f it had open, still a lower bound (A* with reopening
    always has a node of a cheapest plan open, at its cheapest g)."""

    def __init__(
        self,
        rules: Sequence[Rule],
        goal: Valued | None,
        estimate: Callable[[int], int | None] = lambda v: 0,
        limit: int = LIMIT,
        settled: int = SETTLED,
    ) -> None:
        self.goal = goal or (lambda v: True)
        self.estimate = estimate
        self.limit, self.settled = limit, settled
        self.exhausted = False  # a component was found too large to settle: A* from then on
        self.known: dict[int, int | None] = {}  # exact costs
        self.lower: dict[int, int] = {}  # lower bounds learnt from earlier searches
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
        if valuation in self.known or self._settle(valuation):
            return self.known[valuation]
        return self._search(valuation)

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

    def _h(self, valuation: int) -> int | None:
        """The best lower bound known: exact if settled, else the larger of the heuristic and what
        earlier searches learnt."""
        if valuation in self.known:
            return self.known[valuation]
        bound = self.lower.get(valuation)
        if bound is None:
            first = self.estimate(valuation)
            if first is None:
                self.known[valuation] = None
                return None
            bound = self.lower[valuation] = first
        return bound

    def _settle(self, start: int) -> bool:
        """Every valuation reached from `start` and not settled before, settled (Dijkstra backwards
        from the goal valuations and from the settled ones at the edge); False if that would make
        more than `settled` in all (nothing is then kept, and A* answers from then on)."""
        if self.exhausted:
            return False
        known, goal = self.known, self.goal
        fresh: dict[int, list[tuple[int, int]]] = {start: []}  # unsettled valuation -> predecessors
        best: dict[int, int] = {}
        frontier = [start]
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
                    if len(fresh) + len(known) >= self.settled:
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

    def _search(self, start: int) -> int | None:
        """A* from `start`: it ends at a goal valuation or at one whose exact cost is known (then
        its f is a plan's cost and no open node promises less).  Every node on the plan found is
        then settled, and each node expanded learns cost ≥ (the plan's cost − its g).  A node is
        queued with its parent's h less the step (a lower bound too: the parent's cost is at most
        the step plus the node's) and given its own h only when it comes first."""
        first = self._h(start)
        if first is None:
            return None
        known, lower, goal = self.known, self.lower, self.goal
        best = {start: 0}
        parent: dict[int, int] = {}
        queue = [(first, 0, start, True)]
        closed: list[int] = []
        while queue:
            f, g, here, ready = heapq.heappop(queue)
            if g > best[here]:
                continue
            exact = 0 if goal(here) else known.get(here)
            if exact is not None:
                total = g + exact
                self._learn(total, closed, best)
                step = here
                while True:  # the plan's nodes: their costs are now exact
                    known[step] = total - best[step]
                    if step == start:
                        return total
                    step = parent[step]
            if not ready:
                h = self._h(here)
                if h is None:
                    continue
                if g + h > f:
                    heapq.heappush(queue, (g + h, g, here, True))
                    continue
            if len(closed) >= self.limit:
                self._learn(f, closed, best)
                return f
            closed.append(here)
            for cost, there in self.successors(here):
                if g + cost >= best.get(there, g + cost + 1):
                    continue
                if there in known:
                    h, now = known[there], True
                    if h is None:
                        continue
                else:
                    h, now = max(f - g - cost, lower.get(there, 0), 0), there in lower
                best[there] = g + cost
                parent[there] = here
                heapq.heappush(queue, (g + cost + h, g + cost, there, now))
        for here in closed:  # nothing reachable reaches the goal
            known[here] = None
        return None

    def _learn(self, least: int, closed: list[int], best: dict[int, int]) -> None:
        """Every plan from the start costs at least `least`, so one from a node reached at g costs
        at least `least` − g."""
        lower = self.lower
        for here in closed:
            if least - best[here] > lower.get(here, 0):
                lower[here] = least - best[here]


def _bits(mask: int) -> list[int]:
    """The positions of a mask's set bits, lowest first."""
    return [b for b in range(mask.bit_length()) if mask >> b & 1]
