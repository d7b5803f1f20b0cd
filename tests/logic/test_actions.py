"""Actions `i:X` (Section 5): assignments, their effect on a label, obs(X), Section 5.1's presence action."""

from __future__ import annotations

import copy
import dataclasses
import pickle

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tomcli.logic.actions import (
    Action,
    Assignment,
    PresenceChange,
    Roster,
    WatchAction,
    Witnessed,
    obs,
    sight_set,
)
from tomcli.logic.formulas import GroundAtom, Sees, in_atom

IN_BASKET, IN_BOX = in_atom("marble", "basket"), in_atom("marble", "box")


def assign(*signed: tuple[str, GroundAtom]) -> frozenset[Assignment]:
    """`assign(("+", p), ("-", q))` is X = {+p, -q}."""
    return frozenset(Assignment(atom, sign == "+") for sign, atom in signed)


def test_assignments_print_as_plus_or_minus_an_atom():
    assert str(Assignment(IN_BOX, True)) == "+In(marble, box)"
    assert str(Assignment(Sees("Sally", "Anne"), False)) == "-Sally ◁ Anne"


def test_an_action_prints_its_actor_and_its_sorted_assignments():
    move = Action("Anne", assign(("+", IN_BOX), ("-", IN_BASKET)))
    assert str(move) == "Anne: {+In(marble, box), -In(marble, basket)}"
    assert str(Action("Sally", frozenset())) == "Sally: {}"


def test_a_witnessed_change_prints_who_saw_it():
    seen = Witnessed(assign(("+", IN_BOX)), frozenset({"Sally", "Anne"}))
    assert str(seen) == "{+In(marble, box)} seen by {Anne, Sally}"


def test_actions_are_frozen_values():
    move = Action("Anne", assign(("+", IN_BOX)))
    assert move == Action("Anne", assign(("+", IN_BOX))) and hash(move) == hash(
        Action("Anne", move.assignments)
    )
    assert move != Action("Sally", move.assignments)
    with pytest.raises(dataclasses.FrozenInstanceError):
        move.actor = "Sally"  # type: ignore[misc]
    assert Witnessed(move.assignments, frozenset({"Anne"})) != Witnessed(move.assignments, frozenset())


def test_apply_to_is_the_c2_label_of_definition_3():
    """`(L(w) ∪ {p | +p ∈ X}) − {p | -p ∈ X}`."""
    move = Action("Anne", assign(("-", IN_BASKET), ("+", IN_BOX)))
    label: frozenset[GroundAtom] = frozenset({IN_BASKET, Sees("Anne", "Sally")})
    assert move.apply_to(label) == {IN_BOX, Sees("Anne", "Sally")}
    assert move.apply_to(frozenset()) == {IN_BOX}  # removing what is not there changes nothing
    assert move.apply_to(frozenset({IN_BOX})) == {IN_BOX}


def test_when_x_both_adds_and_removes_an_atom_the_removal_wins():
    both = Action("Anne", assign(("+", IN_BOX), ("-", IN_BOX)))
    assert both.apply_to(frozenset()) == frozenset()
    assert both.apply_to(frozenset({IN_BOX})) == frozenset()


def test_a_witnessed_change_changes_labels_as_an_action_would():
    x = assign(("-", IN_BASKET), ("+", IN_BOX))
    label = frozenset({IN_BASKET})
    assert Witnessed(x, frozenset({"Sally"})).apply_to(label) == Action("Anne", x).apply_to(label)


def test_obs_is_the_agents_whose_observation_x_changes():
    """`obs(X) = {i | +i◁j ∈ X or -i◁j ∈ X}`: the observer of each observability atom, not the observed."""
    leaving = assign(("-", Sees("Sally", "Anne")), ("-", Sees("Anne", "Sally")))  # the paper's example
    assert obs(leaving) == {"Sally", "Anne"}
    assert obs(assign(("+", Sees("Sally", "Anne")))) == {"Sally"}
    assert obs(assign(("-", IN_BASKET), ("+", IN_BOX))) == frozenset()
    assert obs(frozenset()) == frozenset()


AGENTS = ["A", "B", "C", "D"]


def test_presence_change_expands_to_the_section_5_1_action():
    """`i: {+j◁k | j,k ∈ Φ} ∪ {-j◁k | (j,k) ∈ Φ×(A−Φ) ∪ (A−Φ)×Φ}`, with i ◁ i left implicit."""
    action = PresenceChange("B", frozenset({"A", "B"})).expand(AGENTS)
    assert action.actor == "B"
    made_true = {a.atom for a in action.assignments if a.positive}
    made_false = {a.atom for a in action.assignments if not a.positive}
    assert made_true == {Sees("A", "B"), Sees("B", "A")}
    assert made_false == {Sees(j, k) for j in "AB" for k in "CD"} | {Sees(k, j) for j in "AB" for k in "CD"}
    assert obs(action.assignments) == set(AGENTS)  # so everyone observes it: the change is public


def test_presence_change_leaves_pairs_outside_phi_alone():
    action = PresenceChange("A", frozenset({"A"})).expand(AGENTS)
    atoms = {a.atom for a in action.assignments}
    assert not any(a.positive for a in action.assignments)  # one agent present: no one to see
    assert Sees("C", "D") not in atoms and Sees("D", "C") not in atoms
    assert atoms == {Sees("A", k) for k in "BCD"} | {Sees(k, "A") for k in "BCD"}


def test_presence_change_with_nobody_present_assigns_nothing():
    assert PresenceChange("A", frozenset()).expand(AGENTS) == Action("A", frozenset())


def test_presence_change_expands_for_agents_named_later():
    change = PresenceChange("A", frozenset({"A", "B"}))
    assert Assignment(Sees("A", "E"), False) not in change.expand(AGENTS).assignments
    assert Assignment(Sees("A", "E"), False) in change.expand([*AGENTS, "E"]).assignments


# ---------------------------------------------------------------- Φ as a bitmask over a roster

NAMES = st.sampled_from(["A", "B", "C", "D", "E", "F"])
PRESENCES = st.frozensets(NAMES)


def among(actor: str, present: frozenset[str], roster: Roster) -> PresenceChange:
    """`PresenceChange(actor, present)` as a story makes it: a bitmask over `roster`."""
    members = 0
    for agent in present:
        members |= roster.bit(agent)
    return PresenceChange.among(actor, members, roster)


@given(NAMES, st.lists(NAMES), PRESENCES)
def test_a_presence_change_over_a_roster_equals_the_one_given_as_a_set(actor, named_first, present):
    roster = Roster()
    for agent in named_first:
        roster.bit(agent)
    compact, plain = among(actor, present, roster), PresenceChange(actor, present)
    assert compact.present == present
    assert compact == plain and hash(compact) == hash(plain)
    assert pickle.loads(pickle.dumps(compact)) == plain and copy.deepcopy(compact) == plain
    with pytest.raises(AttributeError):
        compact.actor = "B"  # type: ignore[misc]
    assert compact.anyone == bool(present)
    assert compact.expand(["A", "B", "C", "D", "E", "F"]) == plain.expand(["A", "B", "C", "D", "E", "F"])


@given(NAMES, PRESENCES, PRESENCES, st.booleans())
def test_who_changed_between_two_phis_is_their_symmetric_difference(actor, before, after, one_roster):
    roster = Roster()
    earlier = among(actor, before, roster)
    later = among(actor, after, roster if one_roster else Roster())
    for since in (earlier, before, PresenceChange(actor, before)):
        assert sorted(later.changed_since(since)) == sorted(before ^ after)
        assert sorted(PresenceChange(actor, after).changed_since(since)) == sorted(before ^ after)


def test_a_roster_numbers_agents_once_in_the_order_they_come():
    roster = Roster()
    assert [roster.bit(agent) for agent in ["B", "A", "B", "C"]] == [1, 2, 1, 4]
    assert roster.members(0b101) == ["B", "C"] and roster.members(0) == []


def test_the_sight_an_action_sets_is_what_its_expansion_or_its_assignment_says():
    """Section 5.1's presence change as `expand` would assign it, a watch as its action, others by their X."""
    change = PresenceChange("B", frozenset({"A", "B"}))
    for atom in (Sees("A", "B"), Sees("A", "C"), Sees("C", "D")):
        assigned = [a.positive for a in change.expand(("A", "B", "C", "D")).assignments if a.atom == atom]
        assert sight_set(change, atom) == (assigned[0] if assigned else None)
    watch = WatchAction(Action("A", frozenset({Assignment(Sees("A", "B"), True)})), secret=False)
    assert sight_set(watch, Sees("A", "B")) is True and sight_set(watch, Sees("B", "A")) is None
    assert (
        sight_set(Witnessed(frozenset({Assignment(Sees("A", "B"), False)}), frozenset()), Sees("A", "B"))
        is False
    )
    assert sight_set(Action("A", frozenset({Assignment(IN_BOX, True)})), Sees("A", "B")) is None
