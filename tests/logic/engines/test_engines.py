"""The engines one by one: what ViewEngine stores, where it refuses, and the explicit ones."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tests.support.random_stories import CONTAINERS, OBJECTS, plan_story
from tests.support.storytelling import tell
from tomcli.logic.actions import Action, Assignment, PresenceChange
from tomcli.logic.engines import factory
from tomcli.logic.engines.explicit import ExplicitEngine
from tomcli.logic.engines.general.engine import GeneralEngine
from tomcli.logic.engines.view import FastPathError, ViewEngine, _bits
from tomcli.logic.formulas import Atom, Believes, Not, Sees, Var, believes_chain, in_atom
from tomcli.logic.queries import answer
from tomcli.logic.semantics import OpenFormulaError, holds

CUBE_IN_1, CUBE_IN_2 = in_atom("cube", "box 1"), in_atom("cube", "box 2")
ENGINES = [factory(name) for name in ("view", "explicit", "contracting")]


def put(actor: str, atom: Atom, positive: bool = True) -> Action:
    return Action(actor, frozenset({Assignment(atom, positive)}))


def sally_anne(make):
    """Sally-Anne with A and B present: A puts the cube in box 1, leaves, B moves it to box 2."""
    made = make(["A", "B"], [Sees("A", "B"), Sees("B", "A")])
    for spec in [
        put("A", CUBE_IN_1),
        PresenceChange("A", frozenset({"B"})),
        put("B", CUBE_IN_1, False),
        put("B", CUBE_IN_2),
    ]:
        made.apply(spec)
    return made


@pytest.fixture(params=ENGINES, ids=["view", "explicit", "contracting"])
def engine(request):
    return sally_anne(request.param)


def test_sally_anne_beliefs(engine):
    assert engine.holds(CUBE_IN_2) and not engine.holds(CUBE_IN_1)
    assert engine.holds(Believes("A", CUBE_IN_1))
    assert engine.holds(Believes("B", Believes("A", CUBE_IN_1)))
    assert engine.holds(Believes("A", Believes("B", CUBE_IN_1)))
    assert engine.holds(Believes("B", Not(Sees("A", "B")))) and not engine.holds(Sees("B", "A"))


def test_constants_at_lists_what_true_atoms_mention(engine):
    assert engine.constants_at("In", 0) == {"cube"}
    assert engine.constants_at("In", 1) >= {"box 1", "box 2"}
    assert engine.constants_at("On", 0) == frozenset()


def test_an_action_out_of_sight_is_seen_only_by_who_sees_its_actor(engine):
    """A is out; A acts: B does not see it, A does (i ◁ i), and B believes A did nothing."""
    engine.apply(put("A", in_atom("ball", "box 1")))
    ball = in_atom("ball", "box 1")
    assert engine.holds(ball) and engine.holds(Believes("A", ball))
    assert engine.holds(Believes("B", Not(ball)))
    assert engine.holds(Believes("A", Believes("B", Not(ball))))  # and A knows B did not see it


def test_minus_wins_over_plus_in_one_action():
    for make in ENGINES:
        engine = make(["A"], [])
        engine.apply(Action("A", frozenset({Assignment(CUBE_IN_1, True), Assignment(CUBE_IN_1, False)})))
        assert not engine.holds(CUBE_IN_1) and not engine.holds(Believes("A", CUBE_IN_1))


def test_everyone_leaving_changes_no_label():
    engine = ViewEngine(["A"], [])
    engine.apply(PresenceChange("A", frozenset({"A"})))
    engine.apply(put("A", CUBE_IN_1))
    engine.apply(PresenceChange("A", frozenset()))
    engine.apply(put("A", CUBE_IN_2))
    assert engine.holds(Believes("A", CUBE_IN_2))


def test_view_engine_refuses_private_observability_after_public_presence():
    engine = ViewEngine(["A", "B"], [])
    engine.apply(PresenceChange("A", frozenset({"A", "B"})))
    with pytest.raises(FastPathError, match="observability"):
        engine.apply(Action("A", frozenset({Assignment(Sees("A", "B"), False)})))
    explicit = ExplicitEngine(["A", "B"], [])
    explicit.apply(PresenceChange("A", frozenset({"A", "B"})))
    explicit.apply(Action("A", frozenset({Assignment(Sees("A", "B"), False)})))
    assert not explicit.holds(Sees("A", "B")) and explicit.holds(Sees("B", "A"))


def test_initial_observability_that_is_no_clique_is_kept_as_given():
    for make in ENGINES:
        engine = make(["A", "B", "C"], [Sees("A", "B")])
        engine.apply(put("B", CUBE_IN_1))
        assert engine.holds(Believes("A", CUBE_IN_1)) and not engine.holds(Believes("C", CUBE_IN_1))
        assert engine.holds(Sees("A", "B")) and not engine.holds(Sees("B", "A"))


def test_contraction_keeps_answers_and_shrinks_models():
    story = """A, B and C are in the room.
    The red cube is in box 1.
    A leaves the room.
    B moves the red cube to box 2.
    A enters the room.
    C leaves the room.
    B moves the red cube to box 1.
    C enters the room."""
    plain = tell(story, "explicit").story.engine
    small = tell(story, "contracting").story.engine
    assert len(small.state.model.worlds) < len(plain.state.model.worlds)
    for chain in (["A"], ["A", "B"], ["B", "A"], ["C", "A", "B"], ["A", "C"]):
        for atom in (in_atom("red cube", "box 1"), in_atom("red cube", "box 2")):
            formula = believes_chain(chain, atom)
            assert plain.holds(formula) == small.holds(formula)


def test_query_domain_restriction_keeps_definition_4():
    """`¬In(cube, x)` holds of every constant but box 2, agents and unused names included."""
    engine = ViewEngine(["A", "B"], [])
    engine.apply(put("A", CUBE_IN_2))
    query = Not(in_atom("cube", Var("x")))
    constants = ["cube", "box 1", "box 2", "shelf"]
    everything = {(c,) for c in [*constants, "A", "B"] if c != "box 2"}
    assert answer(engine.holds, query, constants, ["A", "B"], engine.constants_at) == everything
    assert answer(engine.holds, query, constants, ["A", "B"]) == everything
    two = in_atom(Var("x"), Var("y"))
    assert answer(engine.holds, Not(two), constants, ["A"], engine.constants_at) == answer(
        engine.holds, Not(two), constants, ["A"]
    )


def test_deep_belief_chains_on_the_view_engine():
    engine = ViewEngine(["A", "B"], [Sees("A", "B"), Sees("B", "A")])
    engine.apply(put("A", CUBE_IN_1))
    assert engine.holds(believes_chain(["A", "B"] * 5000, CUBE_IN_1))


def test_view_engine_shortcut_for_belief_chains_matches_the_semantics():
    """`B_i … ℓ` goes straight to one view; everything else through `semantics.holds`."""
    engine = sally_anne(ViewEngine)
    formulas = [
        Believes("A", Not(CUBE_IN_2)),
        believes_chain(["B", "A"], Sees("A", "A")),
        believes_chain(["A", "B"], Not(Sees("B", "A"))),
        Not(Believes("A", CUBE_IN_1)),
    ]
    for formula in formulas:
        assert engine.holds(formula) == holds(engine, 0, formula)
    with pytest.raises(OpenFormulaError):
        engine.holds(Believes("A", in_atom("cube", Var("x"))))


STEPS = st.lists(st.tuples(*(st.integers(0, 9) for _ in range(4))), max_size=12)


@settings(max_examples=examples(0.4))
@given(STEPS, st.booleans())
def test_an_agent_named_late_on_the_general_engine_is_as_if_replayed(steps, publicly):
    """Naming an agent late stays cheap: `add_agent` joins an "unaware" world instead of replaying the
    history; every belief, to depth 2, is the one a replay with every agent from the start gives."""
    plan = plan_story({"A", "B"}, {"red cube": "box 1"}, steps)
    telling = f"A {'announces' if publicly else 'tells B'} that the red cube is in the basket."
    session = tell("\n".join([*plan.setup_lines(), telling, *(e.sentence() for e in plan.events)]), "general")
    story = session.story
    replayed = GeneralEngine(list(story.world.agents), story.initial_facts)
    for action in story.actions:
        replayed.apply(action)
    agents = list(story.world.agents)
    atoms = [in_atom(o, c) for o in OBJECTS for c in CONTAINERS] + [
        Sees(i, j) for i in agents for j in agents
    ]
    chains = [[], *([a] for a in agents), *([a, b] for a in agents for b in agents if a != b)]
    for chain in chains:
        for atom in atoms:
            formula = believes_chain(chain, atom)
            assert story.engine.holds(formula) == replayed.holds(formula), formula


# ---------------------------------------------------------------- the view engine's shortcuts


@given(st.integers(0, 2**70))
def test_the_agents_of_a_view_are_its_bits_lowest_first(mask):
    assert list(_bits(mask)) == [k for k in range(mask.bit_length()) if mask >> k & 1]
