"""Actions `i:X` with assignments `+p`/`-p` (Section 5), and the Section 5.1 translation
of a change in who is present into an observability action."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from tomcli.logic.formulas import GroundAtom, Sees


@dataclass(frozen=True, slots=True)
class Assignment:
    """`+p` (make p true) or `-p` (make p false)."""

    atom: GroundAtom
    positive: bool

    def __str__(self) -> str:
        return f"{'+' if self.positive else '-'}{self.atom}"


class Assigning:
    """What an action and a witnessed change share: assignments X, and what X does to a world
    (`Action` and `Witnessed` are its only kinds: one `isinstance` test asks for either)."""

    __slots__ = ()
    assignments: frozenset[Assignment]

    def apply_to(self, labels: frozenset[GroundAtom]) -> frozenset[GroundAtom]:
        """`(L(w) ∪ {p | +p ∈ X}) − {p | -p ∈ X}` (Definition 3, the c2 copy)."""
        added = {a.atom for a in self.assignments if a.positive}
        removed = {a.atom for a in self.assignments if not a.positive}
        return (labels | added) - removed


@dataclass(frozen=True, slots=True)
class Action(Assigning):
    """`i:X`: agent i brings about the assignments X."""

    actor: str
    assignments: frozenset[Assignment]

    def __str__(self) -> str:
        listed = ", ".join(sorted(map(str, self.assignments)))
        return f"{self.actor}: {{{listed}}}"


@dataclass(frozen=True, slots=True)
class Witnessed(Assigning):
    """X with no agent acting, observed by exactly `observers` (a narrated fact, seen by those present).

    Definition 3 with the observer set `{k | s ⊨ k ◁ i} ∪ obs(X)` given instead of computed:
    observers move to the copy where X happened, everyone else to the copy where nothing did.
    """

    assignments: frozenset[Assignment]
    observers: frozenset[str]

    def __str__(self) -> str:
        listed = ", ".join(sorted(map(str, self.assignments)))
        return f"{{{listed}}} seen by {{{', '.join(sorted(self.observers))}}}"


def obs(assignments: Iterable[Assignment]) -> frozenset[str]:
    """Agents whose observational abilities X changes: `{i | ±(i ◁ j) ∈ X}`."""
    return frozenset(a.atom.observer for a in assignments if isinstance(a.atom, Sees))


@dataclass(frozen=True, slots=True)
class PresenceChange:
    """The set Φ of present agents changed because `actor` entered or left (Section 5.1).

    It is kept symbolic because its assignments range over *all* agents, and a story may
    name new agents later; `expand` produces the paper's action for a given agent set.
    """

    actor: str
    present: frozenset[str]

    def expand(self, agents: Iterable[str]) -> Action:
        """`i: {+j◁k | j,k ∈ Φ} ∪ {-j◁k | (j,k) ∈ Φ×(A−Φ) ∪ (A−Φ)×Φ}` (reflexive atoms implicit).

        The paper's worked α4 and α10 (Section 6.2) also list `-j◁k` for pairs both outside Φ;
        those atoms are already false in every world reachable here (presence changes with
        Φ ≠ ∅ are observed by everyone), so leaving them out changes no answer.
        """
        absent = frozenset(agents) - self.present
        made_true = {Assignment(Sees(j, k), True) for j in self.present for k in self.present if j != k}
        made_false = {Assignment(Sees(j, k), False) for j in self.present for k in absent} | {
            Assignment(Sees(k, j), False) for j in self.present for k in absent
        }
        return Action(self.actor, frozenset(made_true | made_false))


ActionSpec = Action | PresenceChange | Witnessed
