"""Model queries (Definition 4): the tuples of `(O ∪ A)^n` that make a query true, on Example 2's s4."""

from __future__ import annotations

from collections.abc import Callable
from itertools import product

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.support.example_2 import CUBE, X, Y, example_2
from tomcli.errors import TomError
from tomcli.logic import queries
from tomcli.logic.formulas import (
    And,
    Atom,
    Believes,
    Formula,
    Not,
    Or,
    Sees,
    Var,
    believes_chain,
    in_atom,
    substitute,
    terms,
    variables,
)
from tomcli.logic.models import EpistemicModel, EpistemicState
from tomcli.logic.queries import answer

CONSTANTS = [CUBE, "box 1", "box 2", "box 3"]
AGENTS = ["A", "B"]


def s4() -> EpistemicState:
    """Example 2, with A and B seeing each other again at the end (so `Sees` has answers too)."""
    return example_2({Sees("A", "B"), Sees("B", "A")})


def constants_at(state: EpistemicState) -> Callable[[str, int], frozenset[str]]:
    """What an engine's `constants_at` says: constants at that argument of an atom true somewhere."""

    def occurs(predicate: str, position: int) -> frozenset[str]:
        return frozenset(
            atom.args[position]
            for label in state.model.labels.values()
            for atom in label
            if isinstance(atom, Atom) and atom.predicate == predicate
        )

    return occurs


def ask(query: Formula, narrowed: bool = False) -> set[tuple[str, ...]]:
    state = s4()
    return answer(state.holds, query, CONSTANTS, AGENTS, constants_at(state) if narrowed else None)


def test_example_4_where_is_the_cube():
    assert ask(in_atom(CUBE, X)) == {("box 2",)}


def test_example_4_where_does_a_believe_the_cube_is():
    assert ask(Believes("A", in_atom(CUBE, X))) == {("box 1",)}
    assert ask(believes_chain(["B", "A"], in_atom(CUBE, X))) == {("box 1",)}
    assert ask(Believes("B", in_atom(CUBE, X))) == {("box 2",)}


def test_a_query_without_variables_answers_the_empty_tuple_or_nothing():
    assert ask(Believes("A", in_atom(CUBE, "box 1"))) == {()}
    assert ask(Believes("A", in_atom(CUBE, "box 2"))) == set()


def test_two_variables_answer_pairs():
    assert ask(in_atom(X, Y)) == {(CUBE, "box 2")}
    assert ask(Believes("A", in_atom(X, Y))) == {(CUBE, "box 1")}
    assert ask(Sees(X, Y)) == {("A", "A"), ("A", "B"), ("B", "A"), ("B", "B")}


def test_a_variable_repeated_is_one_unknown():
    assert ask(And(in_atom(CUBE, X), Not(Believes("A", in_atom(CUBE, X))))) == {("box 2",)}


def test_a_variable_where_only_an_agent_may_stand_ranges_over_agents_only():
    """`B_x φ` and `x ◁ y` are formulas only for agents x, y: boxes are never tried there."""
    assert ask(Believes(X, in_atom(CUBE, "box 1"))) == {("A",)}
    assert ask(Believes(X, in_atom(CUBE, "box 3"))) == set()
    assert ask(Not(Believes(X, in_atom(CUBE, "box 3")))) == {("A",), ("B",)}
    assert ask(Believes(X, in_atom(CUBE, Y))) == {("A", "box 1"), ("B", "box 2")}


def test_other_variables_range_over_objects_and_agents():
    everything = {(c,) for c in CONSTANTS + AGENTS}
    assert ask(Not(in_atom(CUBE, X))) == everything - {("box 2",)}


QUERIES = [
    in_atom(CUBE, X),
    Not(in_atom(CUBE, X)),
    Believes("A", Not(in_atom(X, "box 1"))),
    in_atom(X, Y),
    Not(in_atom(X, Y)),
    And(Not(in_atom(CUBE, X)), Believes("B", Not(in_atom(CUBE, Y)))),
    Believes(X, Not(in_atom(CUBE, Y))),
]


@pytest.mark.parametrize("query", QUERIES, ids=map(str, QUERIES))
def test_constants_no_true_atom_holds_are_tried_once_with_the_same_answer(query):
    """The answer with `constants_at` is Definition 4's, for fewer evaluations."""
    state, calls = s4(), []

    def counted(formula: Formula) -> bool:
        calls.append(formula)
        return state.holds(formula)

    plain = answer(counted, query, CONSTANTS, AGENTS)
    tried = len(calls)
    calls.clear()
    assert answer(counted, query, CONSTANTS, AGENTS, constants_at(state)) == plain
    assert len(calls) < tried


def brute_force(state: EpistemicState, query: Formula, constants: list[str], agents: list[str]) -> set:
    """Definition 4 word for word: every tuple of `(O ∪ A)^n` (agents only where only they may stand)."""
    agent_only = {term for term, only in terms(query) if only and isinstance(term, Var)}
    open_vars = variables(query)
    domains = [agents if var in agent_only else constants + agents for var in open_vars]
    return {
        values
        for values in product(*domains)
        if state.holds(substitute(query, dict(zip(open_vars, values, strict=True))))
    }


NAMES = ["cube", "ball", "box 1", "box 2", "box 3"]
TERMS = st.sampled_from([*NAMES, Var("x"), Var("y"), Var("z")])
AGENT_TERMS = st.sampled_from(["A", "B", Var("x"), Var("w")])
LITERALS = st.one_of(
    st.builds(lambda a, b: in_atom(a, b), TERMS, TERMS),
    st.builds(Sees, AGENT_TERMS, AGENT_TERMS),
)
FORMULAS = st.recursive(
    LITERALS,
    lambda inner: st.one_of(
        st.builds(Not, inner),
        st.builds(And, inner, inner),
        st.builds(Or, inner, inner),
        st.builds(Believes, AGENT_TERMS, inner),
    ),
    max_leaves=5,
)


@st.composite
def states(draw) -> EpistemicState:
    """A random two-agent model of up to three worlds, labelled with `In` and `◁` atoms."""
    worlds = tuple(range(draw(st.integers(1, 3))))
    located = [in_atom(o, c) for o in NAMES for c in NAMES if o != c][:8]
    atoms = [*located, Sees("A", "B"), Sees("B", "A")]
    labels = {w: frozenset(draw(st.sets(st.sampled_from(atoms), max_size=4))) for w in worlds}
    pairs = st.sets(st.tuples(st.sampled_from(worlds), st.sampled_from(worlds)), min_size=1)
    return EpistemicState(EpistemicModel(worlds, {"A": draw(pairs), "B": draw(pairs)}, labels), 0)


@given(states(), FORMULAS)
def test_joined_and_narrowed_answers_are_definition_4s(state, query):
    """Solving conjuncts apart and joining them, with alike constants tried once, changes no answer."""
    try:
        got = answer(state.holds, query, NAMES, ["A", "B"], constants_at(state))
    except TomError:
        return  # only for answers over MAX_TUPLES, which these small cases never reach
    assert got == brute_force(state, query, NAMES, ["A", "B"])


def test_an_answer_too_long_to_list_is_refused_with_its_size(monkeypatch):
    monkeypatch.setattr(queries, "MAX_TUPLES", 10)
    with pytest.raises(TomError, match="this query has 35 answers"):
        ask(Not(in_atom(X, Y)))
    with pytest.raises(TomError, match="this query has 1,225 answers"):  # counted, never listed
        ask(And(Not(in_atom(X, Y)), Not(in_atom(Var("z"), Var("w")))))


def test_conjuncts_without_shared_variables_are_solved_apart():
    """Six one-variable conjuncts cost six small searches, not |O ∪ A|^6 evaluations: a query must not
    cost the product of its variables' ranges."""
    state, calls = s4(), []

    def counted(formula: Formula) -> bool:
        calls.append(formula)
        return state.holds(formula)

    beliefs = And(Believes("A", in_atom(CUBE, Y)), Believes("B", in_atom(CUBE, Var("z"))))
    query = And(in_atom(CUBE, X), beliefs)
    assert answer(counted, query, CONSTANTS, AGENTS, constants_at(state)) == {("box 2", "box 1", "box 2")}
    assert len(calls) <= 3 * 3


def counting(state: EpistemicState) -> tuple[Callable[[Formula], bool], list[Formula]]:
    """`state.holds`, and the formulas it was asked, in order."""
    calls: list[Formula] = []

    def counted(formula: Formula) -> bool:
        calls.append(formula)
        return state.holds(formula)

    return counted, calls


def test_a_disjunction_is_counted_before_it_is_listed(monkeypatch):
    """Guards that the answer cap holds for disjunctions: their disjuncts are solved apart and the
    answer counted before any tuple is listed or tried (a disjunction of four atoms over eight
    variables was tried on every tuple of the eight, |O ∪ A|^8, before the cap was looked at)."""
    monkeypatch.setattr(queries, "MAX_TUPLES", 1_000)
    state = s4()
    counted, calls = counting(state)
    atoms = [in_atom(Var(f"x{k}"), Var(f"y{k}")) for k in range(4)]
    query = Or(Or(atoms[0], atoms[1]), Or(atoms[2], atoms[3]))
    with pytest.raises(TomError, match=r"this query has [\d,]+ answers, more than the 1,000"):
        answer(counted, query, CONSTANTS, AGENTS, constants_at(state))
    assert len(calls) <= 4 * 4 * 4  # each disjunct on its own two variables' cells
    small = Or(in_atom(CUBE, X), in_atom(Y, "box 3"))
    assert answer(state.holds, small, CONSTANTS, AGENTS, constants_at(state)) == brute_force(
        state, small, CONSTANTS, AGENTS
    )


def test_a_formula_with_too_many_tuples_to_try_is_refused_before_any_is_tried(monkeypatch):
    """Guards the time of a formula that cannot be split (a belief of a disjunction): it is refused
    with the count of tuples it would be tried on, not tried on them one by one."""
    monkeypatch.setattr(queries, "MAX_TRIED", 5)
    state = s4()
    counted, calls = counting(state)
    query = Believes("A", Or(in_atom(X, Y), in_atom(Var("z"), "box 1")))
    with pytest.raises(TomError, match=r"this query has [\d,]+ tuples of constants to try") as refused:
        answer(counted, query, CONSTANTS, AGENTS, constants_at(state))
    assert calls == [] and "ask it in parts" in refused.value.hint


class Counted(frozenset):
    """A cell that counts the intersections taken of it (`Relation.joined` intersects cells)."""

    taken = 0

    def __and__(self, other):
        Counted.taken += 1
        return Counted(frozenset(self) & frozenset(other))


def test_a_join_looks_rows_up_rather_than_trying_every_pair(monkeypatch):
    """Guards the time of `In(x, box 9) & ~B_B In(x, box 9)` among thousands of objects, or of
    `Who knows where …?` among thousands of agents: joining two relations of n one-constant rows
    must intersect about n pairs of cells, not n² (which took minutes at 10,000)."""
    monkeypatch.setattr(Counted, "taken", 0)
    rows = 2_000
    mine = queries.Relation((X,), tuple((Counted({f"c{k}"}),) for k in range(rows)))
    theirs = queries.Relation(
        (X, Y), tuple((Counted({f"c{k}"}), Counted({"box"})) for k in range(0, rows, 2))
    )
    wide = queries.Relation((X, Y), ((Counted({"c1", "c3", "d"}), Counted({"bag"})),))
    joined = mine.joined(queries.Relation((X, Y), theirs.rows + wide.rows))
    assert Counted.taken <= 3 * rows
    assert set(joined.tuples()) == {(f"c{k}", "box") for k in range(0, rows, 2)} | {
        ("c1", "bag"),
        ("c3", "bag"),
    }
