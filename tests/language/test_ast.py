"""The syntax tree: immutable values whose equality ignores where on the line they were written."""

from __future__ import annotations

import dataclasses
import inspect

import pytest

from tomcli.language import ast

NODES = [
    node
    for _, node in inspect.getmembers(ast, inspect.isclass)
    if dataclasses.is_dataclass(node) and node.__module__ == ast.__name__
]
WITH_SPAN = [node for node in NODES if "span" in {f.name for f in dataclasses.fields(node)}]


def test_the_module_has_nodes_to_check():
    assert {ast.Name, ast.Put, ast.Asked, ast.InProp} <= set(WITH_SPAN)
    assert {ast.Where, ast.Formal} <= set(NODES)


@pytest.mark.parametrize("node", NODES, ids=lambda node: node.__name__)
def test_every_node_is_frozen_and_slotted(node):
    params = node.__dataclass_params__
    assert params.frozen
    assert "__slots__" in node.__dict__


@pytest.mark.parametrize("node", WITH_SPAN, ids=lambda node: node.__name__)
def test_spans_are_left_out_of_equality_and_default_to_nowhere(node):
    span = next(f for f in dataclasses.fields(node) if f.name == "span")
    assert not span.compare
    assert span.default == (0, 0)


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
