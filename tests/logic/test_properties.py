"""Properties of every state a random story reaches, on the engines and the literal model."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tests.support.random_stories import (
    AGENTS,
    CONTAINERS,
    OBJECTS,
    asked,
    make_question,
    plan_story,
    steps,
    stories,
)
from tomcli.logic.engines import preferring
from tomcli.logic.formulas import Atom, Believes, Iff, Not, Sees
from tomcli.story.session import Session


def _questions(plan, drawn) -> list[str]:
    agents, things = plan.mentioned[-1]
    made = (make_question(kind, chain, a, b, agents, things) for _, kind, chain, a, b in drawn)
    return [q.text for q in made if q is not None]


def _answers(session: Session, texts: list[str]) -> list:
    return [reply.answer.value for text in texts for reply in session.feed(text)]


@settings(max_examples=examples(0.4))
@given(stories, asked)
def test_one_line_or_line_by_line_or_replayed_gives_the_same_answers(plan, drawn):
    texts = _questions(plan, drawn)
    by_line = Session("<lines>")
    for line in plan.lines():
        by_line.feed(line)
    in_one_go = Session("<one line>")
    in_one_go.feed(" ".join(plan.lines()))
    replayed = Session("<replayed>")
    for line in plan.lines():
        replayed.feed(line)
    mark = replayed.mark()
    replayed.feed("Agents trust everyone.")
    replayed.rollback(mark)  # the story is told again from its history
    expected = _answers(by_line, texts)
    assert _answers(in_one_go, texts) == expected
    assert _answers(replayed, texts) == expected


def _introspection_laws(agents):
    atoms = [Atom("In", (o, c)) for o in OBJECTS for c in CONTAINERS]
    propositions = atoms + [Sees(i, j) for i in agents for j in agents]
    propositions += [Believes(j, Not(atoms[0])) for j in agents]
    return [Iff(Believes(i, Believes(i, phi)), Believes(i, phi)) for i in agents for phi in propositions]


@settings(max_examples=examples(0.25))
@given(stories)
def test_introspection_b_i_b_i_phi_iff_b_i_phi_in_every_state_reached(plan):
    literal = plan.literal()
    sessions = [Session("<s>", preferring(engine)) for engine in ("view", "explicit")]
    for line in plan.setup_lines():
        for session in sessions:
            session.feed(line)
    for event in [None, *plan.events]:
        if event is not None:
            event.tell(literal)
            for session in sessions:
                session.feed(event.sentence())
        for law in _introspection_laws(AGENTS):
            assert literal.current().satisfies(law), law
            assert all(session.story.engine.holds(law) for session in sessions), law


@settings(max_examples=examples(0.4))
@given(st.sets(st.sampled_from(OBJECTS)), st.sets(st.sampled_from(AGENTS[1:])), steps)
def test_an_agent_who_watched_every_event_believes_exactly_what_is_true(placed, others, drawn):
    """A is in the room from the start and never leaves: B_A p ↔ p and B_A ¬p ↔ ¬p."""
    plan = plan_story({"A"} | others, {o: CONTAINERS[0] for o in placed}, drawn, stays="A")
    for engine in ("view", "explicit"):
        session = Session("<watched>", preferring(engine))
        for line in plan.lines():
            session.feed(line)
        story = session.story
        for obj in OBJECTS:
            for box in CONTAINERS:
                atom = Atom("In", (obj, box))
                assert story.engine.holds(Iff(Believes("A", atom), atom))
                assert story.engine.holds(Iff(Believes("A", Not(atom)), Not(atom)))
        for obj in story.world.objects:
            (reply,) = session.feed(f"Where does A believe the {obj} is?")
            where = story.world.location.get(obj)
            assert reply.answer.value == ((where,) if where else ())


@settings(max_examples=examples(0.4))
@given(stories, st.lists(st.lists(st.sampled_from(AGENTS), min_size=1, max_size=5), min_size=1, max_size=6))
def test_structural_fact_belief_chains_reach_one_world_fixed_by_the_set_of_agents(plan, chains):
    """In the literal model, B_i1 … B_ik from the actual world reaches exactly one world: s0
    changed by the actions that every agent of {i1, …, ik} observed, in whatever order."""
    literal = plan.literal()
    s0 = literal.current().label[0]
    for event in plan.events:
        event.tell(literal)
    state = literal.current()
    for chain in chains:
        expected = s0
        for step in literal.steps:
            if set(chain) <= step.observers:
                added = {fact for positive, fact in step.changes if positive}
                expected = (expected | added) - {fact for positive, fact in step.changes if not positive}
        for order in (chain, chain[::-1], sorted(chain) * 2):
            reached = {state.actual}
            for agent in order:
                reached = {v for w in reached for v in state.reach(w, agent)}
            assert [state.label[w] for w in reached] == [expected]
