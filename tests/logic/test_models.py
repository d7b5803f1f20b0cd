"""The product update `s ⊗ α` (Definition 3), step by step through the Sally-Anne task (Figure 3)."""

from __future__ import annotations

from tomcli.logic.actions import Action, Assignment, PresenceChange, Witnessed
from tomcli.logic.formulas import Believes, GroundAtom, Sees, in_atom
from tomcli.logic.models import EpistemicModel, EpistemicState, observers, product_update

CUBE = "red cube"
IN_BOX_1, IN_BOX_2 = in_atom(CUBE, "box 1"), in_atom(CUBE, "box 2")
Label = frozenset[GroundAtom]


def act(actor: str, *atoms: GroundAtom, remove: tuple[GroundAtom, ...] = ()) -> Action:
    return Action(
        actor, frozenset({Assignment(a, True) for a in atoms} | {Assignment(a, False) for a in remove})
    )


def edges(state: EpistemicState, agent: str) -> set[tuple[Label, Label]]:
    """An agent's edges as pairs of labels, so that world numbers do not matter."""
    labels = state.model.labels
    return {(labels[w], labels[v]) for w, v in state.model.relations[agent]}


S0 = EpistemicState.single_world(["A", "B"], [Sees("A", "B"), Sees("B", "A")])
ALPHA = [
    act("A", IN_BOX_1),  # α1: A puts the cube into box 1
    PresenceChange("A", frozenset({"B"})).expand(["A", "B"]),  # α2: A leaves
    act("B", remove=(IN_BOX_1,)),  # α3, α4: B moves the cube to box 2
    act("B", IN_BOX_2),
]


def figure_3() -> list[EpistemicState]:
    states = [S0]
    for alpha in ALPHA:
        states.append(product_update(states[-1], alpha))
    return states


def test_the_leaving_action_is_the_papers():
    assert ALPHA[1] == act("A", remove=(Sees("A", "B"), Sees("B", "A")))


def test_s1_an_observed_action_keeps_one_world():
    """Both observe α1: the copy where nothing happened is unreachable and dropped."""
    s1 = figure_3()[1]
    assert s1.model.worlds == (0,) and s1.actual == 0
    assert s1.model.labels[0] == {Sees("A", "B"), Sees("B", "A"), IN_BOX_1}
    assert s1.model.relations == {"A": {(0, 0)}, "B": {(0, 0)}}


def test_s2_leaving_is_observed_by_both_through_obs_x():
    s2 = figure_3()[2]
    assert s2.model.worlds == (0,)
    assert s2.model.labels[0] == {IN_BOX_1}
    assert s2.holds(Believes("A", IN_BOX_1)) and s2.holds(Believes("B", Believes("A", IN_BOX_1)))


def test_s3_a_unseen_removal_splits_the_world():
    s3 = figure_3()[3]
    empty, box_1 = Label(), Label({IN_BOX_1})
    assert len(s3.model.worlds) == 2
    assert s3.model.labels[s3.actual] == empty
    assert edges(s3, "A") == {(empty, box_1), (box_1, box_1)}  # A stays in the copy where nothing happened
    assert edges(s3, "B") == {(empty, empty), (box_1, box_1)}


def test_s4_is_example_2():
    s4 = figure_3()[4]
    w_l, w_r = frozenset({IN_BOX_2}), frozenset({IN_BOX_1})
    assert len(s4.model.worlds) == 2
    assert s4.model.labels[s4.actual] == w_l
    assert edges(s4, "A") == {(w_l, w_r), (w_r, w_r)}
    assert edges(s4, "B") == {(w_l, w_l), (w_r, w_r)}
    assert s4.holds(Believes("A", IN_BOX_1)) and s4.holds(Believes("B", IN_BOX_2))


def test_worlds_are_numbered_breadth_first_from_the_actual_one():
    for state in figure_3():
        assert state.actual == 0
        assert state.model.worlds == tuple(range(len(state.model.worlds)))
        assert set(state.model.labels) == set(state.model.worlds)


def test_observers_are_those_seeing_the_actor_and_obs_x_and_the_actor():
    s2 = figure_3()[2]
    assert observers(S0, ALPHA[0]) == {"A", "B"}
    assert observers(s2, act("B", IN_BOX_2)) == {"B"}
    assert observers(s2, act("B", Sees("A", "B"))) == {"A", "B"}  # A's sight changes: A observes


def test_a_witnessed_change_is_observed_by_exactly_the_given_agents():
    s2 = figure_3()[2]
    change = Witnessed(frozenset({Assignment(IN_BOX_2, True)}), frozenset({"A"}))
    assert observers(s2, change) == {"A"}
    after = product_update(s2, change)
    assert after.holds(IN_BOX_2) and after.holds(Believes("A", IN_BOX_2))
    assert after.holds(Believes("B", IN_BOX_1)) and not after.holds(Believes("B", IN_BOX_2))


def test_an_agent_who_sees_the_actor_observes_and_one_who_does_not_misses_it():
    """C sees A (C ◁ A, not A ◁ C, known to all): C observes A's put; B sees nobody and misses it."""
    start = EpistemicState.single_world(["A", "B", "C"], [Sees("C", "A")])
    after = product_update(start, act("A", IN_BOX_1))
    assert after.holds(Believes("C", IN_BOX_1)) and after.holds(Believes("A", IN_BOX_1))
    assert not after.holds(Believes("B", IN_BOX_1))
    assert not after.holds(Believes("A", Believes("B", IN_BOX_1)))
    assert after.holds(Believes("C", Believes("A", IN_BOX_1)))


def test_epistemic_models_index_successors_per_agent():
    model = EpistemicModel(
        (0, 1), {"A": frozenset({(0, 1), (0, 0)}), "B": frozenset()}, {0: frozenset(), 1: frozenset()}
    )
    assert model.agents == {"A", "B"}
    assert sorted(model.successors(0, "A")) == [0, 1]
    assert list(model.successors(1, "A")) == [] and list(model.successors(0, "B")) == []
    assert list(model.successors(0, "C")) == []
