"""Kripke states in compact form, for search: the same models as `EpistemicModel`, cheaper to update.

A search over epistemic states makes and compares hundreds of thousands of them, and most of the
cost of `EpistemicModel` is in the Python objects it is made of, not in the logic.  Here a state
is numbers only: each world's label is an int (a bitset of fluents, or any number a caller gives
a label), the actual world is world 0, and each agent's relation is a list of successor sets
shared by the worlds that have them (an S5 class is one set, however many worlds it has; a
product update keeps that sharing, since what an agent considers after an event depends only on
what it considered before).  That is what lets the 4,096 worlds no agent can tell apart of an mA*
benchmark be one set per agent instead of 16 million pairs.

`update` is the product with an event model whose agents each observe the event fully, partially
(that something happened, not which event) or not at all (they keep their old view, the event ε):
mA*'s ontic, sensing and announcement actions, and the story's actions, are all of this kind.
`contract` merges bisimilar worlds (partition refinement) and gives a key that two states share
exactly when they are bisimilar, so that a search keeps one of each.  `from_state` and
`to_state` go to and from the engine's `EpistemicState`.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable, Sequence
from dataclasses import dataclass

from tomcli.logic.models import EpistemicModel, EpistemicState, World

FULL, PARTIAL, NONE = "full", "partial", "none"  # how an agent observes an event


@dataclass(frozen=True)
class Compact:
    """A pointed Kripke model at world 0: labels, and per agent each world's successor set (its number)."""

    labels: tuple[int, ...]
    points: tuple[tuple[int, ...], ...]  # per agent: world -> the number of its successor set
    sets: tuple[tuple[tuple[int, ...], ...], ...]  # per agent: the successor sets

    def successors(self, agent: int, world: int) -> tuple[int, ...]:
        return self.sets[agent][self.points[agent][world]]

    @property
    def size(self) -> int:
        return len(self.labels)


@dataclass(frozen=True)
class Happening:
    """An event model of the observed kind, laid out on one state's worlds.

    `applies[e][w]`: event e can happen in old world w; `labels[e][w]`: the label it leaves there;
    `designated`: the events that may really happen (the first that can at the actual world does);
    `observing[a]`: how agent a observes it (`FULL`, `PARTIAL` or `NONE`).
    """

    applies: tuple[Sequence[bool], ...]
    labels: tuple[Sequence[int], ...]
    designated: tuple[int, ...]
    observing: tuple[str, ...]


def update(model: Compact, happening: Happening) -> Compact | None:
    """The product, uncontracted, of the pairs (world, event) reachable from (0, the event that
    happens); None if no designated event can happen at the actual world.  Event ε (number
    `len(applies)`) is "nothing happened": its copy of a world keeps the old label and view."""
    applies, events = happening.applies, len(happening.applies)
    start = next((e for e in happening.designated if applies[e][0]), None)
    if start is None:
        return None
    width = events + 1  # a pair (w, e) is the number w * width + e
    nothing, any_event = events, events + 1  # what an agent may take to have happened, besides an event
    kinds = events + 2
    number = {start: 0}
    order = [start]
    new_points: list[list[int]] = [[] for _ in model.points]
    new_sets: list[list[tuple[int, ...]]] = [[] for _ in model.points]
    per_agent = [
        (
            points,
            sets,
            # What the agent takes to have happened, by the event that did (after ε: nothing).
            [e if how == FULL else any_event if how == PARTIAL else nothing for e in range(events)]
            + [nothing],
            dict[int, int](),  # (old set, what it takes) -> new set
            own_points,
            own_sets,
        )
        for points, sets, how, own_points, own_sets in zip(
            model.points, model.sets, happening.observing, new_points, new_sets, strict=True
        )
    ]
    for pair in order:  # grows as it is read
        world, event = divmod(pair, width)
        for points, sets, taken, memo, own_points, own_sets in per_agent:
            old = points[world]
            seen = taken[event]
            key = old * kinds + seen
            found = memo.get(key)
            if found is None:
                members = sets[old]
                if seen == nothing:
                    targets = [v * width + nothing for v in members]
                elif seen == any_event:
                    targets = [v * width + e for v in members for e in range(events) if applies[e][v]]
                else:
                    can = applies[seen]
                    targets = [v * width + seen for v in members if can[v]]
                found = memo[key] = len(own_sets)
                own_sets.append(renumbered(targets, number, order))
            own_points.append(found)
    old_labels, after = model.labels, happening.labels
    labels = tuple(
        old_labels[w] if e == nothing else after[e][w] for w, e in (divmod(pair, width) for pair in order)
    )
    return Compact(labels, tuple(map(tuple, new_points)), tuple(map(tuple, new_sets)))


def renumbered(items: Iterable[int], number: dict[int, int], order: list[int]) -> tuple[int, ...]:
    """The items' new numbers; an item not met before is numbered next and queued in `order`."""
    out = []
    for item in items:
        there = number.get(item)
        if there is None:
            there = number[item] = len(order)
            order.append(item)
        out.append(there)
    return tuple(out)


def idle(model: Compact, happening: Happening) -> bool:
    """Would the product be bisimilar to the model itself?  So it is when one event can happen in
    every world, no other in any, and it changes no label: whoever observes it learns nothing (each
    pair (w, e) and (w, ε) is bisimilar to w), so a search need not make it."""
    applies = happening.applies
    can = [e for e in range(len(applies)) if any(applies[e])]
    return (
        len(can) == 1
        and all(applies[can[0]])
        and (happening.labels[can[0]] is model.labels or list(happening.labels[can[0]]) == list(model.labels))
    )


Colours = dict[Hashable, int]  # interned colours, shared by every state that is to be compared


def contract(model: Compact, colours: Colours) -> tuple[Hashable, Compact]:
    """A key that two models share exactly when they are bisimilar, and the bisimulation contraction.

    Partition refinement: a world's colour is first its label, then its colour with, per agent, the
    set of colours it reaches, until a round splits nothing.  Colours are interned in `colours`,
    which every compared model shares, so a colour after r rounds stands for the same r-bisimulation
    type in every model; the key (the rounds, the actual world's colour and each class's colour
    with the colours it reaches) describes the contraction up to isomorphism, as
    `tomcli.logic.bisimulation.refined` argues.  Where the contraction's worlds all have labels of
    their own, its labels name them: the key is then made of labels (`_labelled`), and a large
    model of that kind (thousands of valuations) adds no colour per world to `colours`.
    """
    colour = [colours.setdefault(label, len(colours)) for label in model.labels]
    count, rounds = len(set(colour)), 0
    if count == model.size:  # every world a label of its own: no two bisimilar, nothing to refine
        return _labelled(model, colour, colours), model
    labels = count
    while True:
        keys: list[Sequence[int]] = [colour]
        for agent, sets in enumerate(model.sets):
            ids = [colours.setdefault(frozenset([colour[v] for v in s]), len(colours)) for s in sets]
            keys.append([ids[k] for k in model.points[agent]])
        signatures = list(zip(*keys, strict=True))
        refined = [colours.setdefault(signature, len(colours)) for signature in signatures]
        now = len(set(refined))
        if now == count:
            break
        colour, count, rounds = refined, now, rounds + 1
    contracted = model if count == model.size else _quotient(model, colour)
    if count == labels:  # the contraction's worlds have labels of their own: keyed by them
        label_colours = [colours[label] for label in contracted.labels]
        return _labelled(contracted, label_colours, colours), contracted
    return (rounds, colour[0], frozenset(signatures)), contracted


def _labelled(model: Compact, colour: list[int], colours: Colours) -> Hashable:
    """The key of a model whose worlds all have labels of their own (`colour`: each label's colour):
    each label with, per agent, the set of labels it reaches, and the actual world's label."""
    keys: list[Sequence[int]] = [colour]
    for agent, sets in enumerate(model.sets):
        ids = [colours.setdefault(frozenset([colour[v] for v in s]), len(colours)) for s in sets]
        keys.append([ids[k] for k in model.points[agent]])
    return (-1, colour[0], frozenset(zip(*keys, strict=True)))


def _quotient(model: Compact, colour: list[int]) -> Compact:
    """One world a class (world 0's class first), reaching the classes its members reach."""
    block: dict[int, int] = {}
    first: list[int] = []
    for w, c in enumerate(colour):
        if c not in block:
            block[c] = len(first)
            first.append(w)
    points, sets = [], []
    for agent, own_points in enumerate(model.points):
        memo: dict[int, int] = {}
        own_sets: list[tuple[int, ...]] = []
        own = []
        for rep in first:
            old = own_points[rep]
            found = memo.get(old)
            if found is None:
                found = memo[old] = len(own_sets)
                own_sets.append(tuple(sorted({block[colour[v]] for v in model.sets[agent][old]})))
            own.append(found)
        points.append(tuple(own))
        sets.append(tuple(own_sets))
    return Compact(tuple(model.labels[rep] for rep in first), tuple(points), tuple(sets))


# ---------------------------------------------------------------------- to and from the engine's states


def from_state(state: EpistemicState, agents: Sequence[str], label: Callable[[World], int]) -> Compact:
    """The part of `state` generated by its actual world, as a compact model (actual world 0);
    `label` numbers each world's label.  A successor list that worlds share stays one set."""
    model = state.model
    number = {state.actual: 0}
    order = [state.actual]
    points: list[list[int]] = [[] for _ in agents]
    sets: list[list[tuple[int, ...]]] = [[] for _ in agents]
    shared: list[dict[int, int]] = [{} for _ in agents]  # the id of a successor list -> its set
    kept = []  # the lists whose ids are keys: alive until the end, so no id is reused
    for world in order:
        for agent, name in enumerate(agents):
            successors = model.successors(world, name)
            found = shared[agent].get(id(successors))
            if found is None:
                kept.append(successors)
                found = shared[agent][id(successors)] = len(sets[agent])
                sets[agent].append(renumbered(successors, number, order))
            points[agent].append(found)
    labels = tuple(label(w) for w in order)
    return Compact(labels, tuple(map(tuple, points)), tuple(map(tuple, sets)))


def to_state(model: Compact, agents: Sequence[str], label: Callable[[int], frozenset]) -> EpistemicState:
    """The engine's state for a compact model; worlds that share a successor set share its list."""
    worlds = tuple(range(model.size))
    index: dict[tuple[str, World], list[World]] = {}
    for agent, name in enumerate(agents):
        lists = [list(members) for members in model.sets[agent]]
        for world, k in enumerate(model.points[agent]):
            index[name, world] = lists[k]
    labels = {w: label(model.labels[w]) for w in worlds}
    return EpistemicState(EpistemicModel.indexed(worlds, agents, labels, index), 0)
