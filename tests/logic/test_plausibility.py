"""Plausibility models: upgrades, conditional belief, contraction, consistency under telling."""

from __future__ import annotations

from itertools import product

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.paper_stories import AGENTS, CONTAINERS, OBJECTS, paper_stories
from tomcli.logic.engines import preferring
from tomcli.logic.engines.general import GeneralEngine
from tomcli.logic.formulas import And, Believes, Formula, Implies, Not, believes_chain, in_atom
from tomcli.logic.plausibility import PlausibilityModel, conservative_upgrade, normalised, radical_upgrade
from tomcli.logic.semantics import holds
from tomcli.story.session import Session

POLICIES = ["everyone", "nobody", "those who left after them"]


def test_radical_upgrade_puts_every_claim_world_above_every_other():
    ranking = {0: 0, 1: 1, 2: 2, 3: 3}
    upgraded = radical_upgrade(ranking, lambda w: w in (1, 3))
    assert upgraded == {1: 0, 3: 1, 0: 2, 2: 3}


def test_conservative_upgrade_lifts_only_the_best_claim_worlds():
    ranking = {0: 0, 1: 1, 2: 2, 3: 3}
    upgraded = conservative_upgrade(ranking, lambda w: w in (1, 3))
    assert upgraded == {1: 0, 0: 1, 2: 2, 3: 3}


def test_upgrades_by_an_impossible_claim_change_nothing():
    ranking = {0: 0, 1: 1}
    assert radical_upgrade(ranking, lambda w: False) == ranking
    assert conservative_upgrade(ranking, lambda w: False) == ranking


def test_normalised_ranks_are_dense():
    assert normalised({5: (2, "b"), 6: (0, "z"), 7: (2, "b")}) == {6: 0, 5: 1, 7: 1}


def two_world_model() -> PlausibilityModel:
    """A believes the cube is in box 1 (rank 0) but keeps box 2 as a fallback (rank 1)."""
    labels = [frozenset({in_atom("cube", "box 1")}), frozenset({in_atom("cube", "box 2")})]
    return PlausibilityModel(labels, {"A": [{0: 0, 1: 1}, {0: 0, 1: 1}]})


def test_belief_is_the_most_plausible_worlds_and_conditional_belief_the_most_plausible_given():
    model = two_world_model()
    box1, box2 = in_atom("cube", "box 1"), in_atom("cube", "box 2")
    assert holds(model, 0, Believes("A", box1))
    assert not holds(model, 0, Believes("A", box2))
    assert model.believes_given(0, "A", Not(box1), box2)  # were it not in box 1, it'd be in box 2
    assert model.considers(0, "A") == {0, 1}


def test_contraction_merges_indistinguishable_worlds_and_keeps_answers():
    labels = [frozenset({in_atom("c", "b")}), frozenset({in_atom("c", "b")}), frozenset()]
    rankings = {"A": [{1: 0, 2: 1}, {0: 0, 2: 1}, {2: 0}]}
    model = PlausibilityModel(labels, rankings)
    small, actual = model.contracted(0)
    assert len(small) == 2
    formula = Believes("A", in_atom("c", "b"))
    assert holds(small, actual, formula) == holds(model, 0, formula) is True


def every_belief(engine: GeneralEngine, agents: list[str]) -> list[Formula]:
    return [
        believes_chain(chain, in_atom(obj, container))
        for k in (1, 2)
        for chain in product(agents, repeat=k)
        for obj, container in product(OBJECTS, CONTAINERS)
    ]


@st.composite
def told_stories(draw) -> list[str]:
    """A paper story with tellings, announcements and trust changes mixed in."""
    lines = draw(paper_stories())
    setup = 1 if lines and lines[0].endswith(("is in the room.", "are in the room.")) else 0
    for _ in range(draw(st.integers(1, 4))):
        speaker, listener = draw(st.permutations(AGENTS))[:2]
        obj, container = draw(st.sampled_from(OBJECTS)), draw(st.sampled_from(CONTAINERS))
        negated = "not " if draw(st.booleans()) else ""
        sentence = draw(
            st.sampled_from(
                [
                    f"{speaker} tells {listener} that the {obj} is {negated}in {container}.",
                    f"{speaker} announces that the {obj} is {negated}in {container}.",
                    f"Agents trust {draw(st.sampled_from(POLICIES))}.",
                ]
            )
        )
        lines.insert(draw(st.integers(setup, len(lines))), sentence)
    return lines


@settings(max_examples=40, deadline=None)
@given(told_stories())
def test_belief_stays_consistent_after_any_sequence_of_tellings(lines):
    session = Session("<test>")
    for line in lines:
        session.feed(line)
    engine = session.story.engine
    agents = list(session.story.world.agents)
    for agent in agents:
        for obj, container in product(OBJECTS, CONTAINERS):
            atom = in_atom(obj, container)
            assert not engine.holds(Believes(agent, And(atom, Not(atom)))), (agent, lines)
    if isinstance(engine, GeneralEngine):
        model = engine.model
        for world, agent in product(range(len(model)), agents):
            assert model.successors(world, agent), "every agent considers some world most plausible"


@settings(max_examples=40, deadline=None)
@given(paper_stories(), st.sampled_from(OBJECTS), st.sampled_from(CONTAINERS), st.sampled_from(CONTAINERS))
def test_conditional_belief_is_plain_belief_when_nothing_is_told(lines, obj, given_in, then_in):
    session = Session("<test>", preferring("general"))
    for line in lines:
        session.feed(line)
    engine = session.story.engine
    condition, formula = in_atom(obj, given_in), in_atom(obj, then_in)
    for agent in session.story.world.agents:
        assert engine.believes_given(agent, condition, formula) == engine.holds(
            Believes(agent, Implies(condition, formula))
        )
        ranks = {r for ranking in engine.model.rankings[agent] for r in ranking.values()}
        assert ranks == {0}, "without telling every considered world is most plausible"
