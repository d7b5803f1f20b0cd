"""`.maepl` domains of the KR 2021 planner: read as written, compiled to event models, solved."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tests.support.storytelling import SHARED
from tomcli.errors import TomError
from tomcli.logic.engines.general.event_models import product as update
from tomcli.logic.models import EpistemicState
from tomcli.planning.maepl import (
    ANNOUNCE_COST,
    ANNOUNCED,
    And,
    Believes,
    Not,
    Pred,
    compile_problem,
    read_file,
    read_problem,
    reading,
)
from tomcli.planning.mastar import B, Lit, holds
from tomcli.planning.policies import Compact, applicable, solve

KR2021 = SHARED / "data" / "planning" / "kr2021"
ABSENT = "the KR 2021 benchmarks are not in ../shared/data/planning/kr2021"

# A coin passed along a line of cells, each cell's agent throwing it on; whoever throws sees how it
# lands, nobody else does.  The goal is the coin at the last cell.
THROW = """
_domain Line {
    _announce_enabled = false
    _types = [agent, cell, side]
    _propositions = [ heads(side s) at(cell c) next(cell c1, cell c2) turn(cell c, agent a) ]
    _action throw (cell c1, cell c2, side s, agent a) {
        _cost = 100
        _owner = agent a
        _designated_events = [up, down]
        _event up {
            _preconditions = ( AND(at(c1), next(c1, c2), turn(c1, a)) )
            _effect_add = [ at(c2), heads(s) ]
            _effect_delete = [ at(c1) ]
        }
        _event down {
            _preconditions = ( AND(at(c1), next(c1, c2), turn(c1, a)) )
            _effect_add = [ at(c2) ]
            _effect_delete = [ at(c1), heads(s) ]
        }
        _reachability = {
            a = { (up), (down) }
            _rest = { (up, down) }
        }
    }
}
_problem Line {
    _objects = { agent = [a, b]  cell = [%(cells)s]  side = [s] }
    _initial_state = [ %(links)s ]
    _world w0 [ at(c0) ]
    _goal = [ at(c%(last)d) ]
    _designated_worlds = [ w0 ]
    _reflexivity = false
    _reachability = { a = { (w0) } b = { (w0) } }
}
"""


def line(cells: int) -> str:
    """The throwing domain on `cells` cells, turns alternating between a and b."""
    names = " ".join(f"c{i}" for i in range(cells))
    links = " ".join(f"next(c{i}, c{i + 1}) turn(c{i}, {'ab'[i % 2]})" for i in range(cells - 1))
    return THROW % {"cells": names, "links": links, "last": cells - 1}


# Two ways to the goal: one step that costs 500, or two that cost 100 each.
ROUTES = """
_domain Routes {
    _announce_enabled = false
    _types = [agent]
    _propositions = [ done() half() ]
    _action leap (agent a) {
        _cost = 500  _owner = agent a  _designated_events = [e]
        _event e { _preconditions = ( NOT(done()) ) _effect_add = [ done() ] _effect_delete = [ ] }
        _reachability = { _rest = { (e) } }
    }
    _action step (agent a) {
        _cost = 100  _owner = agent a  _designated_events = [e]
        _event e { _preconditions = ( NOT(half()) ) _effect_add = [ half() ] _effect_delete = [ ] }
        _reachability = { _rest = { (e) } }
    }
    _action finish (agent a) {
        _cost = 100  _owner = agent a  _designated_events = [e]
        _event e { _preconditions = ( half() ) _effect_add = [ done() ] _effect_delete = [ ] }
        _reachability = { _rest = { (e) } }
    }
}
_problem Routes {
    _objects = { agent = [a] }
    _initial_state = [ ]
    _world w0 [ ]
    _goal = [ done() ]
    _designated_worlds = [ w0 ]
    _reflexivity = false
    _reachability = { a = { (w0) } }
}
"""

# a knows which door is hers, b does not: stopping at the right door needs a policy that branches
# from b's perspective (no one sequence of moves stops her at her door in both worlds).
DOORS = """
_domain Doors {
    _announce_enabled = %(announce)s
    _types = [agent, door]
    _propositions = [ mine(door d, agent a) stopped(agent a) ]
    _action stop (door d, agent a) {
        _cost = 1  _owner = agent a  _designated_events = [e]
        _event e { _preconditions = ( mine(d, a) ) _effect_add = [ stopped(a) ] _effect_delete = [ ] }
        _reachability = { _rest = { (e) } }
    }
}
_problem Doors {
    _objects = { agent = [a, b] door = [left, right] }
    _initial_state = [ ]
    _world w0 [ mine(left, a) ]
    _world w1 [ mine(right, a) ]
    _goal = [ AND(stopped(a), BELIEVES(b, stopped(a))) ]
    _designated_worlds = [ w0 ]
    _reflexivity = false
    _reachability = { a = { (w0) (w1) } b = { (w0 w1) } }
}
"""


def test_a_domain_and_problem_are_read_as_written():
    problem = read_problem(line(3), "line.maepl")
    (throw,) = problem.actions
    assert (throw.name, throw.owner, throw.cost, throw.designated) == (
        "throw",
        ("agent", "a"),
        100,
        ("up", "down"),
    )
    up = throw.events[0]
    assert up.precondition == And(
        (Pred("at", ("c1",)), Pred("next", ("c1", "c2")), Pred("turn", ("c1", "a")))
    )
    assert (up.adds, up.deletes) == ((Pred("at", ("c2",)), Pred("heads", ("s",))), (Pred("at", ("c1",)),))
    assert [(c.agent, c.groups) for c in throw.reachability] == [
        ("a", (("up",), ("down",))),
        ("_rest", (("up", "down"),)),
    ]
    assert problem.objects == (("agent", ("a", "b")), ("cell", ("c0", "c1", "c2")), ("side", ("s",)))
    assert [w.name for w in problem.worlds] == ["w0"] and problem.designated == ("w0",)
    assert not problem.announce


def test_goals_read_negation_and_belief():
    problem = read_problem(DOORS % {"announce": "false"})
    assert problem.goals == (And((Pred("stopped", ("a",)), Believes("b", Pred("stopped", ("a",))))),)
    assert read_problem(ROUTES).actions[0].events[0].precondition == Not(Pred("done", ()))


def test_bindings_no_world_allows_are_not_grounded():
    compiled = compile_problem(read_problem(line(4)))
    # 4 cells, 1 side, 2 agents: 32 bindings, of which only c_i -> c_{i+1} by the agent whose turn it is.
    assert sorted(a.step for a in compiled.actions) == [
        "throw(c0,c1,s,a)",
        "throw(c1,c2,s,b)",
        "throw(c2,c3,s,a)",
    ]


def test_the_initial_state_has_the_worlds_and_who_tells_them_apart():
    compiled = compile_problem(read_problem(DOORS % {"announce": "false"}))
    # w1 is in the initial node too: b considers it possible from the designated w0.
    assert len(compiled.starts) == 2
    model = compiled.starts[0].model
    assert sorted(model.successors(0, "a")) == [0] and sorted(model.successors(0, "b")) == [0, 1]


@pytest.mark.parametrize(("reflexivity", "considered"), [("false", []), ("true", [1])])
def test_a_world_in_no_group_is_possible_from_itself_only_with_reflexivity(reflexivity, considered):
    text = (DOORS % {"announce": "false"}).replace("b = { (w0 w1) }", "b = { (w0) }")
    text = text.replace("_reflexivity = false", f"_reflexivity = {reflexivity}")
    model = compile_problem(read_problem(text)).starts[0].model
    assert sorted(model.successors(1, "b")) == considered


def test_who_throws_learns_how_the_coin_landed_and_the_other_does_not():
    compiled = compile_problem(read_problem(line(2)))
    (throw,) = compiled.actions
    start = compiled.starts[0]
    outcomes = [after for m in throw.models(start.model) if (after := update(start, m, contracted=False))]
    assert len(outcomes) == 2  # heads and tails: both designated
    for state in outcomes:
        heads = Lit("heads(s)")
        knows = holds(state.model, state.actual, B("a", heads)) or holds(
            state.model, state.actual, B("a", Lit("heads(s)", False))
        )
        assert knows
        assert not holds(state.model, state.actual, B("b", heads))
        assert not holds(state.model, state.actual, B("b", Lit("heads(s)", False)))


def place(text: str, marker: str) -> tuple[int, int]:
    """The line and column (from 1) of the marker's first character in the text."""
    at = text.index(marker)
    return text.count("\n", 0, at) + 1, at - text.rfind("\n", 0, at)


@pytest.mark.parametrize(
    ("old", "new", "marker", "words"),
    [
        ("_cost = 100", "_cost = lots", "lots", "unexpected 'lots'"),
        ("_owner = agent a", "_owner = agent a,", ",\n", "unexpected ','"),
        ("[ at(c0) ]", "[ at(c0) ! ]", "!", "character '!'"),
        ("_designated_worlds = [ w0 ]", "_designated_worlds = [ w9 ]", "w9", "'w9'"),
        ("(up), (down)", "(up), (sideways)", "_action", "'sideways'"),
        ("_goal = [ at(c1) ]", "_goal = [ at(c1, c0) ]", "at(c1, c0)", "takes 1 argument(s), not 2"),
        ("next(c1, c2)", "nxt(c1, c2)", "nxt", "'nxt' is not declared"),
    ],
)
def test_what_cannot_be_read_is_an_error_at_its_line_and_column(old, new, marker, words):
    text = line(2).replace(old, new)
    with pytest.raises(TomError) as raised:
        read_problem(text, "bad.maepl")
    error = raised.value
    assert (error.source, error.line, error.column) == ("bad.maepl", *place(text, marker))
    assert words in error.message and error.hint
    assert "bad.maepl" in error.render()


def test_a_belief_of_no_agent_is_refused_not_read_as_true():
    text = (DOORS % {"announce": "false"}).replace("BELIEVES(b", "BELIEVES(c")
    with pytest.raises(TomError) as raised:
        read_problem(text, "doors.maepl")
    assert (raised.value.line, raised.value.column) == place(text, "BELIEVES(c")
    assert raised.value.expected == "a, b"


def test_a_file_that_ends_too_soon_says_what_was_expected():
    text = line(2).rstrip().removesuffix("}")
    with pytest.raises(TomError) as raised:
        read_problem(text, "short.maepl")
    assert "end of file" in raised.value.message and "'}'" in (raised.value.expected or "")
    assert raised.value.line == len(text.splitlines())


def test_an_action_over_a_type_without_objects_is_an_error():
    with pytest.raises(TomError, match="no objects of that type"):
        compile_problem(read_problem(line(2).replace("side = [s]", "")))


@settings(max_examples=examples(0.5))
@given(st.integers(min_value=0, max_value=len(line(3))))
def test_any_cut_of_a_file_is_read_or_refused_never_crashed(cut):
    try:
        read_problem(line(3)[:cut])
    except TomError as error:
        assert error.line is not None and error.hint


# ---------------------------------------------------------------------- announcements

# A key is in one of some boxes; a knows which (or not), b must come to know.  b can look into a box
# (and sees whether the key is there, a seeing only that b looked), or a can say where it is.
KEYS = """
_domain Keys {
    _announce_enabled = true
    _types = [agent, box]
    _propositions = [ key(box x) looks(agent a) %(declared)s ]
    _action look (box x, agent a) {
        _cost = %(look)d  _owner = agent a  _designated_events = [yes, no]
        _event yes { _preconditions = ( AND(looks(a), key(x)) ) _effect_add = [ ] _effect_delete = [ ] }
        _event no { _preconditions = ( AND(looks(a), NOT(key(x))) ) _effect_add = [ ] _effect_delete = [ ] }
        _reachability = { a = { (yes) (no) } _rest = { (yes no) } }
    }
}
_problem Keys {
    _objects = { agent = [a, b] box = [%(boxes)s] }
    _initial_state = [ looks(b) %(hearing)s ]
    %(worlds)s
    _goal = [ OR(%(goal)s) ]
    _designated_worlds = [ w%(actual)d ]
    _reflexivity = false
    _reachability = { a = { %(a)s } b = { (%(all)s) } }
}
"""


def keys(
    boxes: int = 2, look: int = 150, knows: bool = True, hearing: str = "perceives(b, a)", actual: int = 0
) -> str:
    """The key domain: the key in box j in world j; `knows` whether a tells the worlds apart;
    `hearing` the atoms that say who hears a (true in every world; "" declares none)."""
    names = [f"x{j}" for j in range(boxes)]
    worlds = "\n    ".join(f"_world w{j} [ key(x{j}) ]" for j in range(boxes))
    every = " ".join(f"w{j}" for j in range(boxes))
    return KEYS % {
        "declared": "perceives(agent h, agent o) observes(agent h, agent o)" if hearing else "",
        "look": look,
        "boxes": ", ".join(names),
        "hearing": hearing,
        "worlds": worlds,
        "goal": ", ".join(f"BELIEVES(b, key({n}))" for n in names),
        "actual": actual,
        "a": " ".join(f"(w{j})" for j in range(boxes)) if knows else f"({every})",
        "all": every,
    }


@pytest.mark.parametrize("hearing", ["perceives(b, a)", "", "perceives(b, a) perceives(a, a)"])
def test_an_agent_who_knows_announces_it_to_whoever_hears(hearing):
    # One word from a (100) is cheaper than b's look (150), which would be worth it in any case.
    found = solve(read_problem(keys(hearing=hearing)))
    assert found.solved and found.replayed
    assert found.plan == ("announce(a,key(x0))",) and found.cost == ANNOUNCE_COST


def test_a_cheaper_look_beats_an_announcement():
    found = solve(read_problem(keys(look=50)))
    assert found.solved and found.replayed and found.cost == 50
    assert found.plan in {("look(x0,b)",), ("look(x1,b)",)}


def test_with_three_boxes_the_worst_case_looks_twice_unless_a_says_where():
    # b's looks cost 2 x 80 in the worst case (x0 empty, then x1 tells both ways): dearer than a's
    # word (100), and a look then a word dearer still; at 40 a look, two looks at worst, is cheaper.
    assert solve(read_problem(keys(boxes=3, look=80))).cost == ANNOUNCE_COST
    found = solve(read_problem(keys(boxes=3, look=40)))
    assert found.cost == 80 and found.branches and found.policy is not None
    assert found.policy.height == 2 and found.policy.step == "look(x0,b)"


@pytest.mark.parametrize(
    ("knows", "hearing"),
    [
        (False, "perceives(b, a)"),  # a does not know where the key is: nothing to announce
        (True, "perceives(a, a)"),  # b does not hear a at all
        (True, "observes(b, a)"),  # b sees a say something about the key, not what
    ],
)
def test_an_announcement_no_one_can_use_is_not_made(knows, hearing):
    found = solve(read_problem(keys(knows=knows, hearing=hearing)))
    assert found.solved and found.replayed and found.cost == 150
    assert not any(step.startswith("announce") for step in found.plan)


def test_who_hears_must_not_differ_between_worlds():
    text = keys().replace("_world w0 [ key(x0) ]", "_world w0 [ key(x0) perceives(a, b) ]")
    text = text.replace("looks(b) perceives(b, a)", "looks(b)")
    text = text.replace("_world w1 [ key(x1) ]", "_world w1 [ key(x1) perceives(b, a) ]")
    with pytest.raises(TomError) as raised:
        read_problem(text, "keys.maepl")
    error = raised.value
    assert (error.line, error.column) == place(text, "perceives(b, a) ]")
    assert "differs between worlds" in error.message and error.expected and error.hint


def test_the_reading_is_said_only_where_announcements_are_enabled():
    assert reading(read_problem(keys())) == ANNOUNCED
    assert "tomcli's own reading" in ANNOUNCED and "never a negation" in ANNOUNCED
    assert reading(read_problem(line(2))) is None


def test_only_atoms_that_may_differ_between_worlds_are_announced():
    steps = {a.step for a in compile_problem(read_problem(keys())).actions}
    said = {s for s in steps if s.startswith("announce")}
    # looks(b) and perceives(b,a) hold in every world and never change: saying them tells nothing.
    assert said == {f"announce({i},key(x{j}))" for i in "ab" for j in range(2)}


def reachable(compiled, depth: int):
    """The global states reachable in up to `depth` actions, each done from its owner's local state."""
    found, frontier = list(compiled.starts), list(compiled.starts)
    for _ in range(depth):
        after = []
        for state in frontier:
            for action in compiled.actions:
                if not action.known(state):
                    continue
                for world in state.model.successors(state.actual, action.owner):
                    for model in action.models(state.model):
                        new = update(EpistemicState(state.model, world), model, contracted=False)
                        if new is not None:
                            after.append(new)
        found += after
        frontier = after
    return found


@settings(max_examples=examples(0.3), deadline=None)
@given(
    st.integers(min_value=2, max_value=3),
    st.booleans(),
    st.sampled_from(["perceives(b, a)", "", "observes(b, a)", "perceives(a, a)"]),
    st.integers(min_value=0, max_value=2),
)
def test_no_announcement_is_made_of_what_its_owner_does_not_believe(boxes, knows, hearing, actual):
    compiled = compile_problem(read_problem(keys(boxes, 150, knows, hearing, actual % boxes)))
    compact = Compact.of(compiled)
    announcing = [(a, compact.act(a)) for a in compiled.actions if a.step.startswith("announce")]
    for state in reachable(compiled, 2):
        model = state.model
        for action, act in announcing:
            said = Lit(action.step.split(",", 1)[1][:-1])
            # The search's test of "its owner knows it can say it" is the general engine's.
            local = compact.state(state)
            worlds = local.successors[compact.agents.index(action.owner)][local.designated[0]]
            assert applicable(act, local, worlds) == action.known(state)
            if action.known(state):
                assert holds(model, state.actual, B(action.owner, said))
                for model_after in action.models(model):
                    after = update(state, model_after, contracted=False)
                    assert after is not None
                    if hearing in ("perceives(b, a)", "") and action.owner == "a":
                        assert holds(after.model, after.actual, B("b", said))


# ---------------------------------------------------------------------- the planner's own instances


@pytest.mark.skipif(not KR2021.is_dir(), reason=ABSENT)
def test_every_instance_is_read():
    paths = sorted(Path(KR2021).rglob("*.maepl"))
    assert len(paths) == 78
    for path in paths:
        assert read_file(str(path)).goals
