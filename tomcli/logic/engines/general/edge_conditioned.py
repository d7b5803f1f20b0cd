"""The general engine's updates: edge-conditioned observability (Bolander 2018) on plausibility models.

Definition 3 decides who observes `i:X` once, in the actual world: `{k | s ⊨ k ◁ i} ∪
obs(X)`.  That is right while agents are not mistaken about who sees whom, but not once
an agent watches unnoticed: in the worlds Anne considers, Sally does not see her.  For
the observability atoms a watch sets (`WatchAction`), whether k observes i's action is
therefore decided *in each world* w by w's own `k ◁ i` — the edge condition of
Bolander's edge-conditioned action models; every other observer is decided as in
Definition 3.  (Deciding all of them world by world differs from Definition 3 in stories
with named rooms, where an agent that missed someone's exit wrongly believes two agents
still see each other; keeping Definition 3 there keeps every answer of a story without
watching exactly the paper's, whatever else it uses.)  The worlds carry plausibility
rankings (`plausibility.py`), so that being told something can change an agent's mind.

- `Action` / `PresenceChange`: Definition 3, edge-conditioned on watched pairs; ranks are
  copied.  (`Witnessed`, a narrated fact, has its observers given.)
- `WatchAction`: a change of what its actor sees; if secret only the actor observes it.
- `Tell`: a speaker tells hearers a factual claim, seen but not heard by bystanders.

An agent among `doubters` answers for itself and knows when it did not observe something
(an agent's own point of view, `tomcli.story.mind`): where it does not observe an event, it
still believes that nothing happened, but it considers, less plausibly, that the event did, or
any other change the engine's `imagined` says it might have been (ranked after every world
where nothing did).  Its beliefs are those of the paper's agent;
what it *knows*, truth in every world it considers, is then never false.  An agent among
`all_seeing` observes every event and hears every telling, unseen (no one else's rankings
change), keeping its own mind: the narrator as an agent of the story.  With neither, every
ranking is as before.

(The action types themselves, `WatchAction`, `Tell` and `Claim`, are in `tomcli.logic.actions`.)

With no watching and no telling, the rankings never leave rank 0 and every observer is
Definition 3's: answers equal the core engines' (tests/story/test_secret_watching.py).
The engine that applies these updates is `tomcli.logic.engines.general.engine.GeneralEngine`.
Each update is the engine's `step`-th action: every world it makes records its event
(`tomcli.logic.engines.general.histories`), so an explanation reads off the events on a world's path.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from tomcli.logic.actions import Action, Assignment, Claim, Tell, Witnessed, obs
from tomcli.logic.engines.general.histories import DONE as HAPPENED
from tomcli.logic.engines.general.histories import Said, copies
from tomcli.logic.formulas import IN, Atom, Believes, GroundAtom, Sees
from tomcli.logic.plausibility import PerRanking, PlausibilityModel, Ranking, World, normalised
from tomcli.logic.semantics import holds

DONE, HIDDEN = 2, 3  # copies of a telling: it happened / it happened and a missed change made it true


Watched = frozenset[tuple[str, str]]  # (watcher, watched) pairs: the edge-conditioned ones


@dataclass(frozen=True)
class Minds:
    """The agents of an update with minds of their own: `doubters`, that know when they missed
    something, `all_seeing`, that observe everything unseen, and what a doubter takes an event it
    missed to have possibly been instead (`imagined`)."""

    doubters: frozenset[str] = frozenset()
    all_seeing: frozenset[str] = frozenset()
    imagined: tuple[frozenset[Assignment], ...] = ()


PLAIN = Minds()  # the paper's agents


def sees(model: PlausibilityModel, actual: World, world: World, watched: Watched, k: str, i: str) -> bool:
    """`k ◁ i` as the observers of i's action are decided: in `world` if watched, else in the actual world."""
    return k == i or model.value(world if (k, i) in watched else actual, Sees(k, i))


def seeing(model: PlausibilityModel, actual: World, watched: Watched, i: str) -> list[frozenset[str]]:
    """Per world, the agents k with `sees(…, k, i)` there: only the watched pairs differ between worlds."""
    varying = [k for k in model.agents if (k, i) in watched]
    fixed = frozenset(
        k for k in model.agents if k not in varying and sees(model, actual, actual, watched, k, i)
    )
    if not varying:
        return [fixed] * len(model)
    return [fixed | {k for k in varying if sees(model, actual, w, watched, k, i)} for w in range(len(model))]


def ontic_update(
    model: PlausibilityModel,
    actual: World,
    action: Action,
    watched: Watched,
    secret: bool = False,
    *,
    step: int,
    minds: Minds = PLAIN,
) -> tuple[PlausibilityModel, World]:
    """Definition 3, with the observers among watched pairs decided in each world."""
    extra = obs(action.assignments) | {action.actor}
    worlds = range(len(model))

    def observes(agent: str) -> list[bool]:
        """At each world; only a watched pair's sight differs from world to world."""
        if secret:
            return [agent == action.actor] * len(worlds)
        if agent in extra or (agent, action.actor) not in watched:
            return [agent in extra or sees(model, actual, actual, watched, agent, action.actor)] * len(worlds)
        return [sees(model, actual, w, watched, agent, action.actor) for w in worlds]

    return _product(model, actual, action, observes, step, minds)


def witnessed_update(
    model: PlausibilityModel,
    actual: World,
    event: Witnessed,
    *,
    step: int,
    minds: Minds = PLAIN,
) -> tuple[PlausibilityModel, World]:
    """A narrated change seen by a fixed set of agents (the same in every world)."""
    observes = lambda agent: [agent in event.observers] * len(model)  # noqa: E731
    return _product(model, actual, event, observes, step, minds)


def doubting(
    offsets: tuple[int, ...], possible: Callable[[World], bool] = lambda _world: True
) -> PerRanking[dict[World, int]]:
    """A doubter's row where it missed an event: its worlds where nothing happened first, then
    their copies at each offset (where the event, or another it might have been, happened), all
    equally less plausible, each keeping its order; of those copies, only the `possible` ones."""
    return PerRanking(
        lambda ranking: normalised(
            {
                v + shift: (shift > 0, r)
                for shift in (0, *offsets)
                for v, r in ranking.items()
                if not shift or possible(v + shift)
            }
        )
    )


def one_place(label: frozenset[GroundAtom]) -> bool:
    """Is every object of the label in one container at most?  A doubter that missed a move does
    not consider its put without its removal (a move is the two, Section 6.2)."""
    placed = [atom.args[0] for atom in label if isinstance(atom, Atom) and atom.predicate == IN]
    return len(placed) == len(set(placed))


def _product(
    model: PlausibilityModel,
    actual: World,
    event: Action | Witnessed,
    observes: Callable[[str], list[bool]],
    step: int,
    minds: Minds = PLAIN,
) -> tuple[PlausibilityModel, World]:
    """Copies SKIP (0…n-1) and DONE (n…2n-1); an observer at a DONE world sees it happen
    (`observes(agent)`: whether it does, at each world; an all-seeing agent does everywhere).
    A doubter that does not observe it at a world has the same row at both copies of that world:
    `doubting`.  Where a doubter misses it, each change in `imagined` (what else might have been
    done unseen) makes one more copy, whose observers see that change instead: the doubter
    considers them all, equally plausible, after the worlds where nothing happened."""
    n = len(model)
    doubters, all_seeing = minds.doubters, minds.all_seeing
    observing = {agent: [True] * n if agent in all_seeing else observes(agent) for agent in model.agents}
    if all(all(worlds) for worlds in observing.values()):
        return _public(model, actual, event, step)
    missing = any(not all(observing[agent]) for agent in doubters if agent in observing)
    changes = (event.assignments, *(c for c in minds.imagined if c != event.assignments and missing))
    labels = list(model.labels)
    for change in changes:
        labels += copies(model.labels, step, HAPPENED, change)
    offsets = tuple(n * (1 + i) for i in range(len(changes)))
    shifted = [PerRanking(_shifted(offset)) for offset in offsets]  # a row's copy at each offset
    doubted = doubting(offsets, lambda world: one_place(labels[world]))
    rankings: dict[str, list[dict[World, int]]] = {}
    for agent, per_world in model.rankings.items():
        pairs, doubts = list(zip(observing[agent], per_world, strict=True)), agent in doubters
        rows = [row if sees or not doubts else doubted(row) for sees, row in pairs]
        for shift in shifted:  # rows are shared, never changed in place
            rows += [shift(row) if sees else doubted(row) if doubts else row for sees, row in pairs]
        rankings[agent] = rows
    return PlausibilityModel(labels, rankings).minimal(actual + n)


def _shifted(offset: int) -> Callable[[Ranking], dict[World, int]]:
    """A row moved to the copy of the state that starts at `offset`."""
    return lambda ranking: {v + offset: r for v, r in ranking.items()}


def _public(
    model: PlausibilityModel, actual: World, event: Action | Witnessed, step: int
) -> tuple[PlausibilityModel, World]:
    """`_product` when everyone observes the event in every world: only the DONE copy is reachable,
    and it is the state itself with the event applied to its labels (no rows are copied).

    The state is contracted, so its worlds stay pairwise apart unless the event makes two of
    their labels one; only then is it contracted again.  Either way the worlds are numbered
    as `_product` would number them.
    """
    labels = copies(model.labels, step, HAPPENED, event.assignments)
    relabelled = PlausibilityModel(labels, model.rankings)
    if len(set(labels)) < len(set(model.labels)):
        return relabelled.minimal(actual)
    return relabelled.reachable_part(actual)


def tell_update(
    model: PlausibilityModel,
    actual: World,
    tell: Tell,
    watched: Watched,
    *,
    step: int,
    minds: Minds = PLAIN,
) -> tuple[PlausibilityModel, World]:
    """The telling as described in `Tell`: a SKIP copy, then DONE and HIDDEN copies per claim and
    set.  An all-seeing agent hears it at every world, and keeps its mind (it accepts no claim)."""
    n = len(model)
    sets = tell.acceptance_sets(model.agents)
    seen_by = seeing(model, actual, watched, tell.speaker)
    hearers = [tell.hearers(s) | minds.all_seeing for s in seen_by]
    bystanders = [tell.bystanders(s, h) for s, h in zip(seen_by, hearers, strict=True)]
    claims = [Claim(tell.claim, tell.repair)]
    if any(bystanders):
        claims += [c for c in tell.alternatives if c != claims[0]]
    labels = list(model.labels)
    for claim in claims:
        for accepting in sets:
            labels += copies(model.labels, step, Said(claim.formula, claim.repair, accepting, hidden=False))
            made_true = Said(claim.formula, claim.repair, accepting, hidden=True)
            labels += copies(model.labels, step, made_true, claim.repair)

    def offset(said: int, which: int, accepting: frozenset[str]) -> World:
        """Where the copy of the state for that claim, kind and set of accepting hearers starts."""
        return (1 + 2 * (said * len(sets) + sets.index(accepting)) + (which == HIDDEN)) * n

    sincere = [
        [holds(model, v, c.formula) and holds(model, v, Believes(tell.speaker, c.formula)) for v in range(n)]
        for c in claims
    ]

    made: dict[tuple, dict[World, int]] = {}  # each row once per ranking object and way of making it

    def row(
        agent: str, w: World, ranking: dict[World, int], said: int, which: int, presumed: frozenset[str]
    ) -> dict[World, int]:
        """`agent`'s ranking at that copy of world w (a hearer is in `presumed` iff it accepts)."""
        if agent in bystanders[w]:
            key: tuple = (id(ranking), presumed)  # the same at every copy of w
            if key not in made:
                shifts = [offset(c, DONE, presumed) for c in range(len(claims))]
                made[key] = {v + shift: r for shift in shifts for v, r in ranking.items()}
            return made[key]
        if agent not in hearers[w]:
            return unheard(agent, ranking)
        plain = agent == tell.speaker or agent not in presumed
        done = offset(said, which if agent == tell.speaker else DONE, presumed)
        key = (id(ranking), said, done, plain)
        if key not in made:
            made[key] = (
                {v + done: r for v, r in ranking.items()} if plain else believed(ranking, said, presumed)
            )
        return made[key]

    def believed(ranking: dict[World, int], said: int, presumed: frozenset[str]) -> dict[World, int]:
        """An accepting hearer's ranking: the sincere "said" copies first, then "missed change" ones."""
        done, hidden = offset(said, DONE, presumed), offset(said, HIDDEN, presumed)
        keys = {v + done: (not sincere[said][v], 0, r) for v, r in ranking.items()}
        keys |= {v + hidden: (False, 1, r) for v, r in ranking.items()}
        return normalised(keys)

    doubted = doubting((offset(0, DONE, tell.accepting),))  # a doubter may have missed it said

    def unheard(agent: str, ranking: dict[World, int]) -> dict[World, int]:
        """The row of an agent that does not hear it: kept, or, for a doubter, `doubting`."""
        return doubted(ranking) if agent in minds.doubters else ranking

    involved = frozenset().union(*hearers, *bystanders)  # who hears or sees it said in some world
    rankings: dict[str, list[dict[World, int]]] = {}
    for agent, per_world in model.rankings.items():
        if agent not in involved:  # it keeps its row at every copy of every world
            rankings[agent] = [unheard(agent, row) for row in per_world] * (1 + 2 * len(claims) * len(sets))
            continue
        rows = [unheard(agent, row) if agent not in hearers[w] else row for w, row in enumerate(per_world)]
        for said in range(len(claims)):
            for accepting in sets:
                presumed = tell.presumed(agent, accepting)
                for which in (DONE, HIDDEN):
                    rows += [row(agent, w, mine, said, which, presumed) for w, mine in enumerate(per_world)]
        rankings[agent] = rows
    return PlausibilityModel(labels, rankings).minimal(actual + offset(0, DONE, tell.accepting))
