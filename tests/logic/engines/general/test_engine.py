"""The general engine: every action kind, secret watching where the explicit engine refuses, an
agent named late, and regression once an update would pass the bound on worlds."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.engine_stories import CHAINS, IN_1, IN_2, SALLY_ANNE, SEEING
from tests.support.examples import examples
from tests.support.storytelling import tell
from tomcli.logic.actions import Action, Assignment, WatchAction
from tomcli.logic.engines.explicit import ExplicitEngine
from tomcli.logic.engines.general.engine import GeneralEngine
from tomcli.logic.formulas import Believes, Formula, Not, Sees, in_atom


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


# ---------------------------------------------------------------------- an agent's own point of view

MINDS = ("A", "B", "D")
BOXES = ("box 1", "box 2")


@st.composite
def ontic_actions(draw) -> list[Action]:
    """Puts, removals and changes of sight among three agents who start seeing each other."""
    actions = []
    for _ in range(draw(st.integers(1, 6))):
        actor = draw(st.sampled_from(MINDS))
        kind = draw(st.sampled_from(["put", "remove", "look away", "look back"]))
        if kind == "put":
            assignments = {Assignment(in_atom("c", draw(st.sampled_from(BOXES))), True)}
        elif kind == "remove":
            assignments = {Assignment(in_atom("c", box), False) for box in BOXES}
        else:
            seen = kind == "look back"
            assignments = {Assignment(Sees(actor, other), seen) for other in MINDS if other != actor}
        actions.append(Action(actor, frozenset(assignments)))
    return actions


def _formulas() -> list[Formula]:
    atoms: list[Formula] = [in_atom("c", box) for box in BOXES]
    once = [Believes(agent, atom) for agent in MINDS for atom in atoms]
    return [*atoms, *once, *(Believes(agent, belief) for agent in MINDS for belief in once)]


def _engine(actions: list[Action], doubters=frozenset(), all_seeing=frozenset()) -> GeneralEngine:
    engine = GeneralEngine(MINDS, (), [MINDS])
    engine.doubters, engine.all_seeing = frozenset(doubters), frozenset(all_seeing)
    return told(engine, actions)


@settings(max_examples=examples(0.5))
@given(ontic_actions())
def test_a_doubter_believes_as_before_and_knows_only_what_is_true(actions):
    plain, doubting = _engine(actions), _engine(actions, doubters={"D"})
    for formula in _formulas():
        assert plain.holds(formula) == doubting.holds(formula), formula
        if doubting.knows("D", formula):
            assert doubting.holds(formula), formula  # knowledge is true
            assert doubting.holds(Believes("D", formula))


@settings(max_examples=examples(0.5))
@given(ontic_actions())
def test_an_all_seeing_agent_believes_what_is_so_and_no_one_else_changes(actions):
    plain = _engine(actions)
    seeing = _engine([a for a in actions if a.actor != "D"], all_seeing={"D"})
    unseen = _engine([a for a in actions if a.actor != "D"])
    for formula in _formulas():
        if "D" not in str(formula):
            assert seeing.holds(formula) == unseen.holds(formula), formula
            assert seeing.holds(Believes("D", formula)) == seeing.holds(formula), formula
            assert seeing.knows("D", formula) == seeing.holds(formula), formula
    assert plain.all_seeing == frozenset()


def test_a_doubter_that_missed_a_move_knows_it_may_have_happened():
    look_away = Action("D", frozenset({Assignment(Sees("D", "A"), False), Assignment(Sees("D", "B"), False)}))
    put = Action("A", frozenset({Assignment(in_atom("c", "box 1"), True)}))
    engine = _engine([look_away, put], doubters={"D"})
    assert engine.holds(Believes("D", Not(in_atom("c", "box 1"))))  # it believes nothing happened
    assert not engine.knows("D", Not(in_atom("c", "box 1")))  # but does not know it
    assert engine.knows("A", in_atom("c", "box 1"))  # the actor saw it, as before


def test_a_doubter_considers_whatever_else_a_missed_event_might_have_been():
    look_away = Action("D", frozenset({Assignment(Sees("D", "A"), False), Assignment(Sees("D", "B"), False)}))
    put_ball = Action("A", frozenset({Assignment(in_atom("ball", "box 1"), True)}))
    put_cube = Action("B", frozenset({Assignment(in_atom("c", "box 2"), True)}))
    cube_taken = frozenset({Assignment(in_atom("c", box), False) for box in BOXES})
    plain = _engine([put_cube, look_away, put_ball], doubters={"D"})
    imagining = GeneralEngine(MINDS, (), [MINDS])
    imagining.doubters, imagining.imagined = frozenset({"D"}), lambda _event: (cube_taken,)
    told(imagining, [put_cube, look_away, put_ball])
    cube_in_2 = in_atom("c", "box 2")
    assert plain.knows("D", cube_in_2)  # only what happened, or nothing, is possible to it
    assert not imagining.knows("D", cube_in_2)  # the cube might have been taken out meanwhile
    assert imagining.holds(Believes("D", cube_in_2)) and imagining.knows("D", Not(in_atom("c", "basket")))
    assert imagining.knows("A", in_atom("ball", "box 1"))  # what the actor did, it knows
