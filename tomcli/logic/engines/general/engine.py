"""`GeneralEngine`: every action kind, on plausibility models with edge-conditioned observability.

The updates themselves, and why observers are decided world by world for watched pairs,
are in `tomcli.logic.engines.general.edge_conditioned`.  Without watching and telling its answers equal
the paper's (tests/story/test_secret_watching.py).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from itertools import chain

from tomcli.logic.actions import Action, Assignment, GeneralSpec, PresenceChange, Tell, WatchAction, Witnessed
from tomcli.logic.engines import ModelTooLarge, Together, check_size, sight_facts
from tomcli.logic.engines.general.edge_conditioned import (
    PLAIN,
    Minds,
    Watched,
    ontic_update,
    tell_update,
    witnessed_update,
)
from tomcli.logic.engines.general.histories import DONE, copies
from tomcli.logic.engines.general.regression import Joined, Regression, update_of
from tomcli.logic.formulas import Atom, Formula, GroundAtom, Sees, is_ground
from tomcli.logic.models import EpistemicModel, EpistemicState
from tomcli.logic.plausibility import PlausibilityModel, World
from tomcli.logic.semantics import holds

# Memory goes to the rankings (each agent's, at each world, over the worlds it considers), which
# can grow with the square of the worlds: they get a bound of their own, this many per world.
RANKED_PER_WORLD = 100
# Past the bound on worlds, the regression's formula nodes get this many per world, and at least MIN_NODES.
NODES_PER_WORLD, MIN_NODES = 10, 1_000_000
# and a question this many steps per world (`formula_graph.Budget`), and at least MIN_STEPS: about
# 10 s at the default bound (some 25 million steps a second), where it could go on for minutes.
STEPS_PER_WORLD, MIN_STEPS = 2_000, 50_000_000
Concrete = Action | Witnessed | WatchAction | Tell  # an update, presence changes spelt out (`expand`)
Imagining = Callable[[Action | Witnessed], tuple[frozenset[Assignment], ...]]


class GeneralEngine:
    """A `BeliefEngine` for every action kind.

    An agent named late was, as `add_agent` says, there from the start out of everyone's
    sight.  Replaying the history with it would have it observe exactly the public presence
    changes (it is in their obs(X), Section 5.1) and nothing else, and no one else's beliefs
    would change.  So its one possibility, at every world, is a world `unaware` that everyone
    believes to be the only one: s0 changed by the presence changes so far.  That world is
    kept up to date (its label) and joined to the model when an agent is named, with no replay.

    `steps` counts the actions applied to the model: the worlds each one makes record it by
    that number (`tomcli.logic.engines.general.histories`), which is its index among the story's actions.

    An update that would pass `max_worlds` is not built: from then on the engine keeps the
    model it has and the updates since, and answers by regression (`tomcli.logic.engines.general.regression`);
    `past_bound` says so.  Its model, `steps` and records then stop at the last one built.
    """

    def __init__(self, agents: Iterable[str], facts: Iterable[GroundAtom], together: Together = ()) -> None:
        self.agents: list[str] = list(dict.fromkeys(agents))
        self.facts = frozenset(facts) | frozenset(sight_facts(together))
        self.unaware = self.facts  # s0 changed by the presence changes so far
        self.model = PlausibilityModel.single_world(self.agents, self.facts)
        self.actual: World = 0
        self.watched: Watched = frozenset()
        self.max_worlds: int | None = None
        self.doubters: frozenset[str] = frozenset()  # agents that know when they missed something
        self.all_seeing: frozenset[str] = frozenset()  # agents that observe everything, unseen
        # what else a doubter may take an event it missed to have been (`edge_conditioned._product`)
        self.imagined: Imagining = lambda _event: ()
        self.steps = 0
        self.regression: Regression | None = None
        self.past_bound: ModelTooLarge | None = None
        self._constants: dict[tuple[str, int], frozenset[str]] = {}  # `constants_at`, until the state changes

    def add_agent(self, agent: str) -> None:
        if agent in self.agents:
            return
        self.agents.append(agent)
        self._constants.clear()
        if self.regression is not None:
            self.regression.fresh()
            self.regression.add(Joined(agent, self.unaware))
            return
        model = self.model
        unaware = len(model)
        only = {unaware: 0}
        rankings = {other: [*rows, only] for other, rows in model.rankings.items()}
        rankings[agent] = [only] * (unaware + 1)
        joined = PlausibilityModel([*model.labels, self.unaware], rankings)
        self.model, self.actual = joined.contracted(self.actual)

    def apply(self, action: GeneralSpec) -> None:
        self._constants.clear()
        if self.regression is None:
            try:
                self._check_room(action)
            except ModelTooLarge as passed:
                self.past_bound = passed
                worlds = self.max_worlds or 0
                nodes = max(NODES_PER_WORLD * worlds, MIN_NODES)
                steps = max(STEPS_PER_WORLD * worlds, MIN_STEPS)
                self.regression = Regression(self.model, self.actual, nodes, steps)
        concrete: Concrete
        if isinstance(action, PresenceChange):  # spelt out once, for the update and `unaware`
            expanded = concrete = action.expand(self.agents)
            if action.present:
                (self.unaware,) = copies([self.unaware], self.steps, DONE, expanded.assignments)
        else:
            concrete = action
        if self.regression is not None:
            self._regress(concrete, self.regression)
            return
        self._update(concrete)
        self.steps += 1

    def holds(self, formula: Formula) -> bool:
        if self.regression is not None:
            if isinstance(formula, Atom | Sees) and is_ground(formula):  # reality: no rewriting
                return self.regression.now(formula)
            return self.regression.holds(formula)
        return holds(self.model, self.actual, formula)

    def new_question(self) -> None:
        """`QuestionScoped`: past the bound, a question starts from the updates' own formulas."""
        if self.regression is not None:
            self.regression.fresh()

    def believes_given(self, agent: str, condition: Formula, formula: Formula) -> bool:
        """`B_a^ψ φ` at the actual world."""
        if self.regression is not None:
            return self.regression.believes_given(agent, condition, formula)
        return self.model.believes_given(self.actual, agent, condition, formula)

    def knows(self, agent: str, formula: Formula) -> bool:
        """`K_a φ` at the actual world: φ holds in every world the agent cannot rule out, however
        implausible (its hard information).  Past the bound, never: an answer is then hedged."""
        if self.regression is not None:
            return False
        model = self.model
        return all(holds(model, world, formula) for world in model.considers(self.actual, agent))

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        """(Regressing: also those of every atom an update since may make true.)  Kept until the
        state changes: a question asks it once per formula it tries."""
        key = (predicate, position)
        known = self._constants.get(key)
        if known is not None:
            return known
        labels: Iterable[Iterable[GroundAtom]] = self.model.labels
        if self.regression is not None:
            labels = chain(labels, [self.regression.made_true])
        known = self._constants[key] = frozenset(
            atom.args[position]
            for label in labels
            for atom in label
            if isinstance(atom, Atom) and atom.predicate == predicate and position < len(atom.args)
        )
        return known

    def plausibility_model(self) -> PlausibilityModel:
        return self.model

    def explicit_state(self) -> EpistemicState:
        """The plausibility model by its belief relation: `B_i` quantifies over i's most
        plausible worlds (`PlausibilityModel.successors`), so those are i's edges."""
        model = self.model
        worlds = tuple(range(len(model)))
        relations = {
            agent: frozenset((w, v) for w in worlds for v in model.successors(w, agent))
            for agent in model.agents
        }
        return EpistemicState(EpistemicModel(worlds, relations, dict(enumerate(model.labels))), self.actual)

    def _check_room(self, action: GeneralSpec) -> None:
        """Refuse (`ModelTooLarge`) an update whose rankings could pass the bound, before it is made.

        A telling builds a SKIP copy of each world, and a DONE and a HIDDEN copy per claim (at
        most the claim and its alternatives) and acceptance set; its rankings are at most twice
        as many times the present ones.  Another update builds a SKIP and a DONE copy."""
        if self.max_worlds is None:
            return
        ranked = sum(len(ranking) for rows in self.model.rankings.values() for ranking in rows)
        copies = 2  # per world
        if isinstance(action, Tell):
            copies = 1 + 2 * (1 + len(action.alternatives)) * len(action.acceptance_sets(self.agents))
        check_size(copies * len(self.model), self.max_worlds)
        check_size(2 * copies * ranked, RANKED_PER_WORLD * self.max_worlds, "entries in the agents' rankings")

    def _regress(self, spec: Concrete, regression: Regression) -> None:
        """Keep the update as reduction axioms (the watched pairs as `_update` would have them)."""
        if isinstance(spec, WatchAction):
            self.watched |= _watched_by(spec)
        regression.fresh()
        regression.add(update_of(regression.nodes, spec, self.agents, self.watched, regression.now))

    def _update(self, spec: Concrete) -> None:
        minds = self._minds(spec)
        if isinstance(spec, Tell):
            self.model, self.actual = tell_update(
                self.model, self.actual, spec, self.watched, step=self.steps, minds=minds
            )
        elif isinstance(spec, WatchAction):
            self.watched |= _watched_by(spec)
            self.model, self.actual = ontic_update(
                self.model, self.actual, spec.action, self.watched, spec.secret, step=self.steps, minds=minds
            )
        elif isinstance(spec, Witnessed):
            self.model, self.actual = witnessed_update(
                self.model, self.actual, spec, step=self.steps, minds=minds
            )
        else:
            self.model, self.actual = ontic_update(
                self.model, self.actual, spec, self.watched, step=self.steps, minds=minds
            )

    def _minds(self, spec: Concrete) -> Minds:
        """The doubters and all-seeing agents of the update, with what a doubter imagines instead."""
        if not (self.doubters or self.all_seeing):
            return PLAIN
        imagined = self.imagined(spec) if self.doubters and isinstance(spec, Action | Witnessed) else ()
        return Minds(self.doubters, self.all_seeing, imagined)


def _watched_by(watch: WatchAction) -> Watched:
    """The pairs whose sight a watch sets: from then on edge conditions."""
    return frozenset(
        (a.atom.observer, a.atom.observed) for a in watch.action.assignments if isinstance(a.atom, Sees)
    )
