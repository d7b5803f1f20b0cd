"""Pictures of belief: epistemic states drawn as the paper's Figures 3 and 4 draw them.

A story is replayed on the explicit engine (Definition 3), each state is minimised by
bisimulation contraction, and worlds become nodes labelled with their true atoms (the
actual world a double circle) with one edge per pair of worlds carrying every agent
whose accessibility goes that way.  The same states can be shown as a rich table;
`files` writes them as pictures or (`models_json`) as data, and `why` gives the path of
worlds a question follows, which pictures, tables and data all show.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from contextlib import AbstractContextManager
from dataclasses import dataclass, field, replace
from itertools import pairwise

import graphviz
from rich.table import Table
from rich.text import Text

from tomcli.errors import TomError
from tomcli.interfaces.draw.why import Highlight
from tomcli.logic.actions import Action, ActionSpec, GeneralSpec, PresenceChange
from tomcli.logic.bisimulation import Contraction, contract
from tomcli.logic.engines import BeliefEngine, RankingEngine, create, preferring
from tomcli.logic.formulas import Atom, Sees
from tomcli.logic.models import EpistemicState, Label, World
from tomcli.logic.plausibility import PlausibilityModel
from tomcli.story.session import NO_LIMITS, Limits, Session, refused_past

Ranks = Mapping[tuple[str, World, World], int]  # (agent, from, to) -> rank 1, 2, …


@dataclass(frozen=True)
class Snapshot:
    """State s_n, minimised, and the action (with the story line that caused it) that led to it.

    `agents` are in story order.  On plausibility models `ranks` holds the worlds an agent
    cannot rule out but finds less plausible than its beliefs: (agent, from, to) -> rank.
    `why` is a question whose path of worlds the drawing highlights (`tom draw --why`).
    """

    index: int
    contraction: Contraction
    agents: tuple[str, ...]
    action: str | None = None
    cause: str | None = None
    ranks: Ranks = field(default_factory=dict)
    why: Highlight | None = None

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


def snapshot(
    index: int,
    engine: BeliefEngine,
    agents: Iterable[str],
    action: str | None = None,
    cause: str | None = None,
) -> Snapshot:
    """The engine's state now, minimised; with the ranks below belief if it ranks worlds."""
    if engine.past_bound is not None:
        raise TomError(
            f"the model is too large to draw: {engine.past_bound} (past --max-worlds it is not built)",
            hint="draw the story up to an earlier line with --at",
        )
    contraction = contract(engine.explicit_state())
    ranks = {}
    if isinstance(engine, RankingEngine):
        ranks = lower_ranks(engine.plausibility_model(), contraction)
    return Snapshot(index, contraction, tuple(agents), action, cause, ranks)


def lower_ranks(model: PlausibilityModel, contraction: Contraction) -> dict[tuple[str, World, World], int]:
    """Each agent's less plausible worlds, between the drawn (merged) worlds: the best rank wins,
    and a pair the agent already links by belief (rank 0) gets no second edge."""
    block = contraction.block_of
    ranks: dict[tuple[str, World, World], int] = {}
    for agent, rows in model.rankings.items():
        for world, ranking in enumerate(rows):
            top = min(ranking.values())
            for other, rank in ranking.items():
                key = (agent, block[world], block[other])
                ranks[key] = min(rank - top, ranks.get(key, rank - top))
    return {key: rank for key, rank in ranks.items() if rank > 0}


@dataclass
class Replay:
    """A story told to the explicit engine, remembering which line caused each action.

    Stories that watch secretly or tell each other things move on to the general engine
    (plausibility models, `tomcli.story.sentences.telling`); those are drawn by their belief relation.
    """

    session: Session
    causes: list[str] = field(default_factory=list)

    @classmethod
    def of_lines(cls, source: str, lines: Iterable[tuple[int, str]], limits: Limits = NO_LIMITS) -> Replay:
        """A story file's lines; raises `TomError` (placed) at the first bad one, or at the first
        past `limits` (`--max-worlds`)."""
        return cls(Session(source, preferring("explicit"), limits=limits)).told(lines)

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
        """The state after the last line, as the engine holds it (within the session's `--timeout`)."""
        story = self.session.story
        with self._in_time("merging the worlds of this state"):
            return snapshot(len(story.actions), self.engine, story.world.agents)

    def steps(self) -> list[Snapshot]:
        """s0, s1, …: the initial state and the state after each action, replayed one by one
        (within the session's `--timeout`, all of them)."""
        story = self.session.story
        agents = list(story.world.agents)
        stepper = create(story.engine_name, agents, story.initial_facts)
        stepper.max_worlds = story.max_worlds
        with self._in_time("replaying the story step by step"):
            snapshots = [snapshot(0, stepper, agents)]
            for index, (spec, cause) in enumerate(zip(story.actions, self.causes, strict=True), start=1):
                stepper.apply(spec)
                snapshots.append(snapshot(index, stepper, agents, describe_action(spec, agents), cause))
        return snapshots

    def _in_time(self, what: str) -> AbstractContextManager[None]:
        """A picture's own work bounded by the time a line may take: the model a story builds for
        it can grow with every private event where answering the story's questions did not."""
        hint = "draw an earlier state (--at LINE), raise --timeout, or bound the model with --max-worlds"
        return refused_past(self.session.limits.timeout, what, hint)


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
        if atom.observer != atom.observed and Sees(atom.observed, atom.observer) in seeing:
            mutual.setdefault(str(atom.observer), set()).add(str(atom.observed))
    groups = maximal_cliques(mutual)
    one_way = sorted(str(atom) for atom in seeing if Sees(atom.observed, atom.observer) not in seeing)
    return [" ⇄ ".join(group) for group in groups] + one_way


def maximal_cliques(neighbours: Mapping[str, set[str]]) -> list[list[str]]:
    """The maximal groups (two or more, each sorted) of agents who pairwise see each other.

    Presence is public, so sight usually splits into rooms whose agents all see each other:
    a connected part in which everyone sees everyone is one group, found in linear time.
    Only parts that watching made irregular are searched (Bron–Kerbosch with pivoting).
    """
    found: list[list[str]] = []
    for part in _connected_parts(neighbours):
        if all(len(neighbours[agent]) == len(part) - 1 for agent in part):
            found.append(sorted(part))
        else:
            found.extend(_searched_cliques(neighbours, part))
    return sorted(group for group in found if len(group) > 1)


def _connected_parts(neighbours: Mapping[str, set[str]]) -> Iterator[set[str]]:
    unseen = set(neighbours)
    while unseen:
        part, frontier = set(), [unseen.pop()]
        while frontier:
            agent = frontier.pop()
            part.add(agent)
            frontier.extend(neighbours[agent] & unseen)
            unseen -= neighbours[agent]
        yield part


def _searched_cliques(neighbours: Mapping[str, set[str]], part: set[str]) -> list[list[str]]:
    """Bron–Kerbosch with Tomita's pivot: never branch on a neighbour of the best-connected agent."""
    found: list[list[str]] = []

    def extend(clique: set[str], candidates: set[str], excluded: set[str]) -> None:
        if not candidates and not excluded:
            found.append(sorted(clique))
            return
        pivot = max(candidates | excluded, key=lambda agent: len(candidates & neighbours[agent]))
        for agent in sorted(candidates - neighbours[pivot]):
            extend(clique | {agent}, candidates & neighbours[agent], excluded & neighbours[agent])
            candidates = candidates - {agent}
            excluded = excluded | {agent}

    extend(set(), set(part), set())
    return found


def merged_edges(state: EpistemicState) -> dict[tuple[World, World], list[str]]:
    """Each pair of worlds (self-loops too) with the sorted agents whose relation links them."""
    edges: dict[tuple[World, World], list[str]] = {}
    for agent in sorted(state.model.agents):
        for edge in sorted(state.model.relations[agent]):
            edges.setdefault(edge, []).append(agent)
    return edges


def ranked_edges(ranks: Ranks) -> dict[tuple[World, World, int], list[str]]:
    """The ranks below belief as edges: each (from, to, rank) with the sorted agents who give it."""
    edges: dict[tuple[World, World, int], list[str]] = {}
    for (agent, source, target), rank in sorted(ranks.items()):
        edges.setdefault((source, target, rank), []).append(agent)
    return edges


# ---------------------------------------------------------------- DOT


def state_graph(snapshot: Snapshot, hide_observability: bool = False) -> graphviz.Digraph:
    """One epistemic state, captioned with its name and size (and the question it highlights)."""
    caption = [snapshot.summary(), *(snapshot.why.caption() if snapshot.why else [])]
    graph = _new_graph("\n".join(_wrap(line, 90, between=" ") for line in caption))
    _add_state(graph, snapshot, "", hide_observability)
    return graph


def evolution_graph(snapshots: list[Snapshot], hide_observability: bool = False) -> graphviz.Digraph:
    """s0, s1, … in one row, the action α_n in a box between s_(n-1) and s_n (Figure 3).

    Each action is a node of its own, not an edge label, so its text never lies over a
    state's caption.  Each state has an invisible entry before its worlds and exit after
    them; the arrows run exit → action → entry between neighbouring ranks, so they never
    detour around a state and the states stay on one line instead of drifting downward.
    """
    graph = _new_graph(f"{snapshots[0].name} … {snapshots[-1].name}: each state minimised")
    graph.attr(compound="true")
    for snapshot in snapshots:
        with graph.subgraph(name=f"cluster_{snapshot.name}") as cluster:
            cluster.attr(label=snapshot.summary(), style="rounded", color="gray60")
            _add_state(cluster, snapshot, f"{snapshot.name}_", hide_observability)
            for world in snapshot.state.model.worlds:
                node = _node_id(f"{snapshot.name}_", world)
                cluster.edge(f"{snapshot.name}_entry", node, style="invis", weight="0")
                cluster.edge(node, f"{snapshot.name}_exit", style="invis", weight="0")
            for end in ("entry", "exit"):
                cluster.node(f"{snapshot.name}_{end}", label="", shape="point", style="invis", width="0")
    for before, after in pairwise(snapshots):
        action = f"{after.name}_action"
        text = _wrap(f"α{after.index} = {after.action}") + (f"\n({after.cause})" if after.cause else "")
        graph.node(action, label=text, shape="box", style="rounded,filled", fillcolor="gray96", fontsize="9")
        spine = {"style": "bold", "color": "gray30", "weight": "100"}
        graph.edge(f"{before.name}_exit", action, ltail=f"cluster_{before.name}", **spine)
        graph.edge(action, f"{after.name}_entry", lhead=f"cluster_{after.name}", **spine)
    return graph


def _new_graph(caption: str) -> graphviz.Digraph:
    graph = graphviz.Digraph(engine="dot")
    graph.attr(rankdir="LR", label=caption, labelloc="b", fontname="Helvetica", fontsize="11")
    graph.attr("node", fontname="Helvetica", fontsize="10", margin="0.04")
    graph.attr("edge", fontname="Helvetica", fontsize="10")
    return graph


def _add_state(graph: graphviz.Digraph, snapshot: Snapshot, prefix: str, hide_observability: bool) -> None:
    state, why = snapshot.state, snapshot.why
    for world in state.model.worlds:
        lines = [world_name(world), *label_lines(state.model.labels[world], hide_observability)]
        shape = "doublecircle" if world == state.actual else "circle"
        style = _world_on_path(why, world) if why else {}
        verdict = why.verdict(world) if why else None
        lines += [verdict] if verdict else []
        graph.node(_node_id(prefix, world), label="\n".join(lines), shape=shape, **style)
    for (source, target), agents in merged_edges(state).items():
        steps = why.uses((source, target)) if why else ""
        label = ", ".join(agents) + (f"\n[{steps}]" if steps else "")
        style = PATH_STYLE if steps else {}
        graph.edge(_node_id(prefix, source), _node_id(prefix, target), label=label, **style)
    for (source, target, rank), agents in ranked_edges(snapshot.ranks).items():
        label = ", ".join(f"{agent} {rank}" for agent in agents)
        graph.edge(
            _node_id(prefix, source), _node_id(prefix, target), label=label, style="dashed", color="gray50"
        )


PATH_STYLE = {"color": "#c0392b", "fontcolor": "#c0392b", "penwidth": "2.5"}
HOLDS_FILL, FAILS_FILL = "#d4efdf", "#fadbd8"


def _world_on_path(why: Highlight, world: World) -> dict[str, str]:
    """Bold red for a world the question's chain passes; filled green or pink where it ends."""
    if not why.visits(world):
        return {}
    style = dict(PATH_STYLE)
    if why.verdict(world) is not None:
        style.update(style="filled", fillcolor=HOLDS_FILL if why.holds_at(world) else FAILS_FILL)
    return style


def _node_id(prefix: str, world: World) -> str:
    return f"{prefix}{world_name(world)}"


def _wrap(text: str, width: int = 40, between: str = ", ") -> str:
    """Break a long action after commas (a caption between words) so the picture stays narrow."""
    lines, current = [], ""
    for part in text.split(between):
        candidate = f"{current}{between}{part}" if current else part
        if current and len(candidate) > width:
            lines.append(current + between.rstrip())
            candidate = part
        current = candidate
    return "\n".join([*lines, current])


# ---------------------------------------------------------------- terminal


def state_table(snapshot: Snapshot, hide_observability: bool = False) -> Table:
    """Each world, its true atoms, and for each agent (in story order) the worlds it considers
    possible from there; with a question, when its chain stands at each world and φ where it ends."""
    state, why = snapshot.state, snapshot.why
    agents = snapshot.agents
    caption = Text("\n".join(why.caption())) if why else None  # plain text: a question may hold "[…]"
    table = Table(title=snapshot.summary(), title_justify="left", caption=caption, caption_justify="left")
    table.add_column("world", style="bold")
    table.add_column("true atoms")
    for agent in agents:
        table.add_column(f"{agent} →", justify="center")
    if why:
        table.add_column("why: step (φ)")
    for world in state.model.worlds:
        name = world_name(world) + (" (actual)" if world == state.actual else "")
        atoms = "\n".join(label_lines(state.model.labels[world], hide_observability)) or "—"
        reach = [", ".join(map(world_name, sorted(state.model.successors(world, a)))) or "—" for a in agents]
        path = [_path_cell(why, world)] if why else []
        table.add_row(name, atoms, *reach, *path, style="bold red" if why and why.visits(world) else None)
    return table


def _path_cell(why: Highlight, world: World) -> str:
    """`start, 1: B (φ true)`: when the question's chain stands at the world, and φ if it ends there."""
    verdict = why.verdict(world)
    return (why.visits(world) or "—") + (f" ({verdict})" if verdict else "")
