"""The syntax nodes' one base: fields from annotations, defaults, frozen, compared and hashed by
content but never by `span`, and pickled whole."""

from __future__ import annotations

import pickle
from dataclasses import FrozenInstanceError

import pytest

from tomcli.language.node import Node


class Move(Node):
    agent: str
    to: str = "box 1"
    span: tuple[int, int] | None = None


def test_fields_in_order_with_their_defaults():
    move = Move("Ann")
    assert (move.agent, move.to, move.span) == ("Ann", "box 1", None)
    assert Move.fields == ("agent", "to", "span") and Move.compared == ("agent", "to")
    assert repr(Move("Ann", "box 2")) == "Move(agent='Ann', to='box 2', span=None)"


def test_equal_and_hashed_by_content_but_not_where_it_was_written():
    here, there = Move("Ann", span=(1, 4)), Move("Ann", span=(9, 12))
    assert here == there and hash(here) == hash(there)
    assert Move("Ann") != Move("Bob") and Move("Ann") != ("Ann", "box 1")


def test_a_node_cannot_be_changed():
    move = Move("Ann")
    with pytest.raises(FrozenInstanceError):
        move.agent = "Bob"
    with pytest.raises(FrozenInstanceError):
        del move.to


def test_a_node_matches_by_position_and_survives_pickling():
    match Move("Ann", "box 2"):
        case Move(agent, to):
            assert (agent, to) == ("Ann", "box 2")
    assert pickle.loads(pickle.dumps(Move("Ann", span=(1, 2)))) == Move("Ann")
