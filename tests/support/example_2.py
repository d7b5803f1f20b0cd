"""Example 2 of the paper (s4 of Figure 3), built by hand: the model the logic tests share."""

from __future__ import annotations

from collections.abc import Iterable

from tomcli.logic.formulas import GroundAtom, Var, in_atom
from tomcli.logic.models import EpistemicModel, EpistemicState

X, Y = Var("x"), Var("y")
CUBE = "red cube"
IN_BOX_1, IN_BOX_2 = in_atom(CUBE, "box 1"), in_atom(CUBE, "box 2")
W_L, W_R = 0, 1


def example_2(sight: Iterable[GroundAtom] = ()) -> EpistemicState:
    """s4: the cube is in box 2 (w_l, actual), but A's only possibility is w_r (box 1); `sight`
    holds in both worlds (who sees whom)."""
    seen = frozenset(sight)
    model = EpistemicModel(
        worlds=(W_L, W_R),
        relations={"A": frozenset({(W_L, W_R), (W_R, W_R)}), "B": frozenset({(W_L, W_L), (W_R, W_R)})},
        labels={W_L: frozenset({IN_BOX_2, *seen}), W_R: frozenset({IN_BOX_1, *seen})},
    )
    return EpistemicState(model, W_L)
