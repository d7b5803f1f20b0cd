"""Event models with edge conditions: the product keeps what can happen, as each agent sees it."""

from __future__ import annotations

from tomcli.logic.engines.general.event_models import Event, EventModel, product
from tomcli.logic.formulas import Atom, Believes
from tomcli.logic.models import EpistemicModel, EpistemicState
from tomcli.logic.semantics import holds

P = Atom("p", ())


def unknown_p() -> EpistemicState:
    """Two worlds, p and not p, that neither A nor B tells apart; p is true."""
    everything = frozenset((w, v) for w in (0, 1) for v in (0, 1))
    return EpistemicState(
        EpistemicModel((0, 1), {"A": everything, "B": everything}, {0: frozenset({P}), 1: frozenset()}), 0
    )


def announcing_p(state: EpistemicState, hears) -> EventModel:
    """p announced (and not-p, its twin), heard by the agents `hears(agent, world)` says; ε for the rest."""
    model = state.model
    same = model.labels.__getitem__
    events = (
        Event("p!", lambda w: P in model.labels[w], same),
        Event("¬p!", lambda w: P not in model.labels[w], same),
        Event("ε", lambda w: True, same),
    )

    def seen(agent: str, world: int, event: int) -> tuple[int, ...]:
        return (event,) if event == 2 or hears(agent, world) else (2,)

    return EventModel(events, (0,), seen)


def believes(state: EpistemicState, agent: str) -> bool:
    return holds(state.model, state.actual, Believes(agent, P))


def test_a_public_announcement_tells_everyone():
    state = unknown_p()
    after = product(state, announcing_p(state, lambda agent, world: True))
    assert after is not None and believes(after, "A") and believes(after, "B")
    assert len(after.model.worlds) == 1  # contracted: the not-p world is gone


def test_one_who_does_not_hear_keeps_her_old_view():
    state = unknown_p()
    after = product(state, announcing_p(state, lambda agent, world: agent == "A"))
    assert after is not None and believes(after, "A") and not believes(after, "B")


def test_an_edge_condition_decides_hearing_world_by_world():
    """B hears only in the p-world: told p, she learns it, and A knows that B would have heard."""
    state = unknown_p()
    after = product(state, announcing_p(state, lambda agent, world: agent == "A" or world == 0))
    assert after is not None and believes(after, "B")


def test_no_designated_event_can_happen_no_product():
    state = EpistemicState(unknown_p().model, 1)  # p is false: its announcement cannot happen
    assert product(state, announcing_p(state, lambda agent, world: True)) is None


def test_uncontracted_the_product_keeps_every_reachable_pair():
    state = unknown_p()
    after = product(state, announcing_p(state, lambda agent, world: agent == "A"), contracted=False)
    assert after is not None and len(after.model.worlds) == 3  # (p, p!), and B's (p, ε), (¬p, ε)
