"""Model queries (Definition 4): `φ(x1, …, xn)^s`, the tuples of constants making φ true.

Trying every tuple of `(O ∪ A)^n` costs `|O ∪ A|^n` evaluations, which an office of a
hundred agents makes slow.  Definition 4's answer is kept exactly with one observation:
if no atom true in any world has constant c at the argument where a variable x stands,
then every atom φ(…, c, …) gets from x is false in every world, whatever c is.  All such
constants of x are alike: one of them is evaluated, and stands for them all.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from itertools import product

from tomcli.logic.formulas import BINARY, Atom, Formula, Not, Var, split_beliefs, substitute, terms, variables

Occurs = Callable[[str, int], Iterable[str]]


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
    """
    open_vars = variables(query)
    agent_vars = {t for t, agent_only in terms(query) if agent_only and isinstance(t, Var)}
    only_agents = set(agents)
    everything = set(constants) | only_agents
    places = _argument_places(query) if occurs is not None else {}
    domains: list[list[str]] = []
    alike: dict[int, tuple[str, set[str]]] = {}  # variable number -> representative, whom it stands for
    for number, var in enumerate(open_vars):
        if var in agent_vars or occurs is None:
            domains.append(sorted(only_agents if var in agent_vars else everything))
            continue
        seen: set[str] = set()
        for predicate, position in places[var]:
            seen.update(occurs(predicate, position))
        seen &= everything
        others = everything - seen
        domain = sorted(seen)
        if others:
            alike[number] = (min(others), others)
            domain.append(alike[number][0])
        domains.append(domain)
    found: set[tuple[str, ...]] = set()
    for values in product(*domains):
        if holds(substitute(query, dict(zip(open_vars, values, strict=True)))):
            choices = [
                sorted(alike[k][1]) if k in alike and v == alike[k][0] else [v] for k, v in enumerate(values)
            ]
            found.update(product(*choices))
    return found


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
