"""Event models with edge conditions (Bolander 2018): the general DEL update, on Kripke states.

An event model is a set of events, each with a precondition and a change of the world's atoms,
some of them designated (what may really happen), and for each agent, in each world, the events
it cannot tell apart from the one that happens.  That last part is the edge condition: whether an
agent observes an action fully, partially or not at all may differ from world to world (mA*'s
`observes … if φ` and `aware_of … if φ`; the story's watching decides the same thing by `k ◁ i`
in `edge_conditioned.py`).  The product (Definition 3, generalised) keeps the pairs (world, event)
whose precondition holds, the pairs reachable from the actual one only, and merges bisimilar
worlds (`tomcli.logic.bisimulation.contract`) so that states stay small.

The planners' benchmark domains compile to these (`tomcli.planning.mastar`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from tomcli.logic.bisimulation import contract
from tomcli.logic.models import EpistemicModel, EpistemicState, Label, World


@dataclass(frozen=True)
class Event:
    """One event: where it can happen (a test on the old model's worlds) and the label it leaves."""

    name: str
    applies: Callable[[World], bool]
    label: Callable[[World], Label]


Seen = Callable[[str, World, int], tuple[int, ...]]  # (agent, world, event) -> the events it considers


@dataclass(frozen=True)
class EventModel:
    """Events, the ones that may really happen, and what each agent considers in each world."""

    events: tuple[Event, ...]
    designated: tuple[int, ...]
    seen: Seen


def product(state: EpistemicState, action: EventModel, contracted: bool = True) -> EpistemicState | None:
    """`s ⊗ α` (contracted unless asked not to be); None if no designated event can happen at the
    actual world."""
    model, events = state.model, action.events
    start = next((e for e in action.designated if events[e].applies(state.actual)), None)
    if start is None:
        return None
    agents = tuple(model.agents)
    successors = {(agent, w): tuple(model.successors(w, agent)) for agent in agents for w in model.worlds}
    applies = [event.applies for event in events]
    seen = action.seen
    number: dict[tuple[World, int], World] = {(state.actual, start): 0}
    order = [(state.actual, start)]
    index: dict[tuple[str, World], list[World]] = {}
    for pair in order:  # grows as it is read: the pairs reachable from the actual one
        world, event = pair
        here = number[pair]
        for agent in agents:
            considered = seen(agent, world, event)
            out = index[agent, here] = []
            for other in successors[agent, world]:
                for seen_event in considered:
                    if not applies[seen_event](other):
                        continue
                    target = (other, seen_event)
                    there = number.get(target)
                    if there is None:
                        there = number[target] = len(order)
                        order.append(target)
                    out.append(there)
    labels = {number[pair]: events[pair[1]].label(pair[0]) for pair in order}
    result = EpistemicState(EpistemicModel.indexed(tuple(range(len(order))), agents, labels, index), 0)
    return contract(result).state if contracted else result
