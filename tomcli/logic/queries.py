"""Model queries (Definition 4): `φ(x1, …, xn)^s`, the tuples of constants making φ true.

Trying every tuple of `(O ∪ A)^n` costs `|O ∪ A|^n` evaluations, which an office of a
hundred agents makes slow.  Definition 4's answer is kept exactly with two observations:

- If no atom true in any world has constant c at the argument where a variable x stands,
  then every atom φ(…, c, …) gets from x is false in every world, whatever c is.  All such
  constants of x are alike: one of them is evaluated, and stands for them all (a *cell*).
- A conjunction is true of a tuple iff each conjunct is true of its part of it, so each
  conjunct is solved over its own variables only and the answers are joined; conjuncts
  that share no variable are a product, counted before anything is listed.

- A disjunction is true of a tuple iff some disjunct is true of its part of it: each disjunct
  is solved over its own variables, and the tuples none makes true are counted by joining
  where each is false (a product again where they share no variable), so that the answer's
  size is known before its tuples are listed.

An answer is kept as rows of cells (sets of constants) until it is listed, so that its size
is known first: one with more than `MAX_TUPLES` tuples is refused with that size.  A formula
that would have to be tried on more than `MAX_TRIED` tuples of cells is refused before any is.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from itertools import product
from math import prod

from tomcli.errors import TomError
from tomcli.logic.formulas import (
    BINARY,
    And,
    Atom,
    Formula,
    Not,
    Or,
    Var,
    split_beliefs,
    substitute,
    terms,
    variables,
)

Occurs = Callable[[str, int], Iterable[str]]
Cell = frozenset[str]  # constants a variable may take that the query cannot tell apart
MAX_TUPLES = 100_000  # an answer longer than this is refused, not listed
MAX_TRIED = 1_000_000  # a formula tried on more tuples of cells than this is refused, not tried


@dataclass(frozen=True)
class Relation:
    """Tuples over `variables`: the union of the products of each row's cells (rows are disjoint)."""

    variables: tuple[Var, ...]
    rows: tuple[tuple[Cell, ...], ...]

    @property
    def size(self) -> int:
        return sum(prod(len(cell) for cell in row) for row in self.rows)

    def joined(self, other: Relation) -> Relation:
        """The tuples on which both agree: shared variables take the cells' intersections."""
        extra = tuple(v for v in other.variables if v not in self.variables)
        shared = [(self.variables.index(v), k) for k, v in enumerate(other.variables) if v in self.variables]
        rest = [k for k, v in enumerate(other.variables) if v in extra]
        rows = []
        alike, wide = _by_constants(other.rows, [k for _, k in shared])
        for mine in self.rows:
            key = _constants_of(mine, [at for at, _ in shared])
            for theirs in other.rows if key is None else [*alike.get(key, ()), *wide]:
                row = list(mine)
                for at, k in shared:
                    row[at] = mine[at] & theirs[k]
                if all(row[at] for at, _ in shared):
                    rows.append((*row, *(theirs[k] for k in rest)))
        return Relation(self.variables + extra, tuple(rows))

    def tuples(self) -> Iterator[tuple[str, ...]]:
        for row in self.rows:
            yield from product(*(sorted(cell) for cell in row))


def _constants_of(row: tuple[Cell, ...], places: list[int]) -> tuple[str, ...] | None:
    """The one constant of each of the row's cells at `places`, or None if one of them has several."""
    if all(len(row[at]) == 1 for at in places):
        return tuple(next(iter(row[at])) for at in places)
    return None


def _by_constants(
    rows: tuple[tuple[Cell, ...], ...], places: list[int]
) -> tuple[dict[tuple[str, ...], list[tuple[Cell, ...]]], list[tuple[Cell, ...]]]:
    """The rows by their constants at `places` (`_constants_of`), and apart those with a wider cell
    there: a join looks a row up among the first rather than trying every row (time linear in
    the rows, where it was their product: thousands of agents or objects made it minutes)."""
    alike: dict[tuple[str, ...], list[tuple[Cell, ...]]] = {}
    wide: list[tuple[Cell, ...]] = []
    for row in rows:
        key = _constants_of(row, places)
        if key is None:
            wide.append(row)
        else:
            alike.setdefault(key, []).append(row)
    return alike, wide


def answer(
    holds: Callable[[Formula], bool],
    query: Formula,
    constants: Iterable[str],
    agents: Iterable[str],
    occurs: Occurs | None = None,
) -> set[tuple[str, ...]]:
    """Every `(c1, …, cn) ∈ (O ∪ A)^n` with `s ⊨ φ(c1, …, cn)`.

    A variable standing where only an agent may (`B_x`, `x ◁ y`) ranges over agents only,
    since anything else there would not be a formula.  `occurs(P, k)` (an engine's
    `constants_at`), when given, lets constants that no true atom has there be tried once.
    Raises `TomError` (with the count) for an answer of more than `MAX_TUPLES` tuples.
    """
    open_vars = variables(query)
    agent_vars = {t for t, agent_only in terms(query) if agent_only and isinstance(t, Var)}
    only_agents = frozenset(agents)
    everything = frozenset(constants) | only_agents

    def cells(var: Var, formula: Formula) -> list[Cell]:
        if var in agent_vars or occurs is None:
            return [frozenset({c}) for c in sorted(only_agents if var in agent_vars else everything)]
        seen: set[str] = set()
        for predicate, position in _argument_places(formula).get(var, ()):
            seen.update(occurs(predicate, position))
        seen &= everything
        others = everything - seen
        return [frozenset({c}) for c in sorted(seen)] + ([others] if others else [])

    def domain(var: Var) -> Cell:
        return only_agents if var in agent_vars else everything

    def split(formula: Formula, both: bool = True) -> tuple[Relation, Relation]:
        """The tuples of cells of the formula's own variables that make it true, and (if `both`)
        those that do not."""
        own = variables(formula)
        each = [cells(var, formula) for var in own]
        _refuse_past(prod(map(len, each)), MAX_TRIED, "tuples of constants to try", TRY_FEWER)
        true: list[tuple[Cell, ...]] = []
        false: list[tuple[Cell, ...]] = []
        for row in product(*each):
            substituted = substitute(formula, {var: min(cell) for var, cell in zip(own, row, strict=True)})
            if holds(substituted):
                true.append(row)
            elif both:
                false.append(row)
        return Relation(own, tuple(true)), Relation(own, tuple(false))

    def solved(formula: Formula) -> Relation:
        """Its true tuples; a disjunction whose disjuncts do not all have its variables, by `_either`
        (one whose disjuncts all have them costs as much either way: it is tried whole)."""
        disjuncts, own = _disjuncts(formula), variables(formula)
        if all(len(variables(disjunct)) == len(own) for disjunct in disjuncts):
            return split(formula, both=False)[0]
        return _either([split(disjunct) for disjunct in disjuncts], own, domain)

    components: list[Relation] = []
    for group in _connected(_conjuncts(query)):
        if not variables(group[0]):
            if not all(holds(conjunct) for conjunct in group):
                return set()
            continue
        relation = solved(group[0])
        for conjunct in group[1:]:
            relation = relation.joined(solved(conjunct))
        components.append(relation)
    _refuse_past(prod(relation.size for relation in components))
    order = [var for relation in components for var in relation.variables]
    place = [order.index(var) for var in open_vars]
    return {
        tuple(flat[k] for k in place)
        for parts in product(*(list(relation.tuples()) for relation in components))
        for flat in [tuple(c for part in parts for c in part)]
    }


TRY_FEWER = "name some of its constants, or ask it in parts"


def _refuse_past(size: int, bound: int | None = None, what: str = "answers", hint: str = "") -> None:
    """Refuse (`TomError`, with the count) a query whose answers (more than `MAX_TUPLES` unless
    `bound` says), or whose tuples to try, are too many."""
    bound = MAX_TUPLES if bound is None else bound
    if size > bound:
        listed = "that are listed" if what == "answers" else "that are tried"
        raise TomError(
            f"this query has {size:,} {what}, more than the {bound:,} {listed}",
            hint=hint or "name some of its constants instead of asking for every one",
        )


def _either(
    disjuncts: list[tuple[Relation, Relation]], own: tuple[Var, ...], domain: Callable[[Var], Cell]
) -> Relation:
    """The tuples over `own` that some disjunct (its true and false tuples, over its own variables)
    makes true: counted first, as every tuple but those all the disjuncts make false, then listed."""
    none = 1
    for group in _connected_relations([false for _, false in disjuncts]):
        joined = group[0]
        for relation in group[1:]:
            joined = joined.joined(relation)
        none *= joined.size
    _refuse_past(prod(len(domain(var)) for var in own) - none)
    listed: set[tuple[str, ...]] = set()
    for true, _ in disjuncts:
        extra = tuple(var for var in own if var not in true.variables)
        extended = Relation(
            true.variables + extra, tuple((*row, *(domain(var) for var in extra)) for row in true.rows)
        )
        place = [extended.variables.index(var) for var in own]
        listed.update(tuple(flat[k] for k in place) for flat in extended.tuples())
    return Relation(own, tuple(tuple(frozenset({c}) for c in row) for row in sorted(listed)))


def _connected_relations(relations: list[Relation]) -> list[list[Relation]]:
    """Relations grouped so that those sharing a variable (directly or not) are together."""
    groups: list[tuple[set[Var], list[Relation]]] = []
    for relation in relations:
        own = set(relation.variables)
        touching = [g for g in groups if g[0] & own]
        merged = (own.union(*(g[0] for g in touching)), [r for g in touching for r in g[1]] + [relation])
        groups = [g for g in groups if not g[0] & own] + [merged]
    return [members for _, members in groups]


def _disjuncts(query: Formula) -> list[Formula]:
    """`φ1 ∨ φ2 ∨ …` as its disjuncts (a formula that is no disjunction is its one disjunct)."""
    if isinstance(query, Or):
        return _disjuncts(query.left) + _disjuncts(query.right)
    return [query]


def _conjuncts(query: Formula) -> list[Formula]:
    """`φ1 ∧ φ2 ∧ …` as its conjuncts (a formula that is no conjunction is its one conjunct)."""
    if isinstance(query, And):
        return _conjuncts(query.left) + _conjuncts(query.right)
    return [query]


def _connected(conjuncts: list[Formula]) -> list[list[Formula]]:
    """Conjuncts grouped so that those sharing a variable (directly or not) are together;
    the closed ones form one group of their own."""
    closed = [c for c in conjuncts if not variables(c)]
    groups: list[tuple[set[Var], list[Formula]]] = []
    for conjunct in conjuncts:
        own = set(variables(conjunct))
        if not own:
            continue
        touching = [g for g in groups if g[0] & own]
        merged = (own.union(*(g[0] for g in touching)), [f for g in touching for f in g[1]] + [conjunct])
        groups = [g for g in groups if not g[0] & own] + [merged]
    return ([closed] if closed else []) + [formulas for _, formulas in groups]


def _argument_places(query: Formula) -> dict[Var, set[tuple[str, int]]]:
    """For each variable, the (predicate, argument position) pairs where it stands."""
    places: dict[Var, set[tuple[str, int]]] = {}
    stack = [query]
    while stack:
        _, current = split_beliefs(stack.pop())
        if isinstance(current, Atom):
            for position, arg in enumerate(current.args):
                if isinstance(arg, Var):
                    places.setdefault(arg, set()).add((current.predicate, position))
        elif isinstance(current, Not):
            stack.append(current.operand)
        elif isinstance(current, BINARY):
            stack.extend((current.left, current.right))
    return places
