"""A small, literal implementation of Definitions 2–4 and the product update of Definition 3.

Written independently of tomcli.logic (only the formula classes are shared) to check the
engines against: worlds are numbers, atoms are tuples (`("In", "marble", "box")`,
`("sees", "A", "B")`), relations are sets of pairs, and `update` builds W × {c1, c2}
exactly as Definition 3 says, then drops the worlds the actual one cannot reach.
It is deliberately slow and plain; benchmarks/scale.py races it against ViewEngine.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import product

from tomcli.logic.formulas import And, Atom, Believes, Formula, Iff, Implies, Not, Or, Sees, Var

Fact = tuple[str, ...]
Change = tuple[bool, Fact]  # (True, p) is +p, (False, p) is -p


def sees(i: str, j: str) -> Fact:
    return ("sees", i, j)


@dataclass
class State:
    """An epistemic state `((W, R, L), w0)` of Definition 2."""

    agents: tuple[str, ...]
    worlds: list[int]
    relation: dict[str, set[tuple[int, int]]]
    label: dict[int, frozenset[Fact]]
    actual: int

    @classmethod
    def single(cls, agents: tuple[str, ...], facts: frozenset[Fact]) -> State:
        return cls(agents, [0], {a: {(0, 0)} for a in agents}, {0: facts}, 0)

    def true_at(self, world: int, fact: Fact) -> bool:
        """Atoms at a world; `i ◁ i` is universally true."""
        if fact[0] == "sees" and fact[1] == fact[2]:
            return True
        return fact in self.label[world]

    def observers(self, actor: str, changes: frozenset[Change]) -> frozenset[str]:
        """`{k | s ⊨ k ◁ i} ∪ obs(X)`."""
        watching = {k for k in self.agents if self.true_at(self.actual, sees(k, actor))}
        affected = {fact[1] for _, fact in changes if fact[0] == "sees"}
        return frozenset(watching | affected)

    def update(
        self, actor: str, changes: frozenset[Change], observers: frozenset[str] | None = None
    ) -> State:
        """`s ⊗ i:X` of Definition 3, unreachable worlds omitted; `observers` given: that set instead.

        The worlds of W × {c1, c2} are explored from the actual one, (w0, c2), along R'
        as Definition 3 defines it; only those reached are labelled and kept.
        """
        watching = self.observers(actor, changes) if observers is None else observers
        added = {fact for positive, fact in changes if positive}
        removed = {fact for positive, fact in changes if not positive}
        successors = self._successors()

        def relation(world: tuple[int, int], j: str) -> list[tuple[int, int]]:
            # ((w, n), (v, m)) ∈ R'_j iff (w, v) ∈ R_j and: n = m = 1; or n = m = 2 and j
            # observes α; or n = 2, m = 1 and j does not observe α.
            w, n = world
            m = 2 if n == 2 and j in watching else 1
            return [(v, m) for v in successors[j].get(w, ())]

        def label(world: tuple[int, int]) -> frozenset[Fact]:
            w, n = world
            return self.label[w] if n == 1 else (self.label[w] | added) - removed

        actual = (self.actual, 2)
        number = {actual: 0}
        edges: dict[str, set[tuple[int, int]]] = {j: set() for j in self.agents}
        frontier = [actual]
        while frontier:
            following = []
            for world in frontier:
                for j in self.agents:
                    for reached in relation(world, j):
                        if reached not in number:
                            number[reached] = len(number)
                            following.append(reached)
                        edges[j].add((number[world], number[reached]))
            frontier = following
        labels = {index: label(world) for world, index in number.items()}
        return State(self.agents, list(range(len(number))), edges, labels, 0)

    def _successors(self) -> dict[str, dict[int, list[int]]]:
        index: dict[str, dict[int, list[int]]] = {j: {} for j in self.agents}
        for j in self.agents:
            for w, v in self.relation[j]:
                index[j].setdefault(w, []).append(v)
        return index

    def reach(self, world: int, agent: str) -> set[int]:
        return {v for (w, v) in self.relation[agent] if w == world}

    def satisfies(self, formula: Formula, world: int | None = None) -> bool:
        """`(M, w) ⊨ φ`, the clauses of Definition 2 (with the derived connectives)."""
        w = self.actual if world is None else world
        if isinstance(formula, Atom):
            return self.true_at(w, (formula.predicate, *formula.args))  # type: ignore[arg-type]
        if isinstance(formula, Sees):
            return self.true_at(w, sees(formula.observer, formula.observed))  # type: ignore[arg-type]
        if isinstance(formula, Not):
            return not self.satisfies(formula.operand, w)
        if isinstance(formula, Believes):
            return all(self.satisfies(formula.operand, v) for v in self.reach(w, formula.agent))  # type: ignore[arg-type]
        left, right = self.satisfies(formula.left, w), self.satisfies(formula.right, w)
        if isinstance(formula, And):
            return left and right
        if isinstance(formula, Or):
            return left or right
        if isinstance(formula, Implies):
            return (not left) or right
        assert isinstance(formula, Iff)
        return left == right

    def query(self, formula: Formula, domain: list[str]) -> set[tuple[str, ...]]:
        """Definition 4 by brute force: every tuple of the domain that makes φ a true formula."""
        names = sorted(_variables(formula))
        found = set()
        for values in product(domain, repeat=len(names)):
            ground = _ground(formula, dict(zip(names, values, strict=True)), set(self.agents))
            if ground is not None and self.satisfies(ground):
                found.add(values)
        return found


def _variables(formula: Formula) -> set[str]:
    if isinstance(formula, Atom):
        return {a.name for a in formula.args if isinstance(a, Var)}
    if isinstance(formula, Sees):
        return {a.name for a in (formula.observer, formula.observed) if isinstance(a, Var)}
    if isinstance(formula, Believes):
        own = {formula.agent.name} if isinstance(formula.agent, Var) else set()
        return own | _variables(formula.operand)
    if isinstance(formula, Not):
        return _variables(formula.operand)
    return _variables(formula.left) | _variables(formula.right)


def _ground(formula: Formula, values: dict[str, str], agents: set[str]) -> Formula | None:
    """φ(c1, …, cn), or None when a constant lands where only an agent may stand."""

    def term(t):
        return values[t.name] if isinstance(t, Var) else t

    if isinstance(formula, Atom):
        return Atom(formula.predicate, tuple(term(a) for a in formula.args))
    if isinstance(formula, Sees):
        i, j = term(formula.observer), term(formula.observed)
        return Sees(i, j) if i in agents and j in agents else None
    if isinstance(formula, Believes):
        agent, inner = term(formula.agent), _ground(formula.operand, values, agents)
        return Believes(agent, inner) if agent in agents and inner is not None else None
    if isinstance(formula, Not):
        inner = _ground(formula.operand, values, agents)
        return None if inner is None else Not(inner)
    left, right = _ground(formula.left, values, agents), _ground(formula.right, values, agents)
    return None if left is None or right is None else type(formula)(left, right)


@dataclass
class Step:
    """One action taken: who did it, X, and who observed it."""

    actor: str
    changes: frozenset[Change]
    observers: frozenset[str]


@dataclass
class LiteralStory:
    """The story events of Section 5.1 as actions, on a model naming every agent from the start.

    `agents` is everyone the story will ever mention; `containers` every container it will
    use (`-In(c, x)` for a container nobody used yet changes nothing).
    """

    agents: tuple[str, ...]
    containers: tuple[str, ...]
    present: set[str] = field(default_factory=set)
    facts: set[Fact] = field(default_factory=set)
    steps: list[Step] = field(default_factory=list)
    state: State | None = None

    def begin(self) -> None:
        """s0: the initial facts, and everyone initially present seeing each other."""
        seeing = {sees(i, j) for i in self.present for j in self.present if i != j}
        self.state = State.single(self.agents, frozenset(self.facts | seeing))

    def act(self, actor: str, changes: set[Change], observers: frozenset[str] | None = None) -> None:
        """`i:X`, observed as Definition 3 says, or by exactly `observers` if they are given."""
        if self.state is None:
            self.begin()
        assert self.state is not None
        frozen = frozenset(changes)
        watching = self.state.observers(actor, frozen) if observers is None else observers
        self.steps.append(Step(actor, frozen, watching))
        self.state = self.state.update(actor, frozen, watching)

    def presence(self, actor: str) -> None:
        """`i: {+j◁k | j,k ∈ Φ} ∪ {-j◁k | (j,k) ∈ Φ×(A−Φ) ∪ (A−Φ)×Φ}`."""
        inside, outside = self.present, set(self.agents) - self.present
        changes = {(True, sees(j, k)) for j in inside for k in inside if j != k}
        changes |= {(False, sees(j, k)) for j in inside for k in outside}
        changes |= {(False, sees(k, j)) for j in inside for k in outside}
        self.act(actor, changes)

    def enter(self, agent: str) -> None:
        self.present.add(agent)
        self.presence(agent)

    def leave(self, agent: str) -> None:
        self.present.discard(agent)
        self.presence(agent)

    def put(self, agent: str, obj: str, container: str) -> None:
        self.act(agent, {(True, ("In", obj, container))})

    def remove(self, agent: str, obj: str) -> None:
        self.act(agent, {(False, ("In", obj, x)) for x in self.containers})

    def move(self, agent: str, obj: str, container: str) -> None:
        self.remove(agent, obj)
        self.put(agent, obj, container)

    def hide(self, agent: str, obj: str, container: str) -> None:
        """A private action: the object taken from wherever it was and put there, seen by `agent` alone."""
        changes = {(False, ("In", obj, x)) for x in self.containers if x != container}
        self.act(agent, changes | {(True, ("In", obj, container))}, frozenset({agent}))

    def current(self) -> State:
        if self.state is None:
            self.begin()
        assert self.state is not None
        return self.state
