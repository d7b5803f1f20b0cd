"""An independent reference for whole-pipeline tests: the paper's semantics from scratch.

Dissing & Bolander's Definitions 1-4 and Section 5.1, written without any of `tomcli` (not
even its formulas), so that a test can tell an English story to tomcli and the same events
to this module and compare the answers.  Atoms are tuples (`("In", o, c)`, `("sees", i, j)`),
formulas are tuples too (`("B", i, φ)`, `("not", φ)`, `("and", φ, ψ)`, `("atom", p)`), a
model is worlds with labels and one relation per agent.  Every agent is named from the start,
out of every room, in s₋₁: one world, nothing true, every agent considering only it.

What the paper does not define is modelled only as far as tomcli's documentation states it
in the paper's own terms, as actions `i:X` of Definition 3: a room's presence change is
Section 5.1's action with Φ the agents of that room; with open containers an agent who enters
looks (`i: ±In(o, c)` as things really are, for the room's containers); a narrated fact is
Definition 3 with its observers given (the agents in the container's room).  Tellings, trust
and plausibility are not modelled.
"""

from __future__ import annotations

from dataclasses import dataclass, field

Atom = tuple[str, ...]
Formula = tuple  # ("atom", p) | ("not", φ) | ("and", φ, ψ) | ("B", agent, φ)
Assignment = tuple[bool, Atom]  # (True, p) is +p, (False, p) is -p


def in_(obj: str, container: str) -> Formula:
    return ("atom", ("In", obj, container))


def believed(chain: tuple[str, ...], formula: Formula) -> Formula:
    """`B_a1 … B_an φ`."""
    for agent in reversed(chain):
        formula = ("B", agent, formula)
    return formula


@dataclass(frozen=True)
class State:
    """`((W, R, L), w0)` of Definition 2; `relation[j][w]` is the set of v with `(w, v) ∈ R_j`."""

    relation: dict[str, dict[int, frozenset[int]]]
    label: dict[int, frozenset[Atom]]
    actual: int

    def holds(self, formula: Formula, world: int | None = None) -> bool:
        """`(M, w) ⊨ φ`; `i ◁ i` is true everywhere (Definition 2)."""
        w = self.actual if world is None else world
        kind = formula[0]
        if kind == "atom":
            atom = formula[1]
            return (atom[0] == "sees" and atom[1] == atom[2]) or atom in self.label[w]
        if kind == "not":
            return not self.holds(formula[1], w)
        if kind == "and":
            return self.holds(formula[1], w) and self.holds(formula[2], w)
        assert kind == "B"
        return all(self.holds(formula[2], v) for v in self.relation[formula[1]][w])

    def update(
        self, actor: str, changes: frozenset[Assignment], observers: frozenset[str] | None = None
    ) -> State:
        """`s ⊗ actor:X` of Definition 3, worlds not reachable from the actual one omitted.

        The observers are `{k | s ⊨ k ◁ actor} ∪ obs(X)` unless they are given.
        """
        if observers is None:
            seeing = {k for k in self.relation if self.holds(("atom", ("sees", k, actor)))}
            observers = frozenset(seeing | {p[1] for _, p in changes if p[0] == "sees"})
        added = {p for positive, p in changes if positive}
        removed = {p for positive, p in changes if not positive}

        def successors(j: str, world: tuple[int, int]) -> list[tuple[int, int]]:
            # ((w, n), (v, m)) ∈ R'_j iff (w, v) ∈ R_j and: n = m = 1; or n = m = 2 and j
            # observes; or n = 2, m = 1 and j does not observe.
            w, n = world
            m = 2 if n == 2 and j in observers else 1
            return [(v, m) for v in self.relation[j][w]]

        actual = (self.actual, 2)
        number, frontier = {actual: 0}, [actual]
        edges: dict[str, dict[int, set[int]]] = {j: {} for j in self.relation}
        while frontier:
            world = frontier.pop()
            for j in self.relation:
                for reached in successors(j, world):
                    if reached not in number:
                        number[reached] = len(number)
                        frontier.append(reached)
                    edges[j].setdefault(number[world], set()).add(number[reached])
        label = {
            i: self.label[w] if n == 1 else (self.label[w] | added) - removed for (w, n), i in number.items()
        }
        relation = {j: {w: frozenset(vs) for w, vs in e.items()} for j, e in edges.items()}
        return _contracted(State(relation, label, 0))

    def answers(self, formula_of, domain: list[str]) -> set[str]:
        """Definition 4 for a query of one variable: the constants c with `s ⊨ φ(c)`."""
        return {c for c in domain if self.holds(formula_of(c))}


def initial(agents: tuple[str, ...]) -> State:
    """s₋₁: a single world with no labelling (Section 6.1), each agent considering only it."""
    return State({a: {0: frozenset({0})} for a in agents}, {0: frozenset()}, 0)


def _contracted(state: State) -> State:
    """The quotient by the coarsest bisimulation (partition refinement): truth is kept, size not."""
    worlds = list(state.label)
    agents = sorted(state.relation)
    block: dict[int, object] = dict(state.label)
    blocks = len(set(block.values()))
    while True:
        signature = {
            w: (block[w], tuple(frozenset(block[v] for v in state.relation[j][w]) for j in agents))
            for w in worlds
        }
        names: dict = {}
        merged = {w: names.setdefault(signature[w], len(names)) for w in worlds}
        if len(names) == blocks:
            break
        block, blocks = dict(merged), len(names)
    relation = {
        j: {merged[w]: frozenset(merged[v] for v in vs) for w, vs in state.relation[j].items()}
        for j in agents
    }
    return State(relation, {merged[w]: state.label[w] for w in worlds}, merged[state.actual])


@dataclass
class Story:
    """A story's events as the paper's actions, on the reference model.

    `room` says where each agent is (absent: outside every room); `home` where each container
    stands, fixed when first used (or known beforehand: a story told again with the `used` of
    its first telling, as tomcli reads a story again when a container proves to be elsewhere
    than a narration assumed); `where` where each object really is, `first` where the
    story first put it (for `Where was the O at the beginning?`).
    """

    agents: tuple[str, ...]
    open_containers: bool = False
    state: State = field(init=False)
    room: dict[str, str] = field(default_factory=dict)
    home: dict[str, str] = field(default_factory=dict)
    where: dict[str, str] = field(default_factory=dict)
    first: dict[str, str] = field(default_factory=dict)
    last_room: str = ""
    entered: list[str] = field(default_factory=list)  # the rooms entered, in order
    used: dict[str, str] = field(default_factory=dict)  # the room each container was first used in

    def __post_init__(self) -> None:
        self.state = initial(self.agents)

    def begin(self, facts: dict[str, str], present: list[str], room: str) -> None:
        """s0 of a story's set-up: its facts true and those present seeing each other, all known to all."""
        self.room.update(dict.fromkeys(present, room))
        self.last_room = room
        self.home.update(dict.fromkeys(facts.values(), room))
        self.where.update(facts)
        self.first.update(facts)
        atoms = {("In", o, c) for o, c in facts.items()} | {("sees", j, k) for j in present for k in present}
        self.state = State(self.state.relation, {0: frozenset(atoms)}, 0)

    def _presence(self, actor: str, room: str) -> None:
        """Section 5.1: `i: {+j◁k | j,k ∈ Φ} ∪ {-j◁k | (j,k) ∈ Φ×(A−Φ) ∪ (A−Φ)×Φ}`, Φ the room's agents."""
        inside = {a for a, r in self.room.items() if r == room}
        outside = set(self.agents) - inside
        changes = {(True, ("sees", j, k)) for j in inside for k in inside}
        changes |= {(False, ("sees", j, k)) for j in inside for k in outside}
        changes |= {(False, ("sees", k, j)) for j in inside for k in outside}
        self.state = self.state.update(actor, frozenset(changes))

    def enter(self, agent: str, room: str) -> None:
        if agent in self.room:
            self.leave(agent)
        self.room[agent] = room
        self.last_room = room
        self.entered.append(room)
        self._presence(agent, room)
        if self.open_containers:
            self._look(agent, [c for c, r in self.home.items() if r == room])

    def leave(self, agent: str) -> None:
        room = self.room.pop(agent)
        self._presence(agent, room)

    def _look(self, agent: str, containers: list[str]) -> None:
        """`i: {±In(o, c) | c looked in, as it really is} ∪ {-In(o, x) | o seen in c, x elsewhere}`."""
        changes: set[Assignment] = set()
        for obj in self.first:  # every object the story has placed, held ones too
            container = self.where.get(obj)
            changes |= {(container == c, ("In", obj, c)) for c in containers}
            if container in containers:
                changes |= {(False, ("In", obj, x)) for x in self.home if x != container}
        if changes:
            self.state = self.state.update(agent, frozenset(changes))

    def gaze(self, agent: str, away: bool) -> None:
        """`i looks away`: `i: {-i◁k | k in i's room}`; `looks back` the same with `+`."""
        others = [k for k, r in self.room.items() if r == self.room[agent] and k != agent]
        if others:
            self.state = self.state.update(agent, frozenset((not away, ("sees", agent, k)) for k in others))

    def remove(self, agent: str, obj: str) -> None:
        """`pickup(i, c)`: `i: -In(c, x)` for every container x."""
        self.state = self.state.update(agent, frozenset((False, ("In", obj, x)) for x in self.home))
        self.where.pop(obj, None)

    def _place(self, container: str) -> None:
        """A container first named by a narrated fact stands in the room most recently entered
        that someone is still in (as tomcli's documentation states it)."""
        occupied = set(self.room.values())
        self.home.setdefault(
            container, next((r for r in reversed(self.entered) if r in occupied), self.last_room)
        )

    def move(self, agent: str, obj: str, container: str) -> None:
        """`i: -In(o, x)` for every container x, then `i: +In(o, c)` (as in Section 6.2)."""
        self.home.setdefault(container, self.room.get(agent, self.last_room))
        if obj in self.where:
            self.used.setdefault(self.where[obj], self.room.get(agent, self.last_room))
        self.remove(agent, obj)
        self.put(agent, obj, container)

    def put(self, agent: str, obj: str, container: str) -> None:
        """`put(i, c, b)` is `i: +In(c, b)` (Section 5.1)."""
        self.home.setdefault(container, self.room.get(agent, self.last_room))
        self.used.setdefault(container, self.room.get(agent, self.last_room))
        self.state = self.state.update(agent, frozenset({(True, ("In", obj, container))}))
        self.where[obj] = container
        self.first.setdefault(obj, container)

    def narrate(self, obj: str, container: str) -> None:
        """`The o is in the c.`: the fact made true, observed by exactly the agents in c's room."""
        self._place(container)
        witnesses = frozenset(a for a, r in self.room.items() if r == self.home[container])
        changes = {(False, ("In", obj, x)) for x in self.home if x != container} | {
            (True, ("In", obj, container))
        }
        self.state = self.state.update("", frozenset(changes), witnesses)
        self.where[obj] = container
        self.first.setdefault(obj, container)

    def containers(self) -> list[str]:
        """The containers used so far, in a fixed order."""
        return sorted(self.home)

    def where_believed(self, chain: tuple[str, ...], obj: str) -> set[str]:
        """`(B_a1 … B_an In(obj, x))^s`: Definition 4 over every constant of the story."""
        domain = sorted({*self.home, *self.where, *self.agents})
        return self.state.answers(lambda c: believed(chain, in_(obj, c)), domain)

    def believes_in(self, chain: tuple[str, ...], obj: str, container: str) -> bool:
        return self.state.holds(believed(chain, in_(obj, container)))
