"""The Sally–Anne task as the engines take it (Definition 3's actions, Section 5.1's presence
change) and the belief chains its end state decides, for the engines' own tests."""

from __future__ import annotations

from tomcli.logic.actions import Action, Assignment, PresenceChange
from tomcli.logic.formulas import Believes, Not, Sees, in_atom

IN_1, IN_2 = in_atom("cube", "box 1"), in_atom("cube", "box 2")
SEEING = [Sees("A", "B"), Sees("B", "A")]
SALLY_ANNE = [
    Action("A", frozenset({Assignment(IN_1, True)})),
    PresenceChange("A", frozenset({"B"})),
    Action("B", frozenset({Assignment(IN_1, False), Assignment(IN_2, True)})),
]
CHAINS = [
    IN_2,
    Believes("A", IN_1),
    Believes("B", IN_2),
    Believes("B", Believes("A", IN_1)),
    Not(Believes("A", IN_2)),
]
