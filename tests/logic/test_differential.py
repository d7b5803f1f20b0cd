"""Differential check: ViewEngine, ExplicitEngine and ContractingEngine against the literal
implementation of Definitions 2–4 (tests/literal_del.py), on random stories and questions."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from tests.support.literal_del import LiteralStory
from tests.support.random_stories import (
    AGENTS,
    CONTAINERS,
    Plan,
    as_set,
    asked,
    hiding_stories,
    literal_value,
    make_question,
    stories,
)
from tomcli.logic.actions import Action, Assignment, PresenceChange
from tomcli.logic.engines import create, preferring
from tomcli.logic.formulas import Atom, Believes, Not, Sees, believes_chain
from tomcli.story.session import Session

ENGINES = ("view", "explicit", "contracting", "symbolic")


def _schedule(plan: Plan, questions) -> dict[int, list]:
    """Questions by the number of events after which they are asked."""
    by_time: dict[int, list] = {}
    for when, kind, chain, a, b in questions:
        moment = when % (len(plan.events) + 1)
        agents, things = plan.mentioned[moment]
        question = make_question(kind, chain, a, b, agents, things)
        if question is not None:
            by_time.setdefault(moment, []).append((question, agents, things))
    return by_time


@given(stories, asked)
def test_every_answer_agrees_with_the_literal_implementation(plan, questions):
    _agree_with_the_literal_implementation(plan, questions)


@given(hiding_stories, asked)
def test_a_hiding_is_the_literal_private_action(plan, questions):
    """`i hides c in b`: the move there, observed by i alone (Definition 3 with the observers {i})."""
    _agree_with_the_literal_implementation(plan, questions)


def _agree_with_the_literal_implementation(plan: Plan, questions) -> None:
    """Every engine answers each question as the literal implementation does, at its moment."""
    sessions = [Session("<random>", preferring(engine)) for engine in ENGINES]
    for line in plan.setup_lines():
        for session in sessions:
            session.feed(line)
    literal = plan.literal()
    schedule = _schedule(plan, questions)
    for moment in range(len(plan.events) + 1):
        if moment:
            event = plan.events[moment - 1]
            event.tell(literal)
            for session in sessions:
                session.feed(event.sentence())
        for question, agents, things in schedule.get(moment, []):
            expected = literal_value(literal, question.formula, agents, things)
            for session in sessions:
                (reply,) = session.feed(question.text)
                assert reply.answer.formula == question.formula, question.text
                assert as_set(reply.answer.value) == expected, (question.text, type(session.story.engine))


# ------------------------------------------------------------------ beyond the story language


def _engine_actions(draw_steps, agents):
    """Presence changes with any Φ, and ontic actions by any actor, present or not."""
    atoms = [Atom("In", (obj, box)) for obj in ("cube", "ball") for box in CONTAINERS]
    for kind, actor, phi, atom, positive in draw_steps:
        who = agents[actor % len(agents)]
        if kind == 0:
            yield PresenceChange(who, frozenset(a for k, a in enumerate(agents) if phi >> k & 1))
        else:
            chosen = [atoms[(atom + k) % len(atoms)] for k in range(1 + kind % 3)]
            yield Action(who, frozenset(Assignment(a, bool(positive >> k & 1)) for k, a in enumerate(chosen)))


def _literal_changes(spec, agents):
    if isinstance(spec, PresenceChange):
        inside, outside = spec.present, set(agents) - spec.present
        changes = {(True, ("sees", j, k)) for j in inside for k in inside if j != k}
        changes |= {(False, ("sees", j, k)) for j in inside for k in outside}
        return changes | {(False, ("sees", k, j)) for j in inside for k in outside}
    return {(a.positive, (a.atom.predicate, *a.atom.args)) for a in spec.assignments}


engine_steps = st.lists(
    st.tuples(st.integers(0, 3), st.integers(0, 9), st.integers(0, 15), st.integers(0, 9), st.integers(0, 7)),
    max_size=10,
)


@given(
    engine_steps,
    st.sets(st.sampled_from(AGENTS)),
    st.lists(
        st.tuples(st.lists(st.sampled_from(AGENTS), max_size=5), st.integers(0, 5), st.booleans()),
        min_size=1,
        max_size=6,
    ),
)
def test_engines_are_exact_for_any_observers_and_any_presence(draw_steps, seeing, formulas):
    """Actors out of sight, several agents changing presence at once, +p and -p together."""
    agents = list(AGENTS)
    initial = [Sees(i, j) for i in seeing for j in seeing if i != j] + [Atom("In", ("cube", "box 1"))]
    engines = [create(engine, agents, initial) for engine in ENGINES]
    literal = LiteralStory(AGENTS, CONTAINERS, present=set(seeing), facts={("In", "cube", "box 1")})
    literal.begin()
    for spec in _engine_actions(draw_steps, agents):
        literal.act(spec.actor, _literal_changes(spec, agents))
        for engine in engines:
            engine.apply(spec)
    for chain, which, negated in formulas:
        inner = Atom("In", ("cube" if which % 2 else "ball", CONTAINERS[which % 3]))
        if which == 5:
            inner = Sees(chain[0] if chain else "A", "B")
        formula = believes_chain(chain, Not(inner) if negated else inner)
        expected = literal.current().satisfies(formula)
        assert [engine.holds(formula) for engine in engines] == [expected] * len(engines), formula


def test_an_agent_named_late_is_one_that_was_always_out_of_the_room():
    """Naming D only at the end changes nothing about A, B or C, and D believes s0."""
    early = create(
        "view", ["A", "B", "C", "D"], [Sees("A", "B"), Sees("B", "A"), Atom("In", ("cube", "box 1"))]
    )
    late = create("view", ["A", "B"], [Sees("A", "B"), Sees("B", "A"), Atom("In", ("cube", "box 1"))])
    steps = [
        PresenceChange("C", frozenset({"A", "B", "C"})),
        Action("C", frozenset({Assignment(Atom("In", ("cube", "box 1")), False)})),
        PresenceChange("A", frozenset({"B", "C"})),
        Action("B", frozenset({Assignment(Atom("In", ("cube", "box 2")), True)})),
    ]
    for spec in steps:
        early.apply(spec)
        late.apply(spec)
    late.add_agent("D")
    for chain in (["A"], ["B", "A"], ["D"], ["C", "D"], ["D", "C", "A"]):
        for box in ("box 1", "box 2"):
            formula = believes_chain(chain, Atom("In", ("cube", box)))
            assert early.holds(formula) == late.holds(formula)
    assert late.holds(Believes("D", Atom("In", ("cube", "box 1"))))
