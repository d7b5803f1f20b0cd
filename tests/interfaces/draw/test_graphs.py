"""The paper's figures as pictures: real SVG and PNG from Graphviz, the evolution, the rich table."""

from __future__ import annotations

import io
import random
import re
import struct
import xml.etree.ElementTree as ET
from itertools import combinations, pairwise
from pathlib import Path

import pytest
from rich.console import Console

from tests.support.programs import requires
from tests.support.storytelling import SCENARIOS
from tomcli.interfaces.draw.files import write_picture
from tomcli.interfaces.draw.graphs import (
    Replay,
    Snapshot,
    evolution_graph,
    maximal_cliques,
    merged_edges,
    observability_lines,
    state_graph,
    state_table,
)
from tomcli.logic.formulas import Sees, believes_chain, in_atom
from tomcli.sources import read_lines

CUBE = "red cube"
SVG = "{http://www.w3.org/2000/svg}"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def end_state(name: str) -> Snapshot:
    path = SCENARIOS / name
    return Replay.of_lines(str(path), enumerate(read_lines(str(path)), start=1)).final()


def only_other(state, world: int, agent: str) -> int:
    """The one world other than `world` that `agent` considers possible from it."""
    (other,) = set(state.model.successors(world, agent)) - {world}
    return other


def svg_texts(path: Path) -> list[str]:
    return [t.text or "" for t in ET.parse(path).getroot().iter(f"{SVG}text")]


def test_figure3_s4_is_w_l_and_w_r_with_an_a_edge_between_them():
    """Example 2: worlds w_l (actual, cube in box 2) and w_r (cube in box 1), (w_l, w_r) ∈ R_A."""
    snapshot = end_state("sally_anne.tom")
    state = snapshot.state
    w_l = state.actual
    (w_r,) = set(state.model.worlds) - {w_l}
    assert snapshot.name == "s4" and snapshot.contraction.size == 2
    assert state.model.labels[w_l] == {in_atom(CUBE, "box 2")}
    assert state.model.labels[w_r] == {in_atom(CUBE, "box 1")}
    assert merged_edges(state) == {(w_l, w_l): ["B"], (w_l, w_r): ["A"], (w_r, w_r): ["A", "B"]}


def test_figure4_end_state_holds_both_second_order_false_beliefs():
    state = end_state("second_order.tom").state
    actual = state.actual
    assert len(state.model.worlds) == 4
    a_world, b_world = only_other(state, actual, "A"), only_other(state, actual, "B")
    far = only_other(state, a_world, "B")
    assert only_other(state, b_world, "A") == far
    box2, box1 = {in_atom(CUBE, "box 2")}, {in_atom(CUBE, "box 1")}
    assert [state.model.labels[w] for w in (actual, a_world, b_world, far)] == [box2, box2, box2, box1]
    edges = merged_edges(state)
    assert edges[(actual, actual)] == ["C"]
    assert edges[(a_world, a_world)] == ["A", "C"] and edges[(b_world, b_world)] == ["B", "C"]
    assert edges[(far, far)] == ["A", "B", "C"]
    assert len(edges) == 8


def svg_drawing(path: Path) -> tuple[dict[str, str], dict[str, str]]:
    """The picture as Graphviz drew it: node title -> shape's label, edge title -> label."""
    nodes, edges = {}, {}
    for group in ET.parse(path).getroot().iter(f"{SVG}g"):
        title = group.findtext(f"{SVG}title")
        texts = [t.text or "" for t in group.iter(f"{SVG}text")]
        if group.get("class") == "node":
            rings = len(group.findall(f"{SVG}ellipse"))
            nodes[title] = ("double " if rings == 2 else "") + " / ".join(texts)
        elif group.get("class") == "edge":
            edges[title] = ", ".join(texts)
    return nodes, edges


@requires("dot", "graphviz")
def test_the_pictures_of_figures_3_and_4(tmp_path):
    nodes, edges = svg_drawing(write_picture(state_graph(end_state("sally_anne.tom")), tmp_path / "f3.svg"))
    assert nodes == {"w0": "double w0 / In(red cube, box 2)", "w1": "w1 / In(red cube, box 1)"}
    assert edges == {"w0->w0": "B", "w0->w1": "A", "w1->w1": "A, B"}
    nodes, edges = svg_drawing(write_picture(state_graph(end_state("second_order.tom")), tmp_path / "f4.svg"))
    assert nodes == {
        "w0": "double w0 / In(red cube, box 2)",
        "w1": "w1 / In(red cube, box 2)",
        "w2": "w2 / In(red cube, box 2)",
        "w3": "w3 / In(red cube, box 1)",
    }
    assert edges == {
        "w0->w0": "C",
        "w0->w1": "A",
        "w0->w2": "B",
        "w1->w1": "A, C",
        "w1->w3": "B",
        "w2->w2": "B, C",
        "w2->w3": "A",
        "w3->w3": "A, B, C",
    }


def test_dot_marks_the_actual_world_and_merges_agents_on_one_edge():
    source = state_graph(end_state("sally_anne.tom")).source
    assert 'w0 [label="w0\nIn(red cube, box 2)" shape=doublecircle]' in source
    assert 'w1 [label="w1\nIn(red cube, box 1)" shape=circle]' in source
    assert 'w1 -> w1 [label="A, B"]' in source
    assert "w0 -> w1 [label=A]" in source
    assert "2 worlds (2 before contraction)" in source


@requires("dot", "graphviz")
def test_svg_parses_and_names_every_world_and_agent(tmp_path):
    snapshot = end_state("second_order.tom")
    path = write_picture(state_graph(snapshot), tmp_path / "figure4.svg")
    texts = svg_texts(path)
    assert {f"w{w}" for w in snapshot.state.model.worlds} <= set(texts)
    named = {agent for text in texts for agent in text.split(", ")}
    assert {"A", "B", "C"} <= named
    assert "In(red cube, box 1)" in texts


@requires("dot", "graphviz")
def test_png_has_the_signature_and_a_sane_size(tmp_path):
    path = write_picture(state_graph(end_state("sally_anne.tom")), tmp_path / "figure3.png")
    data = path.read_bytes()
    assert data.startswith(PNG_SIGNATURE)
    width, height = struct.unpack(">II", data[16:24])  # the IHDR chunk comes first
    assert 100 <= width <= 4000 and 50 <= height <= 4000


@requires("dot", "graphviz")
def test_steps_draw_s0_to_s4_with_each_action_between(tmp_path):
    replay = Replay.of_lines("<test>", enumerate(read_lines(str(SCENARIOS / "sally_anne.tom")), start=1))
    snapshots = replay.steps()
    assert [s.name for s in snapshots] == ["s0", "s1", "s2", "s3", "s4"]
    assert [s.contraction.size for s in snapshots] == [1, 1, 1, 2, 2]
    assert snapshots[-1].state.model == replay.final().state.model
    graph = evolution_graph(snapshots)
    for name in ("s0", "s1", "s2", "s3", "s4"):
        assert f"subgraph cluster_{name}" in graph.source
    assert "α1 = A: +In(red cube, box 1)" in graph.source
    assert "(B moves the red cube to box 2.)" in graph.source
    texts = svg_texts(write_picture(graph, tmp_path / "steps.svg"))
    assert "s3: 2 worlds (2 before contraction)" in texts


def boxes(path: Path, kind: str) -> dict[str, tuple[float, float, float, float]]:
    """Each SVG group of a class (`cluster`, `node`): its title -> (left, top, right, bottom)."""
    found = {}
    for group in ET.parse(path).getroot().iter(f"{SVG}g"):
        shape = group.find(f"{SVG}path")
        if group.get("class") == kind and shape is not None:
            points = [
                tuple(map(float, pair.split(",")))
                for pair in re.findall(r"-?[\d.]+,-?[\d.]+", shape.get("d"))
            ]
            xs, ys = [x for x, _ in points], [y for _, y in points]
            found[group.findtext(f"{SVG}title")] = (min(xs), min(ys), max(xs), max(ys))
    return found


def test_steps_lie_on_one_line_with_each_action_in_a_box_between_two_states(tmp_path):
    """The second-order task drifted down like a staircase, labels over captions."""
    story = SCENARIOS / "second_order.tom"
    snapshots = Replay.of_lines("<test>", enumerate(read_lines(str(story)), start=1)).steps()
    path = write_picture(evolution_graph(snapshots), tmp_path / "steps.svg")
    states = boxes(path, "cluster")
    actions = {title: box for title, box in boxes(path, "node").items() if title.endswith("_action")}
    assert len(states) == len(snapshots) and len(actions) == len(snapshots) - 1
    assert max(top for _, top, _, _ in states.values()) < min(bottom for _, _, _, bottom in states.values())
    tallest = max(bottom - top for _, top, _, bottom in states.values())
    height = float(ET.parse(path).getroot().get("height", "0pt").removesuffix("pt"))
    assert height < 1.5 * tallest + 60  # one row and the caption, not a staircase
    for before, after in pairwise(snapshots):
        left, right, action = (
            states[f"cluster_{before.name}"],
            states[f"cluster_{after.name}"],
            actions[f"{after.name}_action"],
        )
        assert left[2] < action[0] and action[2] < right[0]  # between the two states, over neither


def test_groups_who_all_see_each_other_and_lists_one_way_sight():
    everyone = {Sees(i, j) for i in "ABC" for j in "ABC" if i != j}
    assert observability_lines(everyone) == ["A ⇄ B ⇄ C"]
    assert observability_lines({Sees("A", "B"), Sees("B", "A"), Sees("C", "A")}) == ["A ⇄ B", "C ◁ A"]
    assert observability_lines(set()) == []


def brute_force_cliques(neighbours: dict[str, set[str]]) -> list[list[str]]:
    agents = sorted(neighbours)
    cliques = [
        set(group)
        for size in range(2, len(agents) + 1)
        for group in combinations(agents, size)
        if all(b in neighbours[a] for a, b in combinations(group, 2))
    ]
    return sorted(sorted(c) for c in cliques if not any(c < other for other in cliques))


@pytest.mark.parametrize("seed", range(40))
def test_the_groups_are_the_maximal_cliques_however_sight_is_tangled(seed):
    chance = random.Random(seed)
    agents = [f"A{i}" for i in range(chance.randint(1, 9))]
    neighbours: dict[str, set[str]] = {}
    for a, b in combinations(agents, 2):
        if chance.random() < 0.6:
            neighbours.setdefault(a, set()).add(b)
            neighbours.setdefault(b, set()).add(a)
    assert maximal_cliques(neighbours) == brute_force_cliques(neighbours)


def test_rooms_of_agents_who_all_see_each_other_are_one_group_each():
    rooms = [[f"A{i}" for i in range(40)], [f"B{i}" for i in range(30)]]
    neighbours = {a: set(room) - {a} for room in rooms for a in room}
    assert maximal_cliques(neighbours) == [sorted(room) for room in rooms]


def test_sixty_agents_in_one_world_draw_and_show():
    """Who sees whom is not searched for: 60 agents who all see each other are one group."""
    names = ", ".join(f"A{i}" for i in range(59)) + " and A59"
    story = [f"{names} are in the room.", "A0 puts the red cube in box 1.", "A59 leaves the room."]
    snapshot = Replay.of_lines("<test>", enumerate(story, start=1)).final()
    assert len(snapshot.state.model.worlds) == 1
    lines = state_graph(snapshot).source
    assert " ⇄ ".join(sorted(f"A{i}" for i in range(59))) in lines
    Console(file=io.StringIO(), width=200).print(state_table(snapshot))


def test_the_table_lists_each_world_its_atoms_and_who_points_where():
    console = Console(record=True, width=120)
    console.print(state_table(end_state("sally_anne.tom")))
    rows = console.export_text().splitlines()
    actual = next(row for row in rows if "w0 (actual)" in row)
    assert "In(red cube, box 2)" in actual
    assert [cell.strip() for cell in actual.split("│")[3:5]] == ["w1", "w0"]  # A → w1, B → w0
    assert any("A →" in row and "B →" in row for row in rows)
    assert rows[0].strip() == "s4: 2 worlds (2 before contraction)"


@pytest.mark.parametrize(
    ("story", "picture"), [("sally_anne.tom", "sally_anne.svg"), ("second_order.tom", "second_order.svg")]
)
@requires("dot", "graphviz")
def test_the_readme_pictures_are_what_tom_draw_draws_now(story, picture, tmp_path):
    fresh = write_picture(state_graph(end_state(story)), tmp_path / picture)
    assert sorted(svg_texts(SCENARIOS.parent / "docs" / picture)) == sorted(svg_texts(fresh))


@pytest.mark.parametrize("story", sorted(SCENARIOS.glob("*.tom")), ids=lambda p: p.name)
def test_the_picture_believes_what_the_engine_believes(story):
    """Every atom, believed to depth two by every chain of agents: the drawn model agrees."""
    replay = Replay.of_lines(str(story), enumerate(read_lines(str(story)), start=1))
    drawn = replay.final().state
    facts = {atom for label in drawn.model.labels.values() for atom in label}
    agents = sorted(drawn.model.agents)
    for atom in facts:
        for chain in [(), *((a,) for a in agents), *((a, b) for a in agents for b in agents)]:
            formula = believes_chain(chain, atom)
            assert drawn.holds(formula) == replay.engine.holds(formula), formula
