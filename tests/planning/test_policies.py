"""Implicitly coordinated policies: AND/OR search over DEL states, bisimilar nodes merged, replayed."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.planning.test_maepl import DOORS, KR2021, ROUTES, line
from tests.support.examples import examples
from tomcli.logic.bisimulation import state_fingerprint
from tomcli.planning.maepl import compile_problem, read_file, read_problem
from tomcli.planning.mastar import B, Lit
from tomcli.planning.policies import (
    NO_POLICY,
    Bound,
    Compact,
    State,
    applicable,
    globals_of,
    outcome,
    replays,
    search,
    solve,
)

ABSENT = "the KR 2021 benchmarks are not in ../shared/data/planning/kr2021"

# a flips a coin and sees how it lands, b does not; then a must press the button of that side.  No
# one sequence of actions works: what a presses depends on what she saw, so the policy branches.
BUTTONS = """
_domain Buttons {
    _announce_enabled = false
    _types = [agent]
    _propositions = [ heads() flipped() pressed() presses(agent p) flips(agent a) ]
    _action flip (agent a) {
        _cost = 100  _owner = agent a  _designated_events = [up, down]
        _event up {
            _preconditions = ( AND(NOT(flipped()), flips(a)) )
            _effect_add = [ flipped(), heads() ] _effect_delete = [ ]
        }
        _event down {
            _preconditions = ( AND(NOT(flipped()), flips(a)) )
            _effect_add = [ flipped() ] _effect_delete = [ heads() ]
        }
        _reachability = { a = { (up) (down) } _rest = { (up, down) } }
    }
    _action press_heads (agent p) {
        _cost = 100  _owner = agent p  _designated_events = [e]
        _event e {
            _preconditions = ( AND(flipped(), heads(), presses(p)) ) _effect_add = [ pressed() ]
            _effect_delete = [ ]
        }
        _reachability = { _rest = { (e) } }
    }
    _action press_tails (agent p) {
        _cost = 100  _owner = agent p  _designated_events = [e]
        _event e {
            _preconditions = ( AND(flipped(), NOT(heads()), presses(p)) ) _effect_add = [ pressed() ]
            _effect_delete = [ ]
        }
        _reachability = { _rest = { (e) } }
    }
}
_problem Buttons {
    _objects = { agent = [a, b] }
    _initial_state = [ flips(a) presses(%(presser)s) ]
    _world w0 [ ]
    _goal = [ pressed() ]
    _designated_worlds = [ w0 ]
    _reflexivity = false
    _reachability = { a = { (w0) } b = { (w0) } }
}
"""


def buttons(presser: str = "a") -> str:
    return BUTTONS % {"presser": presser}


def test_a_policy_branches_on_what_its_agent_saw():
    found = solve(read_problem(buttons()))
    assert found.solved and found.replayed and found.branches
    assert found.cost == 200 and found.policy is not None and found.policy.height == 2
    (step,) = found.to_json()["plan"]
    assert step["do"] == "flip(a)" and step["by"] == "a"
    assert sorted(map(tuple, step["branches"])) == [("press_heads(a)",), ("press_tails(a)",)]
    assert found.plan == ()  # no linear plan to give


def test_the_policy_is_printed_as_a_tree_of_outcomes():
    found = solve(read_problem(buttons()))
    assert found.policy is not None
    lines = found.policy.lines()
    assert lines[0] == "[1] flip(a)"
    assert {lines[2].strip(), lines[4].strip()} == {"press_heads(a)", "press_tails(a)"}
    assert all(line.startswith("  if outcome") for line in (lines[1], lines[3]))


def test_an_agent_acts_on_what_only_it_knows():
    found = solve(read_problem(DOORS % {"announce": "false"}))
    assert found.solved and found.replayed and found.plan == ("stop(left,a)",) and found.cost == 1


def test_the_cheapest_policy_wins_over_the_shortest():
    found = solve(read_problem(ROUTES))
    assert found.plan == ("step(a)", "finish(a)") and found.cost == 200 and found.replayed


@settings(max_examples=examples(0.3))
@given(st.integers(min_value=1, max_value=14))
def test_bisimilar_outcomes_are_one_node_and_the_policy_is_linear(cells):
    found = solve(read_problem(line(cells)))
    assert found.solved and found.replayed and not found.branches
    assert len(found.plan) == cells - 1 and found.cost == 100 * (cells - 1)
    # Heads and tails are two outcomes a step, never more: without merging they would double.
    assert found.explored <= 2 * cells


def test_the_search_gives_up_past_its_limit():
    found = solve(read_problem(line(8)), max_states=3)
    assert not found.solved and found.limit is not None and "3 states" in found.limit


def test_announcements_enabled_where_none_is_needed_change_nothing():
    found = solve(read_problem(DOORS % {"announce": "true"}))
    assert found.solved and found.replayed and found.plan == ("stop(left,a)",) and found.cost == 1


@settings(max_examples=examples(0.3))
@given(st.integers(min_value=1, max_value=6))
def test_the_compact_states_are_the_general_engines(cells):
    compiled = compile_problem(read_problem(line(cells)))
    compact = Compact.of(compiled)
    for start in compiled.starts:
        colours: dict = {}
        again = compact.general(compact.state(start))
        assert state_fingerprint(again, colours) == state_fingerprint(start, colours)


def test_a_replay_refuses_a_policy_that_does_not_reach_the_goal():
    compiled = compile_problem(read_problem(buttons()))
    found = search(compiled)
    assert found.solved and found.replayed
    colours: dict = {}
    start = compiled.starts[0]
    assert not replays(compiled, {}, colours)  # nothing done: the goal does not hold
    key = state_fingerprint(start, colours)
    assert not replays(compiled, {key: "press_heads(a)"}, colours)  # a cannot know it may
    assert not replays(compiled, {key: "flip(a)"}, colours)  # and then nothing pressed


def test_no_policy_where_the_agent_who_must_act_did_not_see():
    # b presses, but only a saw the coin: b can never know which button it may press.
    found = solve(read_problem(buttons("b")))
    assert not found.solved and found.limit == NO_POLICY and found.to_json()["reason"] == NO_POLICY


# ---------------------------------------------------------------------- the planner's own instances


@pytest.mark.skipif(not KR2021.is_dir(), reason=ABSENT)
def test_mapf_with_destination_uncertainty_is_solved_with_a_branching_policy():
    found = solve(read_file(str(KR2021 / "MAPF" / "MAPF_1.maepl")))
    assert found.solved and found.replayed and found.branches
    assert found.policy is not None and found.cost == 100 * found.policy.height
    record = json.loads(json.dumps(found.to_json()))
    assert record["branches"] and any(isinstance(step, dict) for step in record["plan"])


@pytest.mark.skipif(not KR2021.is_dir(), reason=ABSENT)
@pytest.mark.parametrize("number", [1, 2, 10, 50])
def test_coin_flip_instances_are_solved_one_throw_a_step(number):
    found = solve(read_file(str(KR2021 / "Coin_Flip" / f"Coin_Flip_{number}.maepl")))
    assert found.solved and found.replayed and not found.branches
    assert len(found.plan) == number - 1 and found.cost == 100 * (number - 1)


@pytest.fixture(scope="module")
def block_search():
    """Block_Search solved once: about 3 s of processor time (2,861 states, 24 actions of which 16
    are announcements), the one instance that needs them, so its tests share it."""
    if not KR2021.is_dir():
        pytest.skip(ABSENT)
    problem = read_file(str(KR2021 / "Block_Search" / "Block_Search.maepl"))
    return compile_problem(problem), solve(problem)


def test_block_search_is_solved_with_announcements_and_replayed(block_search):
    _, found = block_search
    assert found.solved and found.replayed and found.branches
    # R finds the cross, H the circle (or each what the other says): at worst 8 steps of 100.
    assert found.cost == 800 and found.policy is not None and found.policy.height == 8
    steps = _steps(found.policy)
    assert any(s.startswith("announce(R,") for s in steps) and any(s.startswith("announce(H,") for s in steps)


def test_block_search_announcements_are_their_owners_and_need_their_belief(block_search):
    compiled, found = block_search
    assert found.policy is not None
    said = [s for s in _steps(found.policy) if s.startswith("announce")]
    assert said
    for step in said:
        owner, fluent = step.removeprefix("announce(").removesuffix(")").split(",", 1)
        action = next(a for a in compiled.actions if a.step == step)
        assert action.events[0].precondition == B(owner, Lit(fluent))
        assert action.owner == owner and action.cost == 100


def _steps(branch) -> set[str]:
    """Every step a policy takes on any branch."""
    found: set[str] = set()
    frontier = [branch]
    while frontier:
        node = frontier.pop()
        if node.step is not None:
            found.add(node.step)
        frontier += node.different
    return found


# ---------------------------------------------------------------------- against an exhaustive search

# Path finding with destination uncertainty as the KR 2021 planner's MAPF instances write it, on a
# line of cells with a side cell: two agents, each knowing only its own destination (one of two).
CORRIDOR = """
_domain Corridor {
    _announce_enabled = false
    _types = [agent, pos]
    _propositions = [ at(agent a, pos p) adj(pos p1, pos p2) goal(agent a, pos p) free(pos p)
                      stopped(agent a) ]
    _action move (pos from, pos to, agent agent) {
        _cost = 100  _owner = agent agent  _designated_events = [e]
        _event e {
            _preconditions = ( AND(at(agent, from), free(to), adj(from, to), NOT(stopped(agent))) )
            _effect_add = [ at(agent, to), free(from) ] _effect_delete = [ at(agent, from), free(to) ]
        }
        _reachability = { agent = { (e) } _rest = { (e) } }
    }
    _action announce (pos p, agent agent) {
        _cost = %(announce)d  _owner = agent agent  _designated_events = [e]
        _event e {
            _preconditions = ( AND(at(agent, p), goal(agent, p), NOT(stopped(agent))) )
            _effect_add = [ stopped(agent) ] _effect_delete = [ ]
        }
        _reachability = { agent = { (e) } _rest = { (e) } }
    }
}
_problem Corridor {
    _objects = { agent = [a0, a1] pos = [%(cells)s] }
    _initial_state = [ %(links)s ]
    %(worlds)s
    _goal = [ AND(stopped(a0), stopped(a1)) ]
    _designated_worlds = [ w%(actual)d ]
    _reflexivity = false
    _reachability = { a0 = { (w0 w2) (w1 w3) } a1 = { (w0 w1) (w2 w3) } }
}
"""


def corridor(length: int, starts: tuple[int, int], goals: tuple[int, ...], actual: int, announce: int) -> str:
    """A line of `length` cells and a side cell `x` by the middle one; `goals` the two
    destinations of a0, then of a1 (cell numbers, `length` the side cell); world 2j+i gives a0
    its destination i and a1 its destination j."""
    names = [f"c{i}" for i in range(length)] + ["x"]
    pairs = [(f"c{i}", f"c{i + 1}") for i in range(length - 1)] + [(f"c{length // 2}", "x")]
    links = " ".join(f"adj({p}, {q}) adj({q}, {p})" for p, q in pairs)
    worlds = []
    for w in range(4):
        where = {names[starts[0]]: "a0", names[starts[1]]: "a1"}
        facts = [f"at({who}, {cell})" for cell, who in where.items()]
        facts += [f"free({cell})" for cell in names if cell not in where]
        facts += [f"goal(a0, {names[goals[w % 2]]})", f"goal(a1, {names[goals[2 + w // 2]]})"]
        worlds.append(f"_world w{w} [ {', '.join(facts)} ]")
    fields = {"cells": ", ".join(names), "links": links, "worlds": "\n    ".join(worlds)}
    return CORRIDOR % {**fields, "actual": actual, "announce": announce}


def exhaustive(compiled) -> int | None:
    """The least worst-case cost of a policy, by value iteration over every reachable global
    state (no bound, no ordering, no outcomes shared between states): None if there is none."""
    tops, _, value = every_value(compiled)
    found = [value.get(top) for top in tops]
    return None if None in found else max(found)  # type: ignore[type-var]


def every_value(compiled) -> tuple[list, dict, dict]:
    """The root keys, every reachable global state by key, and the least worst-case cost of a
    policy from each state that has one."""
    compact = Compact.of(compiled)
    colours: dict = {}
    roots = [compact.state(s) for s in compiled.starts[: len(compiled.problem.designated)]]
    start = State(roots[0].labels, roots[0].successors, tuple(r.designated[0] for r in roots))
    states: dict = {}
    edges: dict = {}
    frontier = [(key, make()) for key, make in globals_of(start, colours, compact.symmetric)]
    tops = [key for key, _ in frontier]
    while frontier:
        key, state = frontier.pop()
        if key in states:
            continue
        states[key] = state
        edges[key] = []
        if all(compact.goal(state, w) for w in state.designated):
            continue
        for act in compact.acts:
            worlds = tuple(sorted({v for d in state.designated for v in state.successors[act.owner][d]}))
            if not applicable(act, state, worlds):
                continue
            children = globals_of(outcome(act, state, worlds), colours, compact.symmetric)
            edges[key].append((act.action.cost, [child for child, _ in children]))
            frontier += [(child, make()) for child, make in children if child not in states]
    value = {k: 0 for k, s in states.items() if all(compact.goal(s, w) for w in s.designated)}
    changed = True
    while changed:
        changed = False
        for key, choices in edges.items():
            if key in value and value[key] == 0:
                continue
            costs = [
                cost + max(value[c] for c in children)
                for cost, children in choices
                if all(c in value for c in children)
            ]
            if costs and min(costs) < value.get(key, float("inf")):
                value[key] = min(costs)
                changed = True
    return tops, states, value


CELLS = st.integers(min_value=2, max_value=4)


@st.composite
def corridors(draw: st.DrawFn) -> str:
    length = draw(CELLS)
    cells = st.integers(min_value=0, max_value=length)
    starts = draw(st.lists(cells, min_size=2, max_size=2, unique=True))
    goals = tuple(draw(cells) for _ in range(4))
    announce = draw(st.sampled_from([0, 100, 250]))
    return corridor(length, (starts[0], starts[1]), goals, draw(st.integers(0, 3)), announce)


@settings(max_examples=examples(0.3), deadline=None)
@given(corridors())
def test_the_policy_costs_what_an_exhaustive_search_finds(text):
    compiled = compile_problem(read_problem(text))
    found = search(compiled)
    least = exhaustive(compiled)
    assert found.solved == (least is not None)
    if found.solved:
        assert found.cost == least and found.replayed


@settings(max_examples=examples(0.3), deadline=None)
@given(corridors())
def test_the_bound_never_exceeds_what_a_policy_from_the_state_costs(text):
    compiled = compile_problem(read_problem(text))
    _, states, value = every_value(compiled)
    bound = Bound(Compact.of(compiled))
    for key, state in states.items():
        if key in value and value[key] > 0:
            estimate = bound.estimate(state)
            assert estimate is not None and estimate <= value[key]


@pytest.mark.skipif(not KR2021.is_dir(), reason=ABSENT)
@pytest.mark.parametrize("number", [1, 2, 3])
def test_the_planners_smallest_instances_cost_what_an_exhaustive_search_finds(number):
    compiled = compile_problem(read_file(str(KR2021 / "MAPF" / f"MAPF_{number}.maepl")))
    found = search(compiled)
    assert found.solved and found.replayed and found.cost == exhaustive(compiled)
