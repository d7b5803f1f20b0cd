"""The general engine: every action kind, secret watching where the explicit engine refuses, an
agent named late, and regression once an update would pass the bound on worlds."""

from __future__ import annotations

from tests.support.engine_stories import CHAINS, IN_1, IN_2, SALLY_ANNE, SEEING
from tests.support.storytelling import tell
from tomcli.logic.actions import WatchAction
from tomcli.logic.engines.explicit import ExplicitEngine
from tomcli.logic.engines.general.engine import GeneralEngine
from tomcli.logic.formulas import Believes, in_atom


def told(engine, specs=SALLY_ANNE):
    for spec in specs:
        engine.apply(spec)
    return engine


def test_the_paper_s_actions_answer_as_definition_3():
    general, explicit = told(GeneralEngine(["A", "B"], SEEING)), told(ExplicitEngine(["A", "B"], SEEING))
    assert [general.holds(f) for f in CHAINS] == [explicit.holds(f) for f in CHAINS] == [True] * 5
    assert general.steps == len(SALLY_ANNE) and general.past_bound is None
    assert general.constants_at("In", 1) >= {"box 1", "box 2"}


def test_a_secret_watch_lets_the_watcher_see_what_the_watched_does():
    story = tell(
        "Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves the room.\n"
        "Sally secretly watches Anne.\nAnne moves the marble to the box."
    ).story
    assert any(isinstance(spec, WatchAction) for spec in story.actions)
    engine = told(GeneralEngine(list(story.world.agents), story.initial_facts), story.actions)
    in_box, in_basket = in_atom("marble", "box"), in_atom("marble", "basket")
    assert engine.holds(Believes("Sally", in_box))
    assert engine.holds(Believes("Anne", Believes("Sally", in_basket)))  # Anne does not know


def test_an_agent_named_late_was_there_out_of_everyone_s_sight():
    engine = told(GeneralEngine(["A", "B"], SEEING))
    engine.add_agent("D")
    assert engine.agents == ["A", "B", "D"]
    assert engine.holds(Believes("A", IN_1)) and not engine.holds(Believes("D", IN_2))


def test_past_the_bound_it_answers_by_regression_alike():
    bounded = GeneralEngine(["A", "B"], SEEING)
    bounded.max_worlds = 1
    told(bounded)
    assert bounded.past_bound is not None
    assert [bounded.holds(f) for f in CHAINS] == [True] * 5
