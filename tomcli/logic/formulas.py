"""The epistemic language of Definition 1: atoms, observability atoms, connectives, belief.

Formulas are small frozen dataclasses.  Constants are entity names (strings, as the
story first wrote them); a `Var` stands where a query (Definition 4) leaves a constant open.
`Atom` and `Sees` are generic in what their arguments may be: `Atom[str]` is ground (it
can label a world, `GroundAtom`), `Atom[Term]` may hold variables; the types are for
mypy only, at run time both are one class.  Belief chains thousands deep are handled
without recursion: see `split_beliefs`.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Generic, TypeGuard, TypeVar, overload

VARIABLE_NAME = re.compile(r"^[xyz]\d*$")


@dataclass(frozen=True, slots=True)
class Var:
    """A query variable: `x`, `y`, `z`, optionally numbered (`x2`)."""

    name: str

    def __str__(self) -> str:
        return self.name


Term = str | Var
# What an atom's arguments are: `str` for a ground atom, `Term` where a variable may stand.
# Covariant, so a ground atom is also an atom that may hold variables (it holds none).
Arg = TypeVar("Arg", bound=Term, covariant=True)
TermT = TypeVar("TermT", bound=Term)  # one term type, inferred per call


@dataclass(frozen=True, slots=True)
class Atom(Generic[Arg]):
    """An atom `P(ω)` of first-order logic, e.g. `In(red cube, box 1)`."""

    predicate: str
    args: tuple[Arg, ...]

    def __str__(self) -> str:
        return f"{self.predicate}({', '.join(map(str, self.args))})"


@dataclass(frozen=True, slots=True)
class Sees(Generic[Arg]):
    """The observability atom `i ◁ j`: agent i sees agent j (and so observes its actions)."""

    observer: Arg
    observed: Arg

    def __str__(self) -> str:
        return f"{self.observer} ◁ {self.observed}"


GroundAtom = Atom[str] | Sees[str]  # what labels a world and what an action assigns


@dataclass(frozen=True, slots=True)
class Not:
    operand: Formula

    def __str__(self) -> str:
        return f"¬{_wrap(self.operand)}"


@dataclass(frozen=True, slots=True)
class And:
    left: Formula
    right: Formula

    def __str__(self) -> str:
        return f"{_wrap(self.left)} ∧ {_wrap(self.right)}"


@dataclass(frozen=True, slots=True)
class Or:
    """Derived: `φ ∨ ψ` is `¬(¬φ ∧ ¬ψ)`."""

    left: Formula
    right: Formula

    def __str__(self) -> str:
        return f"{_wrap(self.left)} ∨ {_wrap(self.right)}"


@dataclass(frozen=True, slots=True)
class Implies:
    """Derived: `φ → ψ` is `¬φ ∨ ψ`."""

    left: Formula
    right: Formula

    def __str__(self) -> str:
        return f"{_wrap(self.left)} → {_wrap(self.right)}"


@dataclass(frozen=True, slots=True)
class Iff:
    """Derived: `φ ↔ ψ` is `(φ → ψ) ∧ (ψ → φ)`."""

    left: Formula
    right: Formula

    def __str__(self) -> str:
        return f"{_wrap(self.left)} ↔ {_wrap(self.right)}"


@dataclass(frozen=True, slots=True, eq=False)
class Believes:
    """`B_i φ`: agent i believes φ.

    Equality and hashing walk belief chains iteratively (see `__eq__`), so a question
    nested thousands deep never exhausts Python's stack.
    """

    agent: Term
    operand: Formula

    def __str__(self) -> str:
        agents, inner = split_beliefs(self)
        prefix = " ".join(f"B_{agent}" for agent in agents)
        return f"{prefix} {_wrap(inner)}"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Believes):
            return NotImplemented
        mine, other_inner = split_beliefs(self), split_beliefs(other)
        return mine == other_inner

    def __hash__(self) -> int:
        return hash(split_beliefs(self))


Inner = Atom[Term] | Sees[Term] | Not | And | Or | Implies | Iff  # not starting with B_i
Formula = Inner | Believes
BINARY = (And, Or, Implies, Iff)


def _wrap(formula: Formula) -> str:
    return f"({formula})" if isinstance(formula, BINARY) else str(formula)


def split_beliefs(formula: Formula) -> tuple[tuple[Term, ...], Inner]:
    """`B_a B_b φ` → `((a, b), φ)` where φ does not start with a belief operator."""
    agents: list[Term] = []
    while isinstance(formula, Believes):
        agents.append(formula.agent)
        formula = formula.operand
    return tuple(agents), formula


def believes_chain(agents: Sequence[Term], formula: Formula) -> Formula:
    """`(a, b), φ` → `B_a B_b φ`, built from the inside out without recursion."""
    for agent in reversed(agents):
        formula = Believes(agent, formula)
    return formula


IN = "In"  # the predicate of where things are: `In(o, c)`


def in_atom(obj: TermT, container: TermT) -> Atom[TermT]:
    """`In(obj, container)`, the story language's one predicate (ground if both are names)."""
    return Atom(IN, (obj, container))


def terms(formula: Formula) -> Iterator[tuple[Term, bool]]:
    """Every term of the formula, with whether it stands where only an agent may."""
    stack: list[Formula] = [formula]
    while stack:
        current = stack.pop()
        if isinstance(current, Atom):
            yield from ((arg, False) for arg in current.args)
        elif isinstance(current, Sees):
            yield current.observer, True
            yield current.observed, True
        elif isinstance(current, Believes):
            yield current.agent, True
            stack.append(current.operand)
        elif isinstance(current, Not):
            stack.append(current.operand)
        else:
            stack.extend((current.right, current.left))


@overload
def is_ground(atom: Atom[Term]) -> TypeGuard[Atom[str]]: ...
@overload
def is_ground(atom: Sees[Term]) -> TypeGuard[Sees[str]]: ...
def is_ground(atom: Atom[Term] | Sees[Term]) -> bool:
    """No variable stands in the atom, so it can be looked up in a world's label."""
    # Exact type tests (Var has no subclasses): every evaluation of an atom passes here.
    if isinstance(atom, Sees):
        return type(atom.observer) is not Var and type(atom.observed) is not Var
    return Var not in map(type, atom.args)


def variables(formula: Formula) -> tuple[Var, ...]:
    """The free variables in order of first appearance."""
    seen: dict[Var, None] = {}
    for term, _ in terms(formula):
        if isinstance(term, Var):
            seen.setdefault(term)
    return tuple(seen)


def map_terms(formula: Formula, change: Callable[[Term], Term]) -> Formula:
    """The formula with every term t replaced by `change(t)`."""
    agents, inner = split_beliefs(formula)
    if agents:
        return believes_chain([change(a) for a in agents], map_terms(inner, change))
    if isinstance(inner, Atom):
        return Atom(inner.predicate, tuple(change(a) for a in inner.args))
    if isinstance(inner, Sees):
        return Sees(change(inner.observer), change(inner.observed))
    if isinstance(inner, Not):
        return Not(map_terms(inner.operand, change))
    return type(inner)(map_terms(inner.left, change), map_terms(inner.right, change))


def substitute(formula: Formula, values: Mapping[Var, str]) -> Formula:
    """φ(c1, …, cn): replace each variable by its constant."""
    return map_terms(formula, lambda t: values.get(t, t) if isinstance(t, Var) else t)
