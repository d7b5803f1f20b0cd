"""`tom draw -o model.json`: worlds with their atoms, each agent's relation, the actual world."""

from __future__ import annotations

from tests.support.storytelling import SCENARIOS
from tomcli.interfaces.draw.graphs import Replay
from tomcli.interfaces.draw.models_json import SCHEMA, atom_json, models_json
from tomcli.logic.formulas import Sees, in_atom
from tomcli.sources import read_lines


def sally_anne() -> dict:
    path = str(SCENARIOS / "sally_anne.tom")
    return models_json([Replay.of_lines(path, enumerate(read_lines(path), start=1)).final()])


def test_one_state_with_its_worlds_relations_and_actual_world():
    document = sally_anne()
    assert document["schema"] == SCHEMA
    (state,) = document["states"]
    ids = {world["id"] for world in state["worlds"]}
    assert state["actual"] in ids
    assert set(state["relations"]) == set(state["agents"])
    for pairs in state["relations"].values():
        assert all(w in ids and v in ids for w, v in pairs)
    assert state["worlds_before_contraction"] >= len(ids)


def test_atoms_are_objects_named_by_their_predicate():
    assert atom_json(in_atom("red cube", "box 1")) == {"In": ["red cube", "box 1"]}
    assert atom_json(Sees("A", "B")) == {"Sees": ["A", "B"]}
