"""`tom draw -o model.json`: the drawn states as data, for other programs (schema in README).

The same minimised states the pictures show: worlds with their true atoms, each agent's
accessibility relation, the actual world, and on plausibility models the ranks below belief.
"""

from __future__ import annotations

from typing import Any

from tomcli.interfaces.draw import Snapshot, world_name
from tomcli.logic.formulas import Atom, GroundAtom

SCHEMA = "tomcli-model/1"


def models_json(snapshots: list[Snapshot]) -> dict[str, Any]:
    """`{"schema": "tomcli-model/1", "states": [...]}`, one entry per state drawn."""
    return {"schema": SCHEMA, "states": [state_json(snapshot) for snapshot in snapshots]}


def state_json(snapshot: Snapshot) -> dict[str, Any]:
    state = snapshot.state
    model = state.model
    record: dict[str, Any] = {
        "name": snapshot.name,
        "agents": list(snapshot.agents),
        "worlds": [
            {"id": world_name(world), "atoms": sorted((atom_json(a) for a in model.labels[world]), key=str)}
            for world in model.worlds
        ],
        "actual": world_name(state.actual),
        "relations": {
            agent: [[world_name(w), world_name(v)] for w, v in sorted(model.relations.get(agent, ()))]
            for agent in snapshot.agents
        },
        "worlds_before_contraction": snapshot.contraction.original_size,
    }
    if snapshot.ranks:
        ranks: dict[str, list[list[str | int]]] = {}
        for (agent, w, v), rank in sorted(snapshot.ranks.items()):
            ranks.setdefault(agent, []).append([world_name(w), world_name(v), rank])
        record["ranks"] = ranks
    if snapshot.action is not None:
        record["action"] = snapshot.action
        record["cause"] = snapshot.cause
    return record


def atom_json(atom: GroundAtom) -> dict[str, Any]:
    """`{"In": ["red cube", "box 1"]}` or `{"Sees": ["A", "B"]}` (A sees B)."""
    if isinstance(atom, Atom):
        return {atom.predicate: list(atom.args)}
    return {"Sees": [atom.observer, atom.observed]}
