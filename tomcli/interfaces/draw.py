"""Pictures of belief: epistemic states drawn as the paper's Figures 3 and 4 draw them.

A story is replayed on the explicit engine (Definition 3), each state is minimised by
bisimulation contraction, and worlds become nodes labelled with their true atoms (the
actual world a double circle) with one edge per pair of worlds carrying every agent
whose accessibility goes that way.  The same states can be shown as a rich table.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from itertools import pairwise
from pathlib import Path

import graphviz
from rich.table import Table

from tomcli.errors import TomError
from tomcli.logic.actions import Action, ActionSpec, PresenceChange
from tomcli.logic.bisimulation import Contraction, contract
from tomcli.logic.edge_conditioned import GeneralSpec
from tomcli.logic.engines import BeliefEngine, create, preferring
from tomcli.logic.formulas import Atom, Sees
from tomcli.logic.models import EpistemicState, Label, World
from tomcli.story.session import Session

FORMATS = {".svg": "svg", ".png": "png", ".dot": "dot", ".gv": "dot"}
INSTALL_DOT = (
    "Graphviz's 'dot' program is needed for SVG and PNG: install it with "
    "'sudo apt-get install graphviz' (Debian/Ubuntu), 'brew install graphviz' (macOS) "
    "or from https://graphviz.org/download/"
)


@dataclass(frozen=True)
class Snapshot:
    """State s_n, minimised, and the action (with the story line that caused it) that led to it."""

    index: int
    contraction: Contraction
    action: str | None = None
    cause: str | None = None

    @property
    def name(self) -> str:
        return f"s{self.index}"

    @property
    def state(self) -> EpistemicState:
        return self.contraction.state

    def summary(self) -> str:
        """`s4: 2 worlds (3 before contraction)`: how much bisimulation contraction merged."""
        size, before = self.contraction.size, self.contraction.original_size
        return f"{self.name}: {size} world{'' if size == 1 else 's'} ({before} before contraction)"


@dataclass
class Replay:
    """A story told to the explicit engine, remembering which line caused each action.

    Stories that watch secretly or tell each other things move on to the general engine
    (plausibility models, `tomcli.story.telling`); those are drawn by their belief relation.
    """

    session: Session
    causes: list[str] = field(default_factory=list)

    @classmethod
    def of_lines(cls, source: str, lines: Iterable[tuple[int, str]]) -> Replay:
        """A story file's lines; raises `TomError` (placed) at the first bad one."""
        return cls(Session(source, preferring("explicit"))).told(lines)

    @classmethod
    def of_session(cls, session: Session) -> Replay:
        """The story a session (the shell's) has accepted so far, with the session's settings."""
        return cls(replace(session, engines=preferring("explicit"))).told(session.accepted)

    def told(self, lines: Iterable[tuple[int, str]]) -> Replay:
        """Tell the lines in order, noting for each new action the line that caused it."""
        for number, text in lines:
            self.session.feed(text, number)
            added = len(self.session.story.actions) - len(self.causes)
            self.causes.extend([text.split("#")[0].strip()] * added)
        return self

    @property
    def engine(self) -> BeliefEngine:
        return self.session.story.engine

    def final(self) -> Snapshot:
        """The state after the last line, as the engine holds it."""
        return Snapshot(len(self.session.story.actions), contract(self.engine.explicit_state()))

    def steps(self) -> list[Snapshot]:
        """s0, s1, …: the initial state and the state after each action, replayed one by one."""
        story = self.session.story
        agents = list(story.world.agents)
        stepper = create(story.engine_name, agents, story.initial_facts)
        snapshots = [Snapshot(0, contract(stepper.explicit_state()))]
        for index, (spec, cause) in enumerate(zip(story.actions, self.causes, strict=True), start=1):
            stepper.apply(spec)
            snapshots.append(
                Snapshot(index, contract(stepper.explicit_state()), describe_action(spec, agents), cause)
            )
        return snapshots


def describe_action(spec: ActionSpec | GeneralSpec, agents: list[str]) -> str:
    """An action as the paper writes it: `B: -In(red cube, box 1), -In(red cube, box 2)`."""
    if isinstance(spec, PresenceChange):
        spec = spec.expand(agents)
    if isinstance(spec, Action):
        return f"{spec.actor}: " + ", ".join(sorted(map(str, spec.assignments)))
    return str(spec)


# ---------------------------------------------------------------- labels


def world_name(world: World) -> str:
    return f"w{world}"


def label_lines(label: Label, hide_observability: bool = False) -> list[str]:
    """The true atoms of a world: `In(…)` atoms sorted, then who sees whom, compactly."""
    facts = sorted(str(atom) for atom in label if isinstance(atom, Atom))
    if hide_observability:
        return facts
    return facts + observability_lines({atom for atom in label if isinstance(atom, Sees)})


def observability_lines(seeing: set[Sees]) -> list[str]:
    """`A ⇄ B ⇄ C` for agents who all see each other; `A ◁ B` for one-way sight."""
    mutual: dict[str, set[str]] = {}
    for atom in seeing:
        if Sees(atom.observed, atom.observer) in seeing:
            mutual.setdefault(str(atom.observer), set()).add(str(atom.observed))
    groups = _maximal_cliques(mutual)
    one_way = sorted(str(atom) for atom in seeing if Sees(atom.observed, atom.observer) not in seeing)
    return [" ⇄ ".join(group) for group in groups] + one_way


def _maximal_cliques(neighbours: dict[str, set[str]]) -> list[list[str]]:
    """Bron–Kerbosch: the maximal groups of agents who pairwise see each other."""
    found: list[list[str]] = []

    def extend(clique: set[str], candidates: set[str], excluded: set[str]) -> None:
        if not candidates and not excluded:
            found.append(sorted(clique))
            return
        for agent in sorted(candidates):
            extend(clique | {agent}, candidates & neighbours[agent], excluded & neighbours[agent])
            candidates = candidates - {agent}
            excluded = excluded | {agent}

    extend(set(), set(neighbours), set())
    return sorted(group for group in found if len(group) > 1)


def merged_edges(state: EpistemicState) -> dict[tuple[World, World], list[str]]:
    """Each pair of worlds (self-loops too) with the sorted agents whose relation links them."""
    edges: dict[tuple[World, World], list[str]] = {}
    for agent in sorted(state.model.agents):
        for edge in sorted(state.model.relations[agent]):
            edges.setdefault(edge, []).append(agent)
    return edges


# ---------------------------------------------------------------- DOT


def state_graph(snapshot: Snapshot, hide_observability: bool = False) -> graphviz.Digraph:
    """One epistemic state, captioned with its name and size."""
    graph = _new_graph(snapshot.summary())
    _add_state(graph, snapshot, "", hide_observability)
    return graph


def evolution_graph(snapshots: list[Snapshot], hide_observability: bool = False) -> graphviz.Digraph:
    """s0, s1, … side by side, the action α_n on the arrow from s_(n-1) to s_n (Figure 3)."""
    graph = _new_graph(f"{snapshots[0].name} … {snapshots[-1].name}: each state minimised")
    graph.attr(compound="true")
    for snapshot in snapshots:
        with graph.subgraph(name=f"cluster_{snapshot.name}") as cluster:
            cluster.attr(label=snapshot.summary(), style="rounded", color="gray60")
            _add_state(cluster, snapshot, f"{snapshot.name}_", hide_observability)
    for before, after in pairwise(snapshots):
        # Invisible edges put every world of s_(n-1) left of s_n, so the states stay in one row.
        for world in before.state.model.worlds:
            graph.edge(
                _node_id(f"{before.name}_", world),
                _node_id(f"{after.name}_", after.state.actual),
                style="invis",
            )
        text = f"α{after.index} = {after.action}"
        graph.edge(
            _node_id(f"{before.name}_", before.state.actual),
            _node_id(f"{after.name}_", after.state.actual),
            label=_wrap(text) + (f"\n({after.cause})" if after.cause else ""),
            ltail=f"cluster_{before.name}",
            lhead=f"cluster_{after.name}",
            style="bold",
            color="gray30",
            fontsize="9",
        )
    return graph


def _new_graph(caption: str) -> graphviz.Digraph:
    graph = graphviz.Digraph(engine="dot")
    graph.attr(rankdir="LR", label=caption, labelloc="b", fontname="Helvetica", fontsize="11")
    graph.attr("node", fontname="Helvetica", fontsize="10", margin="0.04")
    graph.attr("edge", fontname="Helvetica", fontsize="10")
    return graph


def _add_state(graph: graphviz.Digraph, snapshot: Snapshot, prefix: str, hide_observability: bool) -> None:
    state = snapshot.state
    for world in state.model.worlds:
        lines = [world_name(world), *label_lines(state.model.labels[world], hide_observability)]
        shape = "doublecircle" if world == state.actual else "circle"
        graph.node(_node_id(prefix, world), label="\n".join(lines), shape=shape)
    for (source, target), agents in merged_edges(state).items():
        graph.edge(_node_id(prefix, source), _node_id(prefix, target), label=", ".join(agents))


def _node_id(prefix: str, world: World) -> str:
    return f"{prefix}{world_name(world)}"


def _wrap(text: str, width: int = 40) -> str:
    """Break a long action after commas so the arrows between states stay narrow."""
    lines, current = [], ""
    for part in text.split(", "):
        candidate = f"{current}, {part}" if current else part
        if current and len(candidate) > width:
            lines.append(current + ",")
            candidate = part
        current = candidate
    return "\n".join([*lines, current])


# ---------------------------------------------------------------- files


class DotMissing(Exception):
    """`dot` is not installed; the DOT text was written to `written` instead."""

    def __init__(self, written: Path) -> None:
        super().__init__(INSTALL_DOT)
        self.written = written


def output_format(path: Path) -> str:
    """The format a file name asks for, or a `TomError` naming the ones there are."""
    try:
        return FORMATS[path.suffix.lower()]
    except KeyError:
        raise TomError(
            f"cannot draw to '{path}': unknown picture format '{path.suffix or '(none)'}'",
            expected=", ".join(sorted(FORMATS)),
            hint="name the output file out.svg, out.png or out.dot",
        ) from None


def write_picture(graph: graphviz.Digraph, path: Path) -> Path:
    """Write SVG/PNG with `dot`, or the DOT text; without `dot`, write DOT and raise `DotMissing`."""
    kind = output_format(path)
    if kind == "dot":
        return _write(path, graph.source.encode("utf-8"))
    try:
        data = graph.pipe(format=kind)
    except graphviz.ExecutableNotFound:
        raise DotMissing(_write(path.with_suffix(".dot"), graph.source.encode("utf-8"))) from None
    return _write(path, data)


def _write(path: Path, data: bytes) -> Path:
    try:
        path.write_bytes(data)
    except OSError as error:
        raise TomError(
            f"cannot write '{path}': {error.strerror}",
            source=str(path),
            hint="check that the folder exists and is writable",
        ) from None
    return path


# ---------------------------------------------------------------- terminal


def state_table(snapshot: Snapshot, hide_observability: bool = False) -> Table:
    """Each world, its true atoms, and for each agent the worlds it considers possible from there."""
    state = snapshot.state
    agents = sorted(state.model.agents)
    table = Table(title=snapshot.summary(), title_justify="left")
    table.add_column("world", style="bold")
    table.add_column("true atoms")
    for agent in agents:
        table.add_column(f"{agent} →", justify="center")
    for world in state.model.worlds:
        name = world_name(world) + (" (actual)" if world == state.actual else "")
        atoms = "\n".join(label_lines(state.model.labels[world], hide_observability)) or "—"
        reach = [", ".join(map(world_name, sorted(state.model.successors(world, a)))) or "—" for a in agents]
        table.add_row(name, atoms, *reach)
    return table
