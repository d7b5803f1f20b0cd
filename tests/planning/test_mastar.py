"""mA* domains: read as written, their initial state, their actions' effects, shortest plans."""

from __future__ import annotations

from itertools import product as sequences
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tests.support.storytelling import SHARED
from tomcli.errors import TomError
from tomcli.logic.bisimulation import Colours, state_fingerprint
from tomcli.logic.engines.general.compact import contract, to_state, update
from tomcli.planning.mastar import (
    All,
    Any_,
    B,
    C,
    Compiled,
    Lit,
    Neg,
    _Factored,
    _Whole,
    achieved,
    apply,
    atom,
    groups,
    holds,
    initial_state,
    known_length,
    read_domain,
    read_file,
    replays,
    solve,
    space,
)

# A coin in a box: a opens it and peeks; b sees what a does only while looking; a can shout.
COIN = """
fluent tail, opened, looking_b;
action open, peek, shout, call_b;
agent a, b;

executable open;
open causes opened;
a observes open;
b observes open if looking_b;

executable peek if opened;
peek determines tail;
a observes peek;
b aware_of peek if looking_b;

executable shout if B(a, tail), tail;
shout announces tail;
a observes shout;
b observes shout if looking_b;

executable call_b if -looking_b;
call_b causes looking_b;
a observes call_b;
b observes call_b;

initially tail, -opened, -looking_b;
initially C([a,b], -opened);
initially C([a,b], -looking_b);
"""


def domain(goal: str):
    return read_domain(COIN + goal, "<coin>")


def test_a_domain_is_read_as_written():
    coin = domain("goal B(a, tail);")
    assert coin.fluents == ["tail", "opened", "looking_b"] and coin.agents == ["a", "b"]
    assert list(coin.actions) == ["open", "peek", "shout", "call_b"]
    peek = coin.actions["peek"]
    assert peek.senses == Lit("tail") and set(peek.full) == {"a"} and set(peek.partial) == {"b"}
    assert coin.goals == [B("a", Lit("tail"))]


def test_the_initial_state_is_the_valuations_of_the_common_knowledge():
    state = initial_state(domain("goal tail;"))
    assert len(state.model.worlds) == 2  # tail or not: nothing else is open
    assert not holds(state.model, state.actual, B("a", Lit("tail")))
    assert holds(state.model, state.actual, C(("a", "b"), Lit("opened", positive=False)))


def test_sensing_tells_the_full_observer_and_a_partial_one_only_that_it_happened():
    coin = domain("goal B(a, tail);")
    state = initial_state(coin)
    for name in ("call_b", "open", "peek"):
        state = apply(coin, coin.actions[name], state)
        assert state is not None
    assert holds(state.model, state.actual, B("a", Lit("tail")))
    assert not holds(state.model, state.actual, B("b", Lit("tail")))  # b saw a peek, not the coin
    assert holds(state.model, state.actual, B("b", B("a", Lit("tail")))) is False
    assert apply(coin, coin.actions["call_b"], state) is None  # b is looking already


def test_the_plan_found_is_a_shortest_one_and_is_replayed():
    coin = domain("goal C([a,b], tail);")
    found = solve(coin)
    assert found.solved and found.replayed and len(found.plan) == 4
    assert set(found.plan) == {"call_b", "open", "peek", "shout"}
    for length in range(len(found.plan)):
        for plan in sequences(list(coin.actions), repeat=length):
            assert not replays(coin, plan), plan


def test_no_plan_within_the_bound_is_said():
    found = solve(domain("goal B(b, -tail);"), max_depth=4)
    assert not found.solved and found.plan == () and "no plan" in (found.limit or "")


def test_a_goal_true_at_the_start_needs_nothing():
    coin = domain("goal tail;")
    assert achieved(coin, initial_state(coin)) and solve(coin).plan == ()


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("fluent p; action go; agent a; go causes q p;", "expected if, found p"),
        ("fluent p; action go; agent a; executable jump;", "no action called 'jump'"),
        ("fluent p; agent a; a sings;", "expected 'observes' or 'aware_of'"),
        ("fluent p; wibble p;", "opens no statement"),
        ("fluent p; agent a; goal B(a, p;", "expected )"),
        ("fluent p; agent a; goal p $ q;", "unexpected character '$'"),
    ],
)
def test_what_cannot_be_read_is_refused_at_its_line(text, message):
    with pytest.raises(TomError) as refused:
        read_domain(text, "<bad>")
    assert message in refused.value.message and refused.value.line == 1


def test_a_belief_of_several_formulas_is_their_conjunction():
    coin = read_domain("fluent p, q; agent a; initially p, q; goal B(a, p, -q);", "<and>")
    assert coin.goals == [B("a", All((Lit("p"), Neg(Lit("q")))))]


FORMULAS = st.recursive(
    st.builds(Lit, st.sampled_from(["tail", "opened", "looking_b", "undeclared"]), st.booleans()),
    lambda inner: st.one_of(
        st.builds(Neg, inner),
        st.builds(lambda fs: All(tuple(fs)), st.lists(inner, max_size=3)),
        st.builds(lambda fs: Any_(tuple(fs)), st.lists(inner, max_size=3)),
        st.builds(B, st.sampled_from(["a", "b", "nobody"]), inner),
        st.builds(C, st.sampled_from([("a",), ("b",), ("a", "b")]), inner),
    ),
    max_leaves=6,
)


@settings(max_examples=examples(2))
@given(
    st.lists(st.sampled_from(["open", "peek", "shout", "call_b"]), max_size=6), st.lists(FORMULAS, max_size=4)
)
def test_the_search_states_are_the_general_engines_states(names, formulas):
    """Action by action, the compact state the search makes is bisimilar to the general engine's,
    each action can be done in one exactly when in the other, and every formula means the same."""
    coin = domain("goal C([a,b], tail);")
    compiled = Compiled(coin)
    moves = dict(compiled.moves)
    colours: Colours = {}

    def atoms(label: int) -> frozenset:
        return frozenset(atom(f) for i, f in enumerate(coin.fluents) if label >> i & 1)

    _, compact = contract(compiled.initial(), {})
    state = initial_state(coin)
    for name in [None, *names]:
        if name is not None:
            after = apply(coin, coin.actions[name], state)
            move = moves[name]
            fast = update(compact, move.happening(compact)) if move.executable(compact, 0) else None
            assert (after is None) == (fast is None), name
            if after is None or fast is None:
                break
            state, (_, compact) = after, contract(fast, {})
        engine = to_state(compact, coin.agents, atoms)
        assert state_fingerprint(engine, colours) == state_fingerprint(state, colours)
        assert compiled.achieved(compact) == achieved(coin, state)
        for formula in formulas:
            assert compiled.test(formula)(compact, 0) == holds(state.model, state.actual, formula), formula


@settings(max_examples=examples(2))
@given(
    st.lists(st.sampled_from(["open", "peek", "shout", "call_b"]), max_size=6), st.lists(FORMULAS, max_size=4)
)
def test_the_factored_states_are_the_whole_states(names, formulas):
    """The coin, its lid and b's looking are three groups no action links: action by action, the
    product of the factors is bisimilar to the one compact state, each action can be done in one
    exactly when in the other, and every formula, read on the factors it names, means the same."""
    coin = domain("goal C([a,b], tail);")
    assert groups(coin) == [["tail"], ["opened"], ["looking_b"]]
    whole, factored = _Whole(Compiled(coin)), space(coin)
    assert isinstance(factored, _Factored)
    colours: Colours = {}
    (_, one), (_, parts) = whole.start(), factored.start()
    for move in [None, *(whole.names.index(name) for name in names)]:
        if move is not None:
            after, then = whole.after(one, move), factored.after(parts, move)
            if after is None:  # cannot be done, or changes nothing: the same state, factored
                assert then is None or then[1] == parts
                continue
            assert then is not None
            (_, one), (_, parts) = after, then
        product = factored.store.expanded(factored.store.kept(parts, (0, 1, 2)))
        assert contract(product, colours)[0] == contract(one, colours)[0]
        assert factored.achieved(parts) == whole.achieved(one)
        for formula in formulas:
            assert factored.holds(parts, formula) == whole.compiled.test(formula)(one, 0), formula


def test_fluents_an_action_reads_or_writes_together_are_one_group():
    linked = read_domain(
        "fluent p, q, r, s; action go, look; agent a; go causes p if q; look determines r;"
        "initially p, q, r, s; initially C([a], r | s); goal p;",
        "<linked>",
    )
    assert groups(linked) == [["p", "q"], ["r", "s"]]
    believed = read_domain("fluent p, q; action go; agent a; go causes p if B(a, q); goal p;", "<b>")
    assert groups(believed) == [["p", "q"]]  # read in each world, a belief links everything


def test_a_split_domain_is_refused_as_a_whole():
    with pytest.raises(TomError) as refused:
        solve(read_domain("fluent p, q, r; action go; agent a; go causes p; initially p; goal p;", "<bad>"))
    assert "leaves q, r unsaid" in refused.value.message


def test_a_fluent_named_twice_is_one_fluent():
    twice = read_domain("fluent p, q, p; agent a; initially p, q; goal p;", "<twice>")
    assert twice.fluents == ["p", "q"] and len(initial_state(twice).model.worlds) == 4


def test_what_initially_leaves_unsaid_is_what_common_knowledge_says():
    state = initial_state(
        read_domain("fluent p, q; agent a; initially p; initially C([a], -q); goal p;", "<ck>")
    )
    assert state.model.labels[state.actual] == {atom("p")}


def test_a_file_with_no_goal_is_no_problem_to_solve():
    with pytest.raises(TomError) as refused:
        read_domain("fluent p; agent a; initially p;", "<no goal>")
    assert "no goal" in refused.value.message and refused.value.hint


def test_an_actual_world_left_unsaid_is_refused():
    with pytest.raises(TomError) as refused:
        initial_state(read_domain("fluent p, q; agent a; initially p; goal p;", "<bad>"))
    assert "leaves q unsaid" in refused.value.message


# ---------------------------------------------------------------------- the benchmarks, read as written

MA_STAR = SHARED / "data" / "planning" / "ma_star"
QUICK = [
    *sorted((MA_STAR / "CoinBox").glob("Coin_in_the_Box__pl_[2-5].txt")),
    *sorted((MA_STAR / "Grapevine" / "Grapevine_3").glob("Grapevine_3__pl_[2-4].txt")),
    *sorted((MA_STAR / "SC" / "SC_4_1").glob("*__pl_3.txt")),
    MA_STAR / "CC" / "CC_2_4_4" / "CC_2_4_4__pl_3.txt",  # 4,096 worlds no agent tells apart
]


@pytest.mark.skipif(not MA_STAR.is_dir(), reason="the mA* benchmarks are not in ../shared/data/planning")
@pytest.mark.parametrize("path", QUICK, ids=lambda p: Path(p).stem)
def test_a_benchmark_instance_is_solved_no_longer_than_its_known_plan_and_replayed(path):
    found = solve(read_file(str(path)))
    length = known_length(str(path))
    assert found.solved and found.replayed
    assert length is not None and len(found.plan) <= length
