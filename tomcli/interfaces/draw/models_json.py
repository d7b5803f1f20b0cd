"""`tom draw -o model.json`: the drawn states as data, for other programs (schema in README).

The same minimised states the pictures show: worlds with their true atoms, each agent's
accessibility relation, the actual world, on plausibility models the ranks below belief, and
with `--why` the path of worlds a question follows.
"""

from __future__ import annotations

from typing import Any

from tomcli.interfaces.draw.graphs import Snapshot, world_name
from tomcli.interfaces.draw.why import Highlight
from tomcli.logic.formulas import Atom, GroundAtom, variables
from tomcli.story.render import as_json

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
    if snapshot.why is not None:
        record["why"] = why_json(snapshot.why)
    return record


def why_json(why: Highlight) -> dict[str, Any]:
    """`tom draw --why`: the question, its answer as `tom run --json` has it, the path and φ at its ends."""
    followed = why.followed
    open_vars = variables(followed.inner)
    ends = []
    for world, found in followed.found.items():
        verdict = {"values": as_json(sorted(found))} if open_vars else {"holds": bool(found)}
        ends.append({"world": world_name(world), **verdict})
    return {
        "question": why.question,
        "formula": why.reply.answer.query,
        "answer": as_json(why.reply.answer.value),
        "say": why.say,
        "chain": list(followed.chain),
        "inner": str(followed.inner),
        "start": world_name(followed.path.start),
        "path": [
            {"agent": step.agent, "edges": [[world_name(w), world_name(v)] for w, v in sorted(step.edges)]}
            for step in followed.path.steps
        ],
        "ends": ends,
    }


def atom_json(atom: GroundAtom) -> dict[str, Any]:
    """`{"In": ["red cube", "box 1"]}` or `{"Sees": ["A", "B"]}` (A sees B)."""
    if isinstance(atom, Atom):
        return {atom.predicate: list(atom.args)}
    return {"Sees": [atom.observer, atom.observed]}
