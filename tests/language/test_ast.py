"""The syntax tree: immutable values whose equality ignores where on the line they were written."""

from __future__ import annotations

import copy
import dataclasses
import inspect
import pickle

import pytest

from tomcli.language import ast
from tomcli.language.node import Node

NODES = [
    node
    for _, node in inspect.getmembers(ast, inspect.isclass)
    if issubclass(node, Node) and node.__module__ == ast.__name__
]
WITH_SPAN = [node for node in NODES if "span" in node.fields]


def test_the_module_has_nodes_to_check():
    assert {ast.Name, ast.Put, ast.Asked, ast.InProp} <= set(WITH_SPAN)
    assert {ast.Where, ast.Formal} <= set(NODES)


@pytest.mark.parametrize("node", NODES, ids=lambda node: node.__name__)
def test_every_node_is_frozen_and_slotted(node):
    assert node.__setattr__ is Node.__setattr__ and node.__delattr__ is Node.__delattr__
    assert "__slots__" in node.__dict__
    assert node.__slots__ == node.fields


@pytest.mark.parametrize("node", WITH_SPAN, ids=lambda node: node.__name__)
def test_spans_are_left_out_of_equality_and_default_to_nowhere(node):
    assert "span" not in node.compared
    assert node.defaults["span"] == (0, 0)


def test_a_name_is_its_text_wherever_it_was_written():
    here, there = ast.Name("Sally", (1, 6)), ast.Name("Sally", (20, 25))
    assert here == there and hash(here) == hash(there)
    assert here.span != there.span
    assert ast.Name("Sally") != ast.Name("Anne")
    assert str(here) == "Sally"


def test_sentences_written_at_different_columns_are_equal():
    first = ast.Put(
        ast.Name("Sally", (1, 6)), ast.Name("marble", (15, 21)), ast.Name("basket", (31, 37)), (1, 38)
    )
    again = ast.Put(ast.Name("Sally"), ast.Name("marble"), ast.Name("basket"))
    assert first == again and hash(first) == hash(again)
    assert first != ast.Put(ast.Name("Anne"), ast.Name("marble"), ast.Name("basket"))
    assert len({first, again}) == 1


def test_nodes_cannot_be_changed():
    put = ast.Put(ast.Name("Sally"), ast.Name("marble"), ast.Name("basket"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        put.agent = ast.Name("Anne")  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        put.span = (1, 2)  # type: ignore[misc]
    with pytest.raises((AttributeError, TypeError)):
        put.mood = "happy"  # type: ignore[attr-defined]


def test_questions_compare_by_content():
    where = ast.Where((ast.Name("Sally", (7, 12)),), ast.Name("marble", (30, 36)))
    assert where == ast.Where((ast.Name("Sally"),), ast.Name("marble"))
    assert where != ast.Where((ast.Name("Sally"),), ast.Name("marble"), looks=True)
    asked = ast.Asked(where, (("basket",),), (1, 40))
    assert asked == ast.Asked(where, (("basket",),))
    assert asked != ast.Asked(where, None)


def test_nodes_show_every_field_and_survive_pickling_and_copying():
    put = ast.Put(ast.Name("Sally", (1, 6)), ast.Name("marble"), ast.Name("basket"), (1, 38))
    assert repr(ast.Name("Sally", (1, 6))) == "Name(text='Sally', span=(1, 6))"
    assert repr(put).startswith("Put(agent=Name(text='Sally', span=(1, 6)), obj=Name(text='marble'")
    for again in (pickle.loads(pickle.dumps(put)), copy.copy(put), copy.deepcopy(put)):
        assert again == put and again.span == (1, 38) and again.agent.span == (1, 6)


def test_nodes_take_their_fields_by_position_or_keyword_and_refuse_others():
    assert ast.InProp(ast.Name("marble"), ast.Name("box"), negated=True).negated
    assert ast.Where(believers=(), obj=ast.Name("marble")).looks is False
    with pytest.raises(TypeError):
        ast.Name()  # type: ignore[call-arg]
    with pytest.raises(TypeError):
        ast.Name("Sally", mood="happy")  # type: ignore[call-arg]
    assert ast.Name("Sally") != "Sally" and ast.Name("Sally") != ast.Aside("Sally")
