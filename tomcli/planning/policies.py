"""Implicitly coordinated policies that branch: AND/OR search over DEL states.

A linear plan cannot solve a task where an agent's next action depends on what it learns, or on
what only it knows (in multi-agent path finding with destination uncertainty, each agent alone
knows where it must go).  Engesser et al. (2017) and the KR 2021 planner of Bolander, Dissing &
Herrmann search for policies instead, in a graph of two kinds of node:

- an OR node is a global state (one designated world: how things are), where some agent acts;
- an action of agent i at a global state s is done from i's perspective: the state localised to
  the worlds i considers possible (its local state).  It can be done only if, in each of those
  worlds, one of its designated events applies (i knows it can act).  The AND node is the result
  of the action on that local state, and its children are the global states it splits into, one a
  designated world: every outcome i must be ready for.

A policy picks one action at each OR node it reaches, and solves the task when every branch ends
where the goal holds.  Its cost is its worst case (the most a branch costs, the KR 2021 planner's
measure): an OR node costs the cheapest action plus what its AND node costs, an AND node the most
its children cost.

Nodes are merged up to bisimulation (`tomcli.logic.bisimulation.refined`'s fingerprints), so the
graph has cycles; a node is solved only by goal states below it (a least fixpoint: a cycle never
solves itself), an action whose outcome includes the very state it is done in is never part of a
policy, and a node all of whose actions lead to dead ends is dead.  Nodes are expanded in the
order of a lower bound on the policies through them (the cost from the root, the action, and an
admissible estimate of its dearest outcome: `Bound`), and the search goes on after the root is
solved until no node left could be part of a cheaper policy, so the policy found is a cheapest
one.  What an action does depends only on its owner's local state: its outcomes are found once for
each local state, up to bisimulation, however many global states share it.

The search runs on a compact copy of the general engine's models (labels as bit masks, preconditions
compiled once) for speed; the policy found is then executed on the general engine itself
(`replays`): from every state it reaches, by the agent it names, from that agent's local state, on
every branch, each agent identifying its action from its own local state alone.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass, field
from functools import partial
from itertools import count
from typing import Any

from tomcli.logic.bisimulation import Colours, fingerprinted, refined, state_fingerprint
from tomcli.logic.engines.general.event_models import product as update
from tomcli.logic.models import EpistemicModel, EpistemicState, World
from tomcli.planning.maepl import Compiled, Grounded, Problem, compile_problem
from tomcli.planning.mastar import All, Any_, B, C, Formula, Lit, Neg, atom, holds
from tomcli.planning.valuations import Distances, objective, rule

POLICY_STATES = 200_000  # the most OR nodes a search keeps before it gives up
START = "(start)"  # the step before a policy from each of several designated worlds

# ---------------------------------------------------------------------- compact states


@dataclass(frozen=True, slots=True)
class State:
    """A Kripke model with designated worlds: labels as bit masks, and per agent (in the order of
    `Compact.agents`) each world's successors."""

    labels: tuple[int, ...]
    successors: tuple[tuple[tuple[int, ...], ...], ...]
    designated: tuple[int, ...]
    # A contracted global state's refinement (`refined`): its rounds and classes, and each world's
    # colour; with them, a set of its worlds has a key that bisimilar sets in other states share.
    shape: Hashable = None
    colour: tuple[int, ...] = ()


Test = Callable[[State, int], bool]


@dataclass(frozen=True, slots=True)
class _Event:
    test: Test
    adds: int
    deletes: int


@dataclass(frozen=True, slots=True)
class Act:
    """A grounded action on compact states: its owner's index, its events, and per agent and event
    the events that agent cannot tell from it."""

    action: Grounded
    owner: int
    events: tuple[_Event, ...]
    designated: tuple[int, ...]
    seen: tuple[tuple[tuple[int, ...], ...], ...]
    needed: tuple[int, ...]  # per designated event, the atoms its precondition needs (a quick filter)


@dataclass
class Compact:
    """The problem on compact states: fluents as bits, agents as indices, formulas as tests."""

    compiled: Compiled
    agents: tuple[str, ...]
    bits: dict[str, int]
    acts: tuple[Act, ...] = ()
    goal: Test = field(default=lambda state, world: True)
    symmetric: bool = False  # every relation symmetric, initially and so after every action
    # Per agent that acts: its actions' numbers filed under an atom each needs (`candidates`).
    filed: dict[int, tuple[dict[int, list[int]], list[int], int]] = field(default_factory=dict)

    @classmethod
    def of(cls, compiled: Compiled) -> Compact:
        model = compiled.starts[0].model
        agents = tuple(sorted(model.agents))
        compact = cls(compiled, agents, {})
        compact.goal = compact.test(compiled.goal)
        compact.acts = tuple(compact.act(a) for a in compiled.actions if a.owner in agents)
        compact.filed = _filed(compact.acts)
        events = all(
            e in seen[f]
            for act in compact.acts
            for seen in act.seen
            for e in range(len(seen))
            for f in seen[e]
        )
        compact.symmetric = events and _symmetric(compact.state(compiled.starts[0]))
        return compact

    def candidates(self, owner: int, label: int) -> list[int]:
        """The numbers of the owner's actions that might apply in a world of this label (the
        others need an atom it lacks), in their order."""
        filed, everywhere, keys = self.filed[owner]
        found = list(everywhere)
        keys &= label
        while keys:
            low = keys & -keys
            keys ^= low
            found += filed[low]
        return sorted(found)

    def bit(self, fluent: str) -> int:
        return 1 << self.bits.setdefault(fluent, len(self.bits))

    def mask(self, atoms: frozenset) -> int:
        found = 0
        for item in atoms:
            found |= self.bit(item.predicate)
        return found

    def test(self, formula: Formula) -> Test:
        """The formula as a function of a state and a world (conjunctions of literals as masks)."""
        match formula:
            case Lit(fluent, True):
                bit = self.bit(fluent)
                return lambda s, w: bool(s.labels[w] & bit)
            case Lit(fluent, False):
                bit = self.bit(fluent)
                return lambda s, w: not s.labels[w] & bit
            case Neg(operand):
                inner = self.test(operand)
                return lambda s, w: not inner(s, w)
            case All(operands):
                positive = negative = 0
                rest = []
                for part in operands:
                    if isinstance(part, Lit):
                        if part.positive:
                            positive |= self.bit(part.fluent)
                        else:
                            negative |= self.bit(part.fluent)
                    else:
                        rest.append(self.test(part))
                if not rest:
                    return lambda s, w: s.labels[w] & positive == positive and not s.labels[w] & negative
                return lambda s, w: (
                    s.labels[w] & positive == positive
                    and not s.labels[w] & negative
                    and all(t(s, w) for t in rest)
                )
            case Any_(operands):
                tests = [self.test(part) for part in operands]
                return lambda s, w: any(t(s, w) for t in tests)
            case B(agent, operand):
                inner, index = self.test(operand), self.agents.index(agent)
                return lambda s, w: all(inner(s, v) for v in s.successors[index][w])
            case C(group, operand):
                inner, indices = self.test(operand), tuple(self.agents.index(a) for a in group)
                return lambda s, w: all(inner(s, v) for v in _reached(s, (w,), indices))
        raise TypeError(f"not a formula: {formula!r}")

    def act(self, action: Grounded) -> Act:
        events = tuple(
            _Event(self.test(e.precondition), self.mask(e.adds), self.mask(e.deletes)) for e in action.events
        )
        table = dict(action.cannot_tell)
        seen = tuple(tuple(table.get((agent, e), (e,)) for e in range(len(events))) for agent in self.agents)
        needed = tuple(_needed(self, action.events[d].precondition) for d in action.designated)
        return Act(action, self.agents.index(action.owner), events, action.designated, seen, needed)

    def state(self, start: EpistemicState) -> State:
        """The general engine's state, compact (its actual world designated)."""
        model = start.model
        worlds = sorted(model.worlds)
        number = {w: i for i, w in enumerate(worlds)}
        return State(
            tuple(self.mask(model.labels[w]) for w in worlds),
            tuple(
                tuple(tuple(sorted(number[v] for v in model.successors(w, agent))) for w in worlds)
                for agent in self.agents
            ),
            (number[start.actual],),
        )

    def general(self, state: State) -> EpistemicState:
        """A compact global state on the general engine again (bits back to atoms)."""
        names = sorted(self.bits, key=self.bits.__getitem__)
        worlds = tuple(range(len(state.labels)))
        labels = {
            w: frozenset(atom(n) for b, n in enumerate(names) if state.labels[w] >> b & 1) for w in worlds
        }
        index = {
            (agent, w): list(state.successors[a][w]) for a, agent in enumerate(self.agents) for w in worlds
        }
        return EpistemicState(EpistemicModel.indexed(worlds, self.agents, labels, index), state.designated[0])


def _filed(acts: Sequence[Act]) -> dict[int, tuple[dict[int, list[int]], list[int], int]]:
    """Per owner, its actions by an atom that every designated event of theirs needs (the one
    fewest actions need), those that need none apart, and the mask of the atoms filed under."""
    need: dict[int, int] = {}
    for act in acts:
        for b in _bits(_common(act.needed)):
            need[b] = need.get(b, 0) + 1
    found: dict[int, tuple[dict[int, list[int]], list[int], int]] = {}
    for number, act in enumerate(acts):
        filed, everywhere, keys = found.setdefault(act.owner, ({}, [], 0))
        atoms = _bits(_common(act.needed))
        if atoms:
            key = 1 << min(atoms, key=need.__getitem__)
            filed.setdefault(key, []).append(number)
            found[act.owner] = (filed, everywhere, keys | key)
        else:
            everywhere.append(number)
    return found


def _common(masks: Sequence[int]) -> int:
    """The bits every mask has (none of none)."""
    common = -1 if masks else 0
    for mask in masks:
        common &= mask
    return common


def _reached(state: State, starts: Sequence[int], agents: Sequence[int]) -> list[int]:
    """The worlds reachable in one or more steps of the agents' relations."""
    seen: dict[int, None] = {}
    frontier = list(starts)
    while frontier:
        w = frontier.pop()
        for a in agents:
            for v in state.successors[a][w]:
                if v not in seen:
                    seen[v] = None
                    frontier.append(v)
    return list(seen)


def applicable(act: Act, state: State, worlds: Sequence[int]) -> bool:
    """Does the owner know it can act: in each world it considers, some designated event applies?"""
    events = act.events
    return bool(worlds) and all(any(events[d].test(state, w) for d in act.designated) for w in worlds)


def outcome(act: Act, state: State, designated: Sequence[int]) -> State:
    """The product update of the state, `designated` its designated worlds, with the action."""
    number: dict[tuple[int, int], int] = {}
    labels: list[int] = []
    pairs: list[tuple[int, int]] = []
    for w, label in enumerate(state.labels):
        for e, event in enumerate(act.events):
            if event.test(state, w):
                number[w, e] = len(labels)
                labels.append((label & ~event.deletes) | event.adds)
                pairs.append((w, e))
    successors = tuple(
        tuple(tuple(number[v, f] for v in relation[w] for f in seen[e] if (v, f) in number) for w, e in pairs)
        for relation, seen in zip(state.successors, act.seen, strict=True)
    )
    chosen = tuple(number[w, d] for w in designated for d in act.designated if (w, d) in number)
    return State(tuple(labels), successors, chosen)


def globals_of(state: State, colours: Colours, symmetric: bool) -> list[tuple[Hashable, Callable[[], State]]]:
    """The global states a state splits into (one a designated world), bisimilar ones once: each
    as its key (bisimilar states share one) and a function that makes its contraction (only a
    state not seen before needs it).  Where every relation is `symmetric`, the worlds reachable
    from a designated world are those reachable from any world it reaches: one refinement serves
    all the designated worlds among them."""
    found: dict[Hashable, Callable[[], State]] = {}
    agents = range(len(state.successors))
    settled: tuple[Any, dict[int, int]] | None = None
    for x in state.designated:
        if settled is not None and symmetric and x in settled[1]:
            first, colour = settled
            key: Hashable = (first[0], colour[x], first[2])  # the same refinement, pointed elsewhere
        else:
            key, colour = refined(
                x,
                state.labels.__getitem__,
                lambda w: tuple(state.successors[a][w] for a in agents),
                colours,
                graded=False,
            )
            settled = (key, colour)
        if key not in found:
            # `refined`'s (rounds, actual, classes): the rounds and classes interned, one number.
            shape = colours.setdefault(("shape", key[0], key[2]), len(colours))  # type: ignore[index]
            found[key] = partial(_contracted, state, x, colour, shape)
    return list(found.items())


def _symmetric(state: State) -> bool:
    """Is every relation symmetric (then a world reaches every world that reaches it, and the
    worlds reachable from one are those reachable from any of them)?"""
    return all(
        w in relation[v] for relation in state.successors for w, out in enumerate(relation) for v in out
    )


def _contracted(state: State, actual: int, colour: dict[int, int], shape: Hashable) -> State:
    """One world a class of `colour` (the worlds reachable from `actual`), the actual one first."""
    number = {colour[actual]: 0}
    for w in sorted(colour):
        number.setdefault(colour[w], len(number))
    first: dict[int, int] = {}
    for w in sorted(colour):
        first.setdefault(number[colour[w]], w)
    order = [first[n] for n in range(len(number))]
    return State(
        tuple(state.labels[w] for w in order),
        tuple(
            tuple(tuple(sorted({number[colour[v]] for v in relation[w]})) for w in order)
            for relation in state.successors
        ),
        (0,),
        shape,
        tuple(colour[w] for w in order),
    )


# ---------------------------------------------------------------------- the AND/OR graph


@dataclass(eq=False)
class _Or:
    key: Hashable
    state: State
    cost: int  # the cheapest way from the root
    goal: bool
    parents: list[_And] = field(default_factory=list)
    children: list[_And] = field(default_factory=list)
    expanded: bool = False
    solved: bool = False
    dead: bool = False
    estimate: int = 0  # a lower bound on what the policy from here costs
    least: float = float("inf")  # a lower bound on what a policy through here costs


@dataclass(eq=False)
class _And:
    act: Act
    parent: _Or
    children: tuple[_Or, ...]
    unsolved: int
    solved: bool = False
    dead: bool = False


@dataclass(frozen=True, eq=False)
class Branch:
    """A policy from one global state: nothing more to do (the goal holds), or an action by its
    owner and what follows each outcome the owner must be ready for.  Branches are made once each
    (`_branch` interns them), so two that are the same policy are the same object."""

    step: str | None
    by: str | None = None
    then: tuple[Branch, ...] = ()
    height: int = 0  # the most actions any branch takes

    @property
    def different(self) -> list[Branch]:
        """What may follow the step, each different policy once."""
        return list(dict.fromkeys(self.then))

    @property
    def linear(self) -> tuple[str, ...] | None:
        """The steps, if the policy never branches (every outcome followed by the same steps)."""
        steps: list[str] = []
        node = self
        while node.step is not None:
            steps.append(node.step)
            rest = node.different
            if len(rest) > 1:
                return None
            node = rest[0]
        return tuple(steps)

    def tree(self) -> list:
        """The `--json` record's plan: steps in order, and where the policy branches a last step
        `{"do": step, "by": agent, "branches": [plan, …]}`; a branching policy met again is
        `{"same_as": n}`, n the `"id"` it was given where it was first written out."""
        named: dict[int, int] = {}

        def written(branch: Branch) -> list:
            steps: list = []
            node = branch
            while node.step is not None:
                rest = node.different
                if len(rest) == 1:
                    steps.append(node.step)
                    node = rest[0]
                    continue
                if id(node) in named:
                    steps.append({"same_as": named[id(node)]})
                else:
                    named[id(node)] = len(named) + 1
                    parts = [written(b) for b in rest]
                    steps.append({"id": named[id(node)], "do": node.step, "by": node.by, "branches": parts})
                return steps
            return steps

        return written(self)

    def lines(self) -> list[str]:
        """The policy as an indented tree, a step a line, each outcome under `if outcome n:` where it
        splits; a branching policy met again as `(as at [n])`."""
        named: dict[int, int] = {}
        out: list[str] = []

        def write(branch: Branch, indent: str) -> None:
            node = branch
            while node.step is not None:
                rest = node.different
                if len(rest) == 1:
                    out.append(f"{indent}{node.step}")
                    node = rest[0]
                    continue
                if id(node) in named:
                    out.append(f"{indent}(as at [{named[id(node)]}])")
                    return
                named[id(node)] = len(named) + 1
                out.append(f"{indent}[{named[id(node)]}] {node.step}")
                for number, part in enumerate(rest, 1):
                    out.append(f"{indent}  if outcome {number} ({part.by or 'done'} next):")
                    write(part, indent + "    ")
                return
            if node is branch:
                out.append(f"{indent}(done)")

        write(self, "")
        return out


@dataclass(frozen=True)
class Policy:
    """What the AND/OR search found for one problem (the `--json` record's shape)."""

    source: str
    solved: bool
    policy: Branch | None
    seconds: float
    explored: int
    replayed: bool
    limit: str | None = None
    cost: int | None = None  # the worst case over the branches
    cpu_seconds: float = 0.0  # the processor time taken (on a shared machine, `seconds` is more)

    @property
    def plan(self) -> tuple[str, ...]:
        """The steps where the policy is linear; empty where it branches (see `policy`)."""
        return () if self.policy is None else self.policy.linear or ()

    @property
    def branches(self) -> bool:
        return self.policy is not None and self.policy.linear is None

    def to_json(self) -> dict:
        return {
            "file": self.source,
            "solved": self.solved,
            "length": 0 if self.policy is None else self.policy.height,
            "cost": self.cost,
            "plan": [] if self.policy is None else self.policy.tree(),
            "branches": self.branches,
            "seconds": round(self.seconds, 3),
            "cpu_seconds": round(self.cpu_seconds, 3),
            "explored": self.explored,
            "replayed": self.replayed,
            **({} if self.solved else {"reason": self.limit}),
        }


NO_POLICY = "no policy works from every perspective: every action leads to a dead end or a cycle"


def solve(problem: Problem, max_states: int = POLICY_STATES) -> Policy:
    """The cheapest implicitly coordinated policy for a `.maepl` problem, replayed; or why none."""
    return search(compile_problem(problem), max_states)


def search(compiled: Compiled, max_states: int = POLICY_STATES) -> Policy:
    """The cheapest implicitly coordinated policy from the initial state (see the module's text),
    replayed on the general engine before it is given."""
    began, processor = time.perf_counter(), time.process_time()
    compact = Compact.of(compiled)
    colours: Colours = {}
    roots = [compact.state(s) for s in compiled.starts[: len(compiled.problem.designated)]]
    # The problem's designated worlds: one root, an AND over them if there are several.
    start = State(roots[0].labels, roots[0].successors, tuple(r.designated[0] for r in roots))
    nodes: dict[Hashable, _Or] = {}
    queue: list[tuple[float, int, _Or]] = []  # (a lower bound on a policy through it, tie, node)
    tie = count()
    lower = Bound(compact)
    cheapest = min((a.action.cost for a in compact.acts), default=0)

    def offer(node: _Or, bound: float) -> None:
        if bound < node.least:
            node.least = bound
            if not (node.expanded or node.goal or node.dead):
                heapq.heappush(queue, (bound, next(tie), node))

    def reach(key: Hashable, make: Callable[[], State], cost: int) -> _Or:
        node = nodes.get(key)
        if node is None:
            state = make()
            goal = all(compact.goal(state, w) for w in state.designated)
            estimate = 0 if goal else lower.estimate(state)
            node = nodes[key] = _Or(key, state, cost, goal, solved=goal, dead=estimate is None)
            node.estimate = 0 if goal or estimate is None else max(estimate, cheapest)
        elif cost < node.cost:
            _cheaper(node, cost, offer)
        return node

    tops = [reach(key, make, 0) for key, make in globals_of(start, colours, compact.symmetric)]
    done: Done = {}
    for top in tops:
        offer(top, top.estimate)
    explored, limit, checked = 0, NO_POLICY, -1.0
    while queue:
        least, _, node = heapq.heappop(queue)
        if node.expanded or node.dead or least != node.least:
            continue
        if least > checked and all(top.solved for top in tops):
            checked, bound = least, _worst(tops, nodes)
            if bound is not None and least >= bound:
                break  # no node left could be part of a cheaper policy
        if len(nodes) >= max_states:
            limit = f"the search stopped at {max_states:,} states"
            break
        explored += 1
        _expand(compact, node, colours, reach, offer, done)
    if not all(top.solved for top in tops):
        seconds, cpu = time.perf_counter() - began, time.process_time() - processor
        return Policy(compiled.problem.source, False, None, seconds, explored, False, limit, cpu_seconds=cpu)
    values = _values(nodes)
    chosen = _choices(tops, values)
    policy = _branch(tops, chosen, compact)
    table, general = _table(compact, chosen)
    worst = max(values[id(top)] for top in tops)
    replayed = replays(compiled, table, general)
    seconds, cpu = time.perf_counter() - began, time.process_time() - processor
    return Policy(compiled.problem.source, True, policy, seconds, explored, replayed, None, worst, cpu)


def _cheaper(node: _Or, cost: int, offer: Callable[[_Or, float], None]) -> None:
    """A cheaper way to the node: it and what it leads to cost less from the root now, and so may
    the policies through them."""
    stack = [(node, cost)]
    while stack:
        current, cost = stack.pop()
        if cost >= current.cost:
            continue
        current.cost = cost
        for edge in current.children:
            _offered(edge, offer)
            stack += [(child, cost + edge.act.action.cost) for child in edge.children]


def _offered(edge: _And, offer: Callable[[_Or, float], None]) -> None:
    """A policy that takes the action costs at least what it costs to get here, the action, and
    the estimate of its dearest outcome (it must be ready for each): a bound for every outcome."""
    bound = edge.parent.cost + edge.act.action.cost + max(child.estimate for child in edge.children)
    for child in edge.children:
        offer(child, bound)


class _Relaxed:
    """A lower bound on what a global state's policy costs: every branch of a policy includes the
    one on which its designated world's outcomes happen, so the policy costs at least a classical
    plan from that world's atoms alone, and at least as much as such a plan ignoring every atom an
    action deletes, every negative literal and every belief.  Its cost is split among the agents,
    each paying for its own actions only: the sum over agents of h^max when only that agent's
    actions cost anything is admissible (a cost partitioning: each action is paid for once), and
    where each agent must go its own way (as in path finding) it adds up their ways where one
    h^max counts only the longest.  None: no relaxed plan, a dead end.  Only sound where every
    agent considers the actual world possible, and the owner of an action its actual event (else
    the designated world's outcomes need not be a branch): elsewhere the estimate is 0."""

    def __init__(self, compact: Compact) -> None:
        touched = 0  # atoms some action adds or deletes: the others are the same in every state
        for act in compact.acts:
            for event in act.events:
                touched |= event.adds | event.deletes
        # Facts are the touched atoms, then one that always holds and one the goal's rule adds.
        self.facts = _bits(touched)
        index = {b: i for i, b in enumerate(self.facts)}
        self.always, self.reached = len(self.facts), len(self.facts) + 1
        rules = [
            (
                _needed(compact, act.action.events[d].precondition),
                act.events[d].adds,
                act.owner,
                act.action.cost,
            )
            for act in compact.acts
            for d in act.designated
        ]
        rules.append((_needed(compact, compact.compiled.goal), 0, -1, 0))
        self.fixed = [needed & ~touched for needed, _, _, _ in rules]
        self.pre = [
            tuple(index[b] for b in _bits(needed & touched)) or (self.always,) for needed, *_ in rules
        ]
        self.adds = [tuple(index[b] for b in _bits(adds)) for _, adds, _, _ in rules]
        self.adds[-1] = (self.reached,)
        self.using: list[list[int]] = [[] for _ in range(self.reached + 1)]
        for r, pre in enumerate(self.pre):
            for f in pre:
                self.using[f].append(r)
        owners = sorted({owner for _, _, owner, cost in rules if cost})
        self.costs = [[cost if owner == i else 0 for _, _, owner, cost in rules] for i in owners]
        self.sound = _reflexive(compact)
        self.known: dict[int, int | None] = {}

    def valuation(self, label: int) -> int | None:
        """The bound for a designated world of this label (whatever the rest of the state)."""
        if label not in self.known:
            self.known[label] = self._partitioned(label)
        return self.known[label]

    def _partitioned(self, label: int) -> int | None:
        """The sum over the agents of h^max with only that agent's actions costing."""
        waiting = [
            len(pre) + (label & fixed != fixed) for pre, fixed in zip(self.pre, self.fixed, strict=True)
        ]
        start = [i for i, b in enumerate(self.facts) if label >> b & 1] + [self.always]
        total = 0
        for costs in self.costs or [[0] * len(waiting)]:
            height = self._h_max(list(waiting), costs, start)
            if height is None:
                return None
            total += height
        return total

    def _h_max(self, waiting: list[int], costs: list[int], start: list[int]) -> int | None:
        """h^max of the goal (None: unreachable), in Dijkstra's order with a bucket a value (most
        rules cost nothing here, and their facts join the bucket being emptied): a rule applies
        once the last of its preconditions is reached, at that one's cost plus its own."""
        unreached = sum(costs) + 1
        height = [unreached] * (self.reached + 1)
        done = bytearray(self.reached + 1)
        for f in start:
            height[f] = 0
        level, current, later = 0, list(start), dict[int, list[int]]()
        using, adds, goal = self.using, self.adds, self.reached
        while True:
            while current:
                f = current.pop()
                if done[f]:
                    continue
                if f == goal:
                    return level
                done[f] = 1
                for r in using[f]:
                    waiting[r] -= 1
                    if not waiting[r]:
                        value = level + costs[r]
                        for e in adds[r]:
                            if value < height[e]:
                                height[e] = value
                                if value == level:
                                    current.append(e)
                                else:
                                    later.setdefault(value, []).append(e)
            if not later:
                return None
            level = min(later)
            current = later.pop(level)


class Bound:
    """The lower bound the search orders its nodes by: the cheapest classical plan from the
    designated world's valuation (`tomcli.planning.valuations`: admissible for the reason given
    there, and it sees one agent standing in another's way, which `_Relaxed` cannot; `_Relaxed`
    is its A*'s heuristic), and one step further, what the first action costs its owner i at
    least: a policy from a state that is not a goal starts with an action that i can take in every
    world it considers possible, and must go on from each of their outcomes, so it costs at least
    the dearest classical plan from a world i considers possible, for the i for whom that is least.
    Where relations are not reflexive, 0 (as `_Relaxed` says why)."""

    def __init__(self, compact: Compact) -> None:
        self.relaxed = _Relaxed(compact)
        truthful = self.relaxed.sound
        rules = [
            rule(
                act.action.events[d].precondition,
                event.adds,
                event.deletes,
                act.action.cost,
                compact.bit,
                truthful,
            )
            for act in compact.acts
            for d in act.designated
            for event in (act.events[d],)
        ]
        goal = objective(compact.compiled.goal, compact.bit, truthful)
        self.cost = Distances(rules, goal, self.relaxed.valuation)
        self.actors = sorted({act.owner for act in compact.acts})

    def estimate(self, state: State) -> int | None:
        if not self.relaxed.sound:
            return 0
        cost, labels, actual = self.cost, state.labels, state.designated[0]
        here = cost(labels[actual])
        if here is None:
            return None
        unreachable = float("inf")
        first = min(
            (
                max(
                    (unreachable if (c := cost(labels[v])) is None else c)
                    for v in state.successors[i][actual]
                )
                for i in self.actors
            ),
            default=here,
        )
        return None if first == unreachable else max(here, int(first))


def _bits(mask: int) -> list[int]:
    """The positions of a mask's set bits, lowest first (masks of compiled rules: once each)."""
    return [b for b in range(mask.bit_length()) if mask >> b & 1]


def _needed(compact: Compact, formula: Formula) -> int:
    """The atoms a formula needs true, as a mask: its positive literals, in conjunctions only."""
    match formula:
        case Lit(fluent, True):
            return compact.bit(fluent)
        case All(operands):
            found = 0
            for part in operands:
                found |= _needed(compact, part)
            return found
    return 0


def _reflexive(compact: Compact) -> bool:
    """Does every agent consider the actual world possible, and every event possible when it
    happens, initially and so after every action?"""
    state = compact.state(compact.compiled.starts[0])
    worlds = all(w in relation[w] for relation in state.successors for w in range(len(relation)))
    events = all(e in seen[e] for act in compact.acts for seen in act.seen for e in range(len(seen)))
    return worlds and events


Done = dict[tuple[Hashable, int], tuple["_Or", ...] | None]  # (local state, action) -> outcomes


def _expand(
    compact: Compact,
    node: _Or,
    colours: Colours,
    reach: Callable[[Hashable, Callable[[], State], int], _Or],
    offer: Callable[[_Or, float], None],
    done: Done,
) -> None:
    """Every action some agent knows it can do here, and the global states it may lead to.  What an
    action does depends only on its owner's local state, so where another node gave its owner the
    same local state (up to bisimulation), the outcomes found there are taken again.  Only the
    actions filed under an atom of the owner's first possible world are tried: the others cannot
    apply there."""
    node.expanded = True
    state = node.state
    for owner in compact.filed:
        worlds = tuple(sorted({v for d in state.designated for v in state.successors[owner][d]}))
        if worlds:
            local: Hashable = (
                (state.shape, frozenset(state.colour[w] for w in worlds)) if state.colour else None
            )
            for number in compact.candidates(owner, state.labels[worlds[0]]):
                _try(compact, node, number, worlds, local, colours, reach, offer, done)
    if not node.children:
        _kill(node)


def _try(
    compact: Compact,
    node: _Or,
    number: int,
    worlds: tuple[int, ...],
    local: Hashable,
    colours: Colours,
    reach: Callable[[Hashable, Callable[[], State], int], _Or],
    offer: Callable[[_Or, float], None],
    done: Done,
) -> None:
    """The action numbered so, by its owner who considers `worlds` possible (its local state's
    key `local`), if it knows it can act: an AND node below the node, unless an outcome is dead."""
    act, state = compact.acts[number], node.state
    price = node.cost + act.action.cost
    if local is not None and (local, number) in done:
        children = done[local, number]
        if children is None:
            return
        for child in children:
            if price < child.cost:
                _cheaper(child, price, offer)
    else:
        label = state.labels[worlds[0]]
        if not any(label & m == m for m in act.needed) or not applicable(act, state, worlds):
            if local is not None:
                done[local, number] = None
            return
        after = outcome(act, state, worlds)
        children = tuple(
            reach(key, make, price) for key, make in globals_of(after, colours, compact.symmetric)
        )
        if local is not None:
            done[local, number] = children
    if any(child is node or child.dead for child in children):
        return  # a cycle on itself, or an outcome that cannot reach the goal
    unsolved = sum(not child.solved for child in children)
    edge = _And(act, node, children, unsolved, solved=unsolved == 0)
    node.children.append(edge)
    for child in children:
        child.parents.append(edge)
    _offered(edge, offer)
    if edge.solved:
        _solve(node)


def _solve(node: _Or) -> None:
    """The node is solved; so is every AND node whose children all are now, and its parent."""
    if node.solved:
        return
    node.solved = True
    stack = [node]
    while stack:
        for edge in stack.pop().parents:
            edge.unsolved -= 1
            if edge.unsolved == 0:
                edge.solved = True
                if not edge.parent.solved:
                    edge.parent.solved = True
                    stack.append(edge.parent)


def _kill(node: _Or) -> None:
    """The node is a dead end; so is every AND node below which it is, and every OR node whose
    actions are all dead now."""
    stack = [node]
    while stack:
        current = stack.pop()
        if current.dead:
            continue
        current.dead = True
        for edge in current.parents:
            edge.dead = True
            parent = edge.parent
            if parent.expanded and not parent.dead and all(e.dead for e in parent.children):
                stack.append(parent)


def _values(nodes: dict[Hashable, _Or]) -> dict[int, int]:
    """Each solved node's worst-case cost (goal states 0; an OR node its cheapest action's cost and
    AND node, an AND node its dearest child), cheapest first from the goal states up."""
    value: dict[int, int] = {}
    queue: list[tuple[int, int, _Or]] = []
    tie = count()
    for node in nodes.values():
        if node.goal:
            heapq.heappush(queue, (0, next(tie), node))
    waiting: dict[int, int] = {}
    worst: dict[int, int] = {}
    while queue:
        cost, _, node = heapq.heappop(queue)
        if id(node) in value:
            continue
        value[id(node)] = cost
        for edge in node.parents:
            if not edge.solved or edge.parent.goal:
                continue
            key = id(edge)
            left = waiting.setdefault(key, len(set(map(id, edge.children))))
            waiting[key] = left - 1
            worst[key] = max(worst.get(key, 0), cost)
            if left - 1 == 0 and id(edge.parent) not in value:
                heapq.heappush(queue, (worst[key] + edge.act.action.cost, next(tie), edge.parent))
    for node in nodes.values():
        for edge in node.children:
            if waiting.get(id(edge)) == 0:
                value[id(edge)] = worst[id(edge)]
    return value


def _worst(tops: list[_Or], nodes: dict[Hashable, _Or]) -> int | None:
    values = _values(nodes)
    found = [values.get(id(top)) for top in tops]
    return None if None in found else max(v for v in found if v is not None)


def _choices(tops: list[_Or], values: dict[int, int]) -> dict[int, _And]:
    """At each OR node the policy reaches, the action of least worst-case cost."""
    chosen: dict[int, _And] = {}
    frontier = list(tops)
    while frontier:
        node = frontier.pop()
        if node.goal or id(node) in chosen:
            continue
        best = min(
            (e for e in node.children if id(e) in values),
            key=lambda e: values[id(e)] + e.act.action.cost,
        )
        chosen[id(node)] = best
        frontier += best.children
    return chosen


def _branch(tops: list[_Or], chosen: dict[int, _And], compact: Compact) -> Branch:
    """The chosen actions as a tree, each different subtree made once (a policy that is the same
    after every outcome of a step is then seen to be linear there)."""
    made: dict[int, Branch] = {}
    interned: dict[tuple, Branch] = {}

    def intern(step: str | None, by: str | None, then: tuple[Branch, ...]) -> Branch:
        key = (step, by, tuple(map(id, then)))
        if key not in interned:
            height = max((b.height for b in then), default=0) + (step not in (None, START))
            interned[key] = Branch(step, by, then, height)
        return interned[key]

    def of(node: _Or) -> Branch:
        if id(node) not in made:
            edge = chosen.get(id(node))
            if edge is None:
                made[id(node)] = intern(None, None, ())
            else:
                then = tuple(of(child) for child in edge.children)
                made[id(node)] = intern(edge.act.action.step, compact.agents[edge.act.owner], then)
        return made[id(node)]

    if len(tops) == 1:
        return of(tops[0])
    return intern(START, None, tuple(of(top) for top in tops))


def _table(compact: Compact, chosen: dict[int, _And]) -> tuple[dict[Hashable, str], Colours]:
    """The policy as the general engine sees it: each global state's fingerprint and its action,
    and the colours the fingerprints are made of (a replay makes its own of the same)."""
    colours: Colours = {}
    table = {
        state_fingerprint(compact.general(edge.parent.state), colours): edge.act.action.step
        for edge in chosen.values()
    }
    return table, colours


# ---------------------------------------------------------------------- replay


def replays(compiled: Compiled, table: dict[Hashable, str], colours: Colours) -> bool:
    """Executed on the general engine from the initial state: at every state the policy reaches,
    does its owner know it can act, does every agent identify its action from its own local state
    alone (two states it cannot tell apart, one action), does it never come back to a state it
    left, and does every branch end where the goal holds?"""
    actions = {a.step: a for a in compiled.actions}
    identified: dict[tuple[str, Hashable], str] = {}
    done: set[Hashable] = set()

    def run(state: EpistemicState, path: frozenset) -> bool:
        key = state_fingerprint(state, colours)
        if key in path:
            return False  # a cycle: the policy would go round it for ever
        if key in done:
            return True
        step = table.get(key)
        if step is None:
            return holds(state.model, state.actual, compiled.goal)
        action = actions[step]
        perspective = tuple(state.model.successors(state.actual, action.owner))
        local = frozenset(state_fingerprint(EpistemicState(state.model, v), colours) for v in perspective)
        if identified.setdefault((action.owner, local), step) != step:
            return False
        outcomes = _outcomes(action, state, perspective)
        if outcomes is None or not all(run(fingerprinted(s, colours)[1], path | {key}) for s in outcomes):
            return False
        done.add(key)
        return True

    starts = compiled.starts[: len(compiled.problem.designated)]
    return all(run(fingerprinted(s, colours)[1], frozenset()) for s in starts)


def _outcomes(action: Grounded, state: EpistemicState, perspective: Sequence[World]) -> list | None:
    """Every global state the action may lead to from the owner's local state, on the general
    engine; None unless some designated event applies in each world the owner considers."""
    if not perspective:
        return None
    found = []
    models = action.models(state.model)
    for world in perspective:
        here = [after for m in models if (after := update(EpistemicState(state.model, world), m, False))]
        if not here:
            return None
        found += here
    return found
