"""The records the general engine's worlds keep of the events that made them
(tomcli/logic/engines/general/histories.py)."""

from __future__ import annotations

from tomcli.logic.actions import Assignment
from tomcli.logic.engines.general.histories import DONE, Said, Traced, copies, deciding_path, events
from tomcli.logic.formulas import in_atom
from tomcli.logic.plausibility import PlausibilityModel

CUBE_1, CUBE_2 = in_atom("cube", "box 1"), in_atom("cube", "box 2")
MOVE = frozenset({Assignment(CUBE_1, False), Assignment(CUBE_2, True)})


def test_a_traced_label_is_equal_to_and_hashed_as_its_atoms():
    (label,) = copies([frozenset({CUBE_1})], 0, DONE)
    assert isinstance(label, Traced) and label == frozenset({CUBE_1})
    assert hash(label) == hash(frozenset({CUBE_1})) and len({label, frozenset({CUBE_1})}) == 1


def test_copies_apply_the_change_and_record_the_event_on_the_record_before():
    (moved,) = copies([frozenset({CUBE_1})], 0, DONE, MOVE)
    said = Said(CUBE_1, frozenset({Assignment(CUBE_1, True)}), frozenset({"Sally"}), hidden=True)
    (told,) = copies([moved], 3, said, said.repair)
    assert moved == frozenset({CUBE_2}) and told == frozenset({CUBE_1, CUBE_2})
    assert events(told) == {0: DONE, 3: said} and events(frozenset()) == {}


def test_the_deciding_path_ends_where_the_formula_fails_if_it_does_somewhere():
    labels = [frozenset({CUBE_1}), frozenset({CUBE_1}), frozenset({CUBE_2})]
    model = PlausibilityModel(labels, {"A": [{1: 0, 2: 0}, {1: 0}, {2: 0}]})
    assert deciding_path(model, 0, ["A"], CUBE_1) == (0, 2)
    assert deciding_path(model, 0, ["A", "A"], CUBE_2) == (0, 1, 1)
    assert deciding_path(model, 0, [], CUBE_1) == (0,)
