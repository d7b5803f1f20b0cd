"""The paper's figures, world by world: Figure 3 (s0–s4) and the end state of Figure 4."""

from __future__ import annotations

from tests.support.storytelling import SCENARIOS, tell
from tomcli.logic.actions import PresenceChange
from tomcli.logic.formulas import Atom, Believes, Sees, in_atom
from tomcli.logic.models import EpistemicState, product_update

CUBE = "red cube"


def edges(state: EpistemicState, agent: str) -> set[tuple[frozenset, frozenset]]:
    """An agent's edges as pairs of labels (world numbers are arbitrary)."""
    labels = state.model.labels
    return {(labels[w], labels[v]) for (w, v) in state.model.relations[agent]}


def figure3_states() -> list[EpistemicState]:
    """s0 … s4: the state after each action of Example 3 (the move is two actions)."""
    session = tell("A and B are in the room.", "explicit")
    engine = session.story.engine
    states = [engine.state]
    for line in ["A puts the red cube into box 1.", "A leaves the room.", "B moves the red cube to box 2."]:
        done = len(engine.history)
        session.feed(line)
        for spec in engine.history[done:]:
            action = spec.expand(engine.agents) if isinstance(spec, PresenceChange) else spec
            states.append(product_update(states[-1], action))
    assert states[-1].model == engine.state.model
    return states


def test_figure3_s0_one_world_where_a_and_b_see_each_other():
    s0 = figure3_states()[0]
    assert s0.model.worlds == (0,)
    assert s0.model.labels[0] == frozenset({Sees("A", "B"), Sees("B", "A")})
    assert s0.model.relations["A"] == s0.model.relations["B"] == frozenset({(0, 0)})


def test_figure3_s1_and_s2_one_world_each():
    _, s1, s2, *_ = figure3_states()
    assert s1.model.labels[s1.actual] == frozenset({Sees("A", "B"), Sees("B", "A"), in_atom(CUBE, "box 1")})
    assert len(s1.model.worlds) == 1
    assert s2.model.labels[s2.actual] == frozenset({in_atom(CUBE, "box 1")})
    assert len(s2.model.worlds) == 1


def test_figure3_s3_a_did_not_see_the_cube_taken():
    s3 = figure3_states()[3]
    empty, in_box1 = frozenset(), frozenset({in_atom(CUBE, "box 1")})
    assert s3.model.labels[s3.actual] == empty
    assert sorted(map(len, s3.model.labels.values())) == [0, 1]
    assert edges(s3, "A") == {(empty, in_box1), (in_box1, in_box1)}
    assert edges(s3, "B") == {(empty, empty), (in_box1, in_box1)}


def test_figure3_s4_is_example_2():
    """Two worlds: w_l (actual, In(cube, box 2)) and w_r (In(cube, box 1)); an A-edge w_l → w_r."""
    s4 = figure3_states()[4]
    w_l, w_r = frozenset({in_atom(CUBE, "box 2")}), frozenset({in_atom(CUBE, "box 1")})
    assert len(s4.model.worlds) == 2
    assert s4.model.labels[s4.actual] == w_l
    assert edges(s4, "A") == {(w_l, w_r), (w_r, w_r)}
    assert edges(s4, "B") == {(w_l, w_l), (w_r, w_r)}
    assert s4.holds(Atom("In", (CUBE, "box 2")))


def test_figure4_end_state_second_order_false_beliefs():
    session = tell((SCENARIOS / "second_order.tom").read_text().split("# Both")[0], "explicit")
    state = session.story.engine.state
    box1, box2 = in_atom(CUBE, "box 1"), in_atom(CUBE, "box 2")
    assert state.holds(box2)
    assert state.holds(Believes("A", box2)) and state.holds(Believes("B", box2))
    assert state.holds(Believes("A", Believes("B", box1)))
    assert state.holds(Believes("B", Believes("A", box1)))
    assert state.holds(Believes("C", Believes("A", box2))) and state.holds(Believes("C", Believes("B", box2)))
    # The action sequence α1 … α10 of Section 6.2: ten actions.
    assert len(session.story.engine.history) == 10
