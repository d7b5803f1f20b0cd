"""Actions `i:X` with assignments `+p`/`-p` (Section 5), the Section 5.1 translation
of a change in who is present into an observability action, and the general engine's
watching and telling: together, every action a story applies (`GeneralSpec`)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from tomcli.logic.formulas import Formula, GroundAtom, Sees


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


class Roster:
    """Agents numbered in the order they come (a number never changes), for Φs kept as bitmasks."""

    __slots__ = ("_number", "names")

    def __init__(self) -> None:
        self.names: list[str] = []
        self._number: dict[str, int] = {}

    def bit(self, agent: str) -> int:
        number = self._number.get(agent)
        if number is None:
            number = self._number[agent] = len(self.names)
            self.names.append(agent)
        return 1 << number

    def members(self, mask: int) -> list[str]:
        """The agents of a bitmask, lowest number first."""
        names, members = self.names, []
        while mask:
            low = mask & -mask
            members.append(names[low.bit_length() - 1])
            mask ^= low
        return members


class PresenceChange:
    """The set Φ of present agents changed because `actor` entered or left (Section 5.1).

    It is kept symbolic because its assignments range over *all* agents, and a story may
    name new agents later; `expand` produces the paper's action for a given agent set.
    Φ is given as a set, or (`among`, as a story makes them) as a bitmask over a `Roster`:
    a long story then keeps an int per entering or leaving instead of a set of everyone
    present, and `present` builds the set only when asked.  Equal iff actor and Φ are.
    """

    __slots__ = ("_actor", "_members", "_present", "_roster")  # read-only: a presence change is a value

    def __init__(self, actor: str, present: frozenset[str]) -> None:
        self._actor = actor
        self._present: frozenset[str] | None = present  # Φ, once built
        self._members = 0  # Φ as a bitmask over `_roster`, if there is one
        self._roster: Roster | None = None

    @classmethod
    def among(cls, actor: str, members: int, roster: Roster) -> PresenceChange:
        """Φ as the agents of `roster` whose bits `members` has."""
        change = cls.__new__(cls)
        change._actor, change._present, change._members, change._roster = actor, None, members, roster
        return change

    def __reduce__(self) -> tuple[type[PresenceChange], tuple[str, frozenset[str]]]:
        """Pickled (and copied) with Φ as a set, the roster left behind."""
        return PresenceChange, (self._actor, self.present)

    @property
    def actor(self) -> str:
        return self._actor

    @property
    def present(self) -> frozenset[str]:
        present = self._present
        if present is None:
            assert self._roster is not None
            present = self._present = frozenset(self._roster.members(self._members))
        return present

    @property
    def anyone(self) -> bool:
        """Whether Φ has anyone in it (an empty Φ changes no world's labels)."""
        return bool(self._members or self.present)

    def changed_since(self, before: PresenceChange | frozenset[str]) -> list[str] | frozenset[str]:
        """The agents in Φ or in an earlier Φ but not in both: mostly the actor alone, who
        entered or left (for two Φs over one roster, from their bitmasks without a set)."""
        if isinstance(before, PresenceChange):
            roster = self._roster
            if roster is not None and before._roster is roster:
                return roster.members(self._members ^ before._members)
            before = before.present
        return self.present.symmetric_difference(before)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, PresenceChange):
            return NotImplemented
        return self.actor == other.actor and self.present == other.present

    def __hash__(self) -> int:
        return hash((self.actor, self.present))

    def __repr__(self) -> str:
        return f"PresenceChange(actor={self.actor!r}, present={self.present!r})"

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


@dataclass(frozen=True, slots=True)
class WatchAction:
    """`i: ±i◁j` that starts or stops a watch; if `secret`, observed by i alone, whoever sees i.

    Its pairs (i, j) become edge conditions: from then on, whether i observes j's actions
    is decided in each world.
    """

    action: Action
    secret: bool

    def __str__(self) -> str:
        return f"{'secretly ' if self.secret else ''}{self.action}"


@dataclass(frozen=True, slots=True)
class Claim:
    """A factual claim (about where things are) and `repair`, the change that would make it true."""

    formula: Formula
    repair: frozenset[Assignment]


@dataclass(frozen=True, slots=True)
class Tell:
    """`speaker` tells `listeners` (or, if None, everyone who sees the speaker) that `claim`.

    `claim` is factual (about where things are); `repair` is the change that would make
    it true (the object moved there).  `accepting` are the hearers who trust the speaker,
    by the story's trust policy; `known` the pairs (h, l) such that hearer h can tell
    whether l trusts the speaker (the speaker and l itself always can).  A hearer who
    cannot tell presumes that l kept its mind.  `alternatives` are the other claims a
    *bystander* of a private telling (an agent who sees the speaker but does not hear)
    cannot tell from this one: it knows that something was said, not what.  A `secret` telling
    has no bystanders: whoever does not hear it sees nothing happen, as for a secret watch.

    Update (an action plausibility model with action-priority update, Baltag & Smets):
    copies of the state — the telling did not happen (for agents who did not see it);
    for each claim c a bystander cannot rule out (the real one, and if someone is a
    bystander the alternatives) and each set X of accepting hearers someone may presume,
    c was said and X accepted; and c was said, X accepted, and c was made true by a
    change the hearer missed (labels changed by c's repair, the speaker having seen that
    change: a trusting hearer takes the speaker to be sincere).  A hearer who trusts the
    speaker ranks the "said" copies of its worlds, then the "missed change" copies (an
    explanation already entertained beats a new one), and radically upgrades by "c holds
    and the speaker believes it".  Its belief therefore never becomes inconsistent: if all
    its worlds contradict c, it comes to believe a change it missed.  The speaker keeps
    its own beliefs (it may lie) and knows who believed it.  Speaker and hearers tell the
    claims apart; a bystander considers the "said" copies of its worlds for every claim,
    equally plausible, so its own beliefs about the world do not change while its beliefs
    about what the hearers now believe become uncertain where the claims disagree.
    """

    speaker: str
    listeners: frozenset[str] | None
    claim: Formula
    repair: frozenset[Assignment]
    accepting: frozenset[str]
    known: frozenset[tuple[str, str]] | None = None  # None: every hearer knows who accepts
    alternatives: tuple[Claim, ...] = ()
    secret: bool = False

    def hearers(self, seeing: frozenset[str]) -> frozenset[str]:
        """Who hears it, at a world where `seeing` see the speaker."""
        if self.listeners is not None:
            return self.listeners | {self.speaker}
        return seeing

    def bystanders(self, seeing: frozenset[str], hearers: frozenset[str]) -> frozenset[str]:
        """Who sees the speaker tell but does not hear it (no one, for an announcement or a secret)."""
        if self.listeners is None or self.secret:
            return frozenset()
        return seeing - hearers

    def presumed(self, hearer: str, accepting: frozenset[str]) -> frozenset[str]:
        """Who `hearer` takes to accept the claim, when in fact `accepting` do."""
        if self.known is None or hearer == self.speaker:
            return accepting
        return frozenset(k for k in accepting if k == hearer or (hearer, k) in self.known)

    def acceptance_sets(self, agents: Iterable[str]) -> list[frozenset[str]]:
        """The actual set of accepting hearers first, then every set some chain of presumptions reaches."""
        sets = [self.accepting]
        for current in sets:
            for agent in agents:
                presumed = self.presumed(agent, current)
                if presumed not in sets:
                    sets.append(presumed)
        return sets

    def __str__(self) -> str:
        to = "everyone who sees them" if self.listeners is None else ", ".join(sorted(self.listeners))
        return f"{self.speaker} {'secretly ' * self.secret}tells {to}: {self.claim}"


GeneralSpec = ActionSpec | WatchAction | Tell  # every action a story applies


def sight_set(action: object, atom: Sees) -> bool | None:
    """The value an action's "it happened" event gives `i ◁ j`, or None where it leaves it alone: a
    presence change of Section 5.1 sets it for the agents in Φ (true if both are, false if one is),
    a watch the sight it starts or stops, an action or witnessed change its assignment of it."""
    if isinstance(action, PresenceChange):  # `expand` without building it
        inside = (atom.observer in action.present) + (atom.observed in action.present)
        return None if inside == 0 else inside == 2
    if isinstance(action, WatchAction):
        action = action.action
    if isinstance(action, Assigning):
        return next((a.positive for a in action.assignments if a.atom == atom), None)
    return None
