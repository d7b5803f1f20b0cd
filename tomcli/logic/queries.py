"""Model queries (Definition 4): `φ(x1, …, xn)^s`, the tuples of constants making φ true."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from itertools import product

from tomcli.logic.formulas import Formula, Var, substitute, terms, variables


def answer(
    holds: Callable[[Formula], bool],
    query: Formula,
    constants: Iterable[str],
    agents: Iterable[str],
) -> set[tuple[str, ...]]:
    """Every `(c1, …, cn) ∈ (O ∪ A)^n` with `s ⊨ φ(c1, …, cn)`.

    A variable standing where only an agent may (`B_x`, `x ◁ y`) ranges over agents only,
    since anything else there would not be a formula.
    """
    open_vars = variables(query)
    agent_vars = {t for t, agent_only in terms(query) if agent_only and isinstance(t, Var)}
    everything = sorted(set(constants) | set(agents))
    only_agents = sorted(set(agents))
    domains = [only_agents if v in agent_vars else everything for v in open_vars]
    return {
        values
        for values in product(*domains)
        if holds(substitute(query, dict(zip(open_vars, values))))
    }
