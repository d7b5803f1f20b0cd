"""Formulas as a shared graph of numbered nodes, and their truth on a plausibility model.

Regression (`tomcli.logic.engines.general.regression`) rewrites a question into many formulas that share most
of their parts; as nodes of one graph, each part is built, rewritten and evaluated once.  The
graph knows atoms, ¬, ∧, if-then-else and conditional belief `B_a^χ ψ` (ψ in a's most plausible
χ-worlds), and folds away what is constant as it is built.  `WorldSets` evaluates a node at
every world of a model at once, as a bitset.
"""

from __future__ import annotations

from collections.abc import Iterable

from tomcli.logic.engines import ModelTooLarge
from tomcli.logic.formulas import And, Atom, Believes, Formula, GroundAtom, Iff, Implies, Not, Or, Sees
from tomcli.logic.plausibility import PlausibilityModel, World

Node = int  # a formula, by its number in `Nodes`
WORLDS_PER_STEP = 4_096  # a bitset operation on this many more worlds counts as one more step (`Budget`)
FALSE, TRUE = 0, 1
ATOM, NOT, AND, CHOICE, BELIEF = range(5)


class Nodes:
    """Formulas as a graph of numbered nodes, each built once: atoms, ¬, ∧, if-then-else and
    `B_a^χ ψ`.

    ⊤ and ⊥ are folded away as nodes are built, so a rewriting that makes a condition
    constant drops the branch it decides; so are beliefs that hold in every plausibility model
    (a ranking is never empty, so `B_a ⊥` is false).  `bound` caps the nodes (None: no cap).
    """

    def __init__(self, bound: int | None = None) -> None:
        self.shapes: list[tuple] = [(ATOM, "⊥"), (ATOM, "⊤")]
        self.numbers: dict[tuple, Node] = {}
        self.bound = bound
        self._believers: dict[Node, frozenset[str]] = {}
        self._agent_sets: dict[frozenset[str], frozenset[str]] = {}

    def __len__(self) -> int:
        return len(self.shapes)

    def forget_from(self, count: int) -> None:
        """Drop every node numbered `count` or more (made since there were `count`)."""
        for shape in self.shapes[count:]:
            del self.numbers[shape]
        del self.shapes[count:]
        self._believers = {node: agents for node, agents in self._believers.items() if node < count}

    def _node(self, shape: tuple) -> Node:
        number = self.numbers.get(shape)
        if number is None:
            if self.bound is not None and len(self.shapes) >= self.bound:
                raise ModelTooLarge(len(self.shapes) + 1, self.bound, "formula nodes in the regression")
            number = self.numbers[shape] = len(self.shapes)
            self.shapes.append(shape)
        return number

    def atom(self, atom: GroundAtom) -> Node:
        if isinstance(atom, Sees) and atom.observer == atom.observed:
            return TRUE  # i ◁ i holds everywhere
        return self._node((ATOM, atom))

    def constant(self, value: bool) -> Node:
        return TRUE if value else FALSE

    def neg(self, node: Node) -> Node:
        if node <= TRUE:
            return TRUE - node
        shape = self.shapes[node]
        return shape[1] if shape[0] == NOT else self._node((NOT, node))

    def conj(self, nodes: Iterable[Node]) -> Node:
        parts: set[Node] = set()
        for node in nodes:
            if node == FALSE:
                return FALSE
            if node == TRUE:
                continue
            shape = self.shapes[node]
            parts.update(shape[1] if shape[0] == AND else (node,))
        if not parts:
            return TRUE
        if len(parts) == 1:
            return next(iter(parts))
        if any(self.neg(node) in parts for node in parts if self.shapes[node][0] == NOT):
            return FALSE
        return self._node((AND, tuple(sorted(parts))))  # sorted: one node however written; a tuple: small

    def disj(self, nodes: Iterable[Node]) -> Node:
        return self.neg(self.conj(self.neg(node) for node in nodes))

    def implies(self, condition: Node, consequence: Node) -> Node:
        return self.disj((self.neg(condition), consequence))

    def choice(self, condition: Node, then: Node, otherwise: Node) -> Node:
        """If `condition` then `then`, else `otherwise`."""
        if condition <= TRUE:
            return then if condition == TRUE else otherwise
        if then == otherwise:
            return then
        if then <= TRUE:  # c ? ⊤ : b is c ∨ b; c ? ⊥ : b is ¬c ∧ b
            return (
                self.disj((condition, otherwise))
                if then == TRUE
                else self.conj((self.neg(condition), otherwise))
            )
        if otherwise <= TRUE:
            return self.implies(condition, then) if otherwise == TRUE else self.conj((condition, then))
        return self._node((CHOICE, condition, then, otherwise))

    def belief(self, agent: str, condition: Node, body: Node) -> Node:
        """`B_a^condition body`: body in a's most plausible condition-worlds (true if there are none)."""
        if condition == FALSE or body in (TRUE, condition):
            return TRUE
        if condition == TRUE and body == FALSE:
            return FALSE
        shape = self.shapes[condition]
        if shape[0] == AND and body in shape[1]:
            return TRUE
        negated = self._built_negation(body)
        if negated is not None and (negated == condition or (shape[0] == AND and negated in shape[1])):
            return self.belief(agent, condition, FALSE)  # no condition-world satisfies the body
        return self._node((BELIEF, agent, condition, body))

    def _built_negation(self, node: Node) -> Node | None:
        """¬node if it is a node already (else it is in no formula built so far); ⊥ and ⊤ have none."""
        if node <= TRUE:
            return None
        shape = self.shapes[node]
        return shape[1] if shape[0] == NOT else self.numbers.get((NOT, node))

    def believers(self, node: Node) -> frozenset[str]:
        """The agents whose beliefs the node is about, outside any other agent's belief."""
        known = self._believers.get(node)
        if known is None:
            shape = self.shapes[node]
            if shape[0] == BELIEF:
                known = frozenset((shape[1],))
            elif shape[0] == ATOM:
                known = frozenset()
            else:
                parts = (shape[1],) if shape[0] == NOT else shape[1] if shape[0] == AND else shape[1:]
                known = frozenset().union(*map(self.believers, parts))
            known = self._believers[node] = self._agent_sets.setdefault(known, known)  # a few sets, shared
        return known

    def possible(self, agent: str, condition: Node) -> Node:
        """Some world a cannot rule out satisfies `condition`: ¬B_a^condition ⊥."""
        return self.neg(self.belief(agent, condition, FALSE))

    def of(self, formula: Formula) -> Node:
        """The node of a ground formula of Definition 1 (`B_a φ` is `B_a^⊤ φ`)."""
        if isinstance(formula, Believes):
            return self.belief(str(formula.agent), TRUE, self.of(formula.operand))
        if isinstance(formula, Atom | Sees):
            return self.atom(formula)  # type: ignore[arg-type]  # ground: queries substitute first
        if isinstance(formula, Not):
            return self.neg(self.of(formula.operand))
        left, right = self.of(formula.left), self.of(formula.right)
        if isinstance(formula, And):
            return self.conj((left, right))
        if isinstance(formula, Or):
            return self.disj((left, right))
        if isinstance(formula, Implies):
            return self.implies(left, right)
        if isinstance(formula, Iff):
            return self.conj((self.implies(left, right), self.implies(right, left)))
        raise TypeError(f"not a formula: {formula!r}")


def at_only_world(nodes: Nodes, label: frozenset[GroundAtom], node: Node) -> bool:
    """A formula at a world that every agent takes to be the only one: `B_a^χ ψ` is χ → ψ."""
    shape = nodes.shapes[node]
    if node <= TRUE:
        return node == TRUE
    if shape[0] == ATOM:
        return shape[1] in label
    if shape[0] == NOT:
        return not at_only_world(nodes, label, shape[1])
    if shape[0] == AND:
        return all(at_only_world(nodes, label, part) for part in shape[1])
    if shape[0] == CHOICE:
        return at_only_world(nodes, label, shape[2] if at_only_world(nodes, label, shape[1]) else shape[3])
    return not at_only_world(nodes, label, shape[2]) or at_only_world(nodes, label, shape[3])


class Budget:
    """The steps one question may take: rewriting a node through an update, or evaluating one at
    every world (a belief costs each level of each ranking it may try).  `Nodes.bound` bounds a
    question's memory; this bounds its time, counted in steps rather than seconds so that whether
    a question is answered does not depend on the machine or its load."""

    def __init__(self, bound: int | None = None) -> None:
        self.bound = bound
        self.spent = 0

    def spend(self, steps: int) -> None:
        self.spent += steps
        if self.bound is not None and self.spent > self.bound:
            raise ModelTooLarge(self.spent, self.bound, "steps of work in the regression")


class WorldSets:
    """Formulas of M evaluated at all of its worlds at once, as bitsets (bit w: world w).

    Updates share ranking objects between worlds, so a model of thousands of worlds has a few
    dozen distinct rankings per agent: a belief is decided once per distinct ranking, by its
    levels (the worlds of each rank, most plausible first), not once per world.
    """

    def __init__(self, model: PlausibilityModel, budget: Budget | None = None) -> None:
        self.model = model
        self.every = (1 << len(model)) - 1
        self.budget = budget or Budget()
        self._wide = 1 + len(model) // WORLDS_PER_STEP  # a step's cost: bitsets grow with the worlds
        self._sets: dict[Node, int] = {FALSE: 0, TRUE: self.every}
        self._rows: dict[str, tuple[list[tuple[tuple[int, ...], int]], int, int]] = {}

    def forget_from(self, count: int) -> None:
        """Drop the sets of nodes numbered `count` or more (`Nodes.forget_from`); the rankings stay."""
        self._sets = {node: worlds for node, worlds in self._sets.items() if node < count}

    def holds(self, nodes: Nodes, node: Node, world: World) -> bool:
        return bool(self.of(nodes, node) >> world & 1)

    def of(self, nodes: Nodes, node: Node) -> int:
        """The worlds where the node holds."""
        known = self._sets.get(node)
        if known is not None:
            return known
        shape = nodes.shapes[node]
        self.budget.spend(self._wide)
        if shape[0] == ATOM:
            found = sum(1 << w for w, label in enumerate(self.model.labels) if shape[1] in label)
        elif shape[0] == NOT:
            found = self.every ^ self.of(nodes, shape[1])
        elif shape[0] == AND:
            found = self.every
            for part in shape[1]:
                found &= self.of(nodes, part)
        elif shape[0] == CHOICE:
            condition = self.of(nodes, shape[1])
            found = condition & self.of(nodes, shape[2]) | (self.every ^ condition) & self.of(nodes, shape[3])
        else:
            found = self._believing(shape[1], self.of(nodes, shape[2]), self.of(nodes, shape[3]))
        self._sets[node] = found
        return found

    def _believing(self, agent: str, condition: int, body: int) -> int:
        """Where the agent's most plausible condition-worlds are body-worlds (or there are none)."""
        rows, alone, levels_in_all = self._rankings(agent)
        self.budget.spend(levels_in_all * self._wide)
        failing = self.every ^ body
        found = alone & (condition & failing ^ self.every)  # its world: no condition-world, or a body-world
        for levels, worlds in rows:
            for level in levels:
                chosen = level & condition
                if chosen:
                    if not chosen & failing:
                        found |= worlds
                    break
            else:
                found |= worlds
        return found

    def _rankings(self, agent: str) -> tuple[list[tuple[tuple[int, ...], int]], int, int]:
        """Each distinct ranking of the agent as its levels, with the worlds that have it; apart,
        as one set, the worlds where the agent considers only that world (an agent who saw every
        event has thousands of such rankings: they are decided together, in one step); and the
        levels of all rankings, what a belief may have to try."""
        known = self._rows.get(agent)
        if known is None:
            by_object: dict[int, tuple[dict[World, int], int]] = {}
            alone = 0
            for world, ranking in enumerate(self.model.rankings[agent]):
                if len(ranking) == 1 and world in ranking:
                    alone |= 1 << world
                    continue
                row, worlds = by_object.get(id(ranking), (ranking, 0))
                by_object[id(ranking)] = row, worlds | 1 << world
            rows = [(_levels(row), worlds) for row, worlds in by_object.values()]
            known = self._rows[agent] = rows, alone, len(rows) + sum(len(levels) for levels, _ in rows)
        return known


def _levels(ranking: dict[World, int]) -> tuple[int, ...]:
    ranks: dict[int, int] = {}
    for world, rank in ranking.items():
        ranks[rank] = ranks.get(rank, 0) | 1 << world
    return tuple(ranks[rank] for rank in sorted(ranks))
