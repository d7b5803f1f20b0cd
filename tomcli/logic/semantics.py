"""Truth of a formula at a point of a Kripke structure (Definition 2).

Both engines evaluate through `holds`: the explicit one at worlds of an epistemic model,
the fast one at "views" (sets of agents).  `i ◁ i` is true everywhere, as the paper assumes.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol, TypeVar

from tomcli.logic.formulas import (
    And,
    Atom,
    Believes,
    Formula,
    GroundAtom,
    Iff,
    Implies,
    Not,
    Or,
    Sees,
    Var,
    is_ground,
    split_beliefs,
)

Point = TypeVar("Point")


class Frame(Protocol[Point]):
    """What evaluation needs of a model: atom labels and accessibility."""

    def value(self, point: Point, atom: GroundAtom) -> bool: ...

    def successors(self, point: Point, agent: str) -> Iterable[Point]: ...


class OpenFormulaError(ValueError):
    """A formula with a free variable was evaluated; queries substitute first."""


def holds(frame: Frame[Point], point: Point, formula: Formula) -> bool:
    """(M, w) ⊨ φ.  Belief chains are followed iteratively, whatever their depth."""
    if isinstance(formula, Believes):
        agents, inner = split_beliefs(formula)
        frontier = {point}
        for agent in agents:
            if isinstance(agent, Var):
                raise OpenFormulaError(f"free variable {agent}")
            frontier = {nxt for current in frontier for nxt in frame.successors(current, agent)}
        return all(holds(frame, world, inner) for world in frontier)
    if isinstance(formula, Sees):
        if not is_ground(formula):
            raise OpenFormulaError("free variable in an observability atom")
        return formula.observer == formula.observed or frame.value(point, formula)
    if isinstance(formula, Atom):
        if not is_ground(formula):
            raise OpenFormulaError("free variable in an atom")
        return frame.value(point, formula)
    if isinstance(formula, Not):
        return not holds(frame, point, formula.operand)
    left = holds(frame, point, formula.left)
    if isinstance(formula, And):
        return left and holds(frame, point, formula.right)
    if isinstance(formula, Or):
        return left or holds(frame, point, formula.right)
    if isinstance(formula, Implies):
        return (not left) or holds(frame, point, formula.right)
    if isinstance(formula, Iff):
        return left == holds(frame, point, formula.right)
    raise TypeError(f"not a formula: {formula!r}")
