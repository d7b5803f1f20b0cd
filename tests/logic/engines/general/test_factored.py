"""Factored states: the product of updated factors is the updated product, and dropping a serial
factor changes no formula about the others."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tomcli.logic.engines.general.compact import (
    FULL,
    NONE,
    PARTIAL,
    Colours,
    Compact,
    Happening,
    contract,
    update,
)
from tomcli.logic.engines.general.factored import Store, expand, serial

AGENTS = 2
LOW = 0b11  # the first factor's fluents: bits 0 and 1; the second's: bits 2 and 3


def generated(model: Compact) -> Compact:
    """The part of the model its world 0 generates, as a search's states are."""
    order, number = [0], {0: 0}
    for world in order:
        for agent in range(AGENTS):
            for v in model.successors(agent, world):
                if v not in number:
                    number[v] = len(order)
                    order.append(v)
    points = tuple(tuple(range(len(order))) for _ in range(AGENTS))
    sets = tuple(
        tuple(tuple(number[v] for v in model.successors(agent, w)) for w in order) for agent in range(AGENTS)
    )
    return Compact(tuple(model.labels[w] for w in order), points, sets)


@st.composite
def factors(draw, shift: int, serial_only: bool = False, most: int = 4) -> Compact:
    """A random Kripke model on up to `most` worlds, its labels on bits `shift` and `shift + 1`;
    its relations need not be serial (unless `serial_only`) or S5."""
    size = draw(st.integers(1, most))
    worlds = st.sampled_from(range(size))
    successors = st.lists(worlds, min_size=1 if serial_only else 0, max_size=size, unique=True)
    sets = tuple(tuple(tuple(sorted(draw(successors))) for _ in range(size)) for _ in range(AGENTS))
    labels = tuple(draw(st.integers(0, 3)) << shift for _ in range(size))
    return generated(Compact(labels, tuple(tuple(range(size)) for _ in range(AGENTS)), sets))


@st.composite
def events(draw):
    """An event model that reads and writes the first factor's fluents only, laid out on any model:
    one or two events, each with a precondition and a change of those fluents; an ontic action,
    a sensing or an announcement, each agent observing it fully, partially or not at all."""
    count = draw(st.integers(1, 2))
    pre = [draw(st.frozensets(st.integers(0, 3))) for _ in range(count)]
    post = [draw(st.lists(st.integers(0, 3), min_size=4, max_size=4)) for _ in range(count)]
    designated = (0,) if draw(st.booleans()) else tuple(range(count))
    observing = tuple(draw(st.sampled_from((FULL, PARTIAL, NONE))) for _ in range(AGENTS))

    def happening(model: Compact) -> Happening:
        return Happening(
            tuple([label & LOW in pre[e] for label in model.labels] for e in range(count)),
            tuple([post[e][label & LOW] | label & ~LOW for label in model.labels] for e in range(count)),
            designated,
            observing,
        )

    return happening


@settings(max_examples=examples(2))
@given(factors(0), factors(2), events())
def test_the_product_of_the_updated_factor_is_the_updated_product(first, second, happening):
    """World for world up to bisimulation: updating one factor and taking the product is the
    product update of the whole (expanded) state, and no designated event means no product."""
    store = Store(AGENTS)
    one, other = store.number(first), store.number(second)
    whole = update(expand([first, second], AGENTS), happening(expand([first, second], AGENTS)))
    after = store.updated(one, "event", happening)
    assert (after is None) == (whole is None)
    if after is None or whole is None:
        return
    colours: Colours = {}
    assert contract(store.expanded((after, other)), colours)[0] == contract(whole, colours)[0]
    assert store.updated(one, "event", happening) == after  # made once


def low(model: Compact) -> Compact:
    """The model with its labels cut down to the first factor's fluents."""
    return Compact(tuple(label & LOW for label in model.labels), model.points, model.sets)


@settings(max_examples=examples(2))
@given(factors(0), factors(2, serial_only=True))
def test_a_serial_factor_dropped_leaves_the_others_bisimilar(first, second):
    """So a formula about the first factor's fluents means the same on it as on the product."""
    colours: Colours = {}
    assert serial(second)
    assert contract(low(expand([first, second], AGENTS)), colours)[0] == contract(first, colours)[0]


def test_a_factor_that_is_not_serial_is_kept_where_formulas_are_read():
    """An agent that considers nothing in one factor believes everything in the product."""
    store = Store(AGENTS)
    first = store.number(Compact((0, 1), ((0, 0), (0, 0)), (((0, 1),), ((0, 1),))))
    empty = store.number(Compact((0,), ((0,), (0,)), (((),), ((0,),))))  # agent 0 considers nothing
    full = store.number(Compact((0,), ((0,), (0,)), (((0,),), ((0,),))))
    assert store.kept((first, full), (0,)) == (first,)
    assert store.kept((first, empty), (0,)) == (first, empty)
    assert store.expanded((first, empty)).sets[0] == ((),)


def test_no_factor_is_the_one_world_everyone_considers():
    assert expand([], AGENTS) == Compact((0,), ((0,), (0,)), (((0,),), ((0,),)))


def test_bisimilar_factors_are_stored_once():
    store = Store(AGENTS)
    one = Compact((1, 0), ((0, 0), (0, 1)), (((0, 1),), ((0,), (1,))))
    twice = Compact((1, 0, 0), ((0, 0, 0), (0, 1, 1)), (((0, 1, 2),), ((0,), (1, 2))))  # world 1 twice
    assert store.number(one) == store.number(twice)
    assert store.factors[store.number(twice)].size == 2
