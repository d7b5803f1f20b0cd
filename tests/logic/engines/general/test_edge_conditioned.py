"""The general engine's telling update against a literal one: every row of every copy built as
`Tell`'s docstring says, with who sees the speaker decided world by world by `sees`.

`tell_update` decides sight once for the pairs no one watches and copies the rows of an agent
who neither hears nor sees the telling anywhere as they are; the answers (and the numbering of
the worlds) must be those of the literal update.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.logic.test_plausibility import literal_contracted, same_model
from tests.support.examples import examples
from tomcli.logic.actions import Action, Assignment, Claim, Tell
from tomcli.logic.engines.general.edge_conditioned import doubting, one_place, sees, tell_update
from tomcli.logic.formulas import Believes, Not, Sees, in_atom
from tomcli.logic.plausibility import PlausibilityModel, normalised
from tomcli.logic.semantics import holds

AGENTS = ("A", "B", "C", "D")
BOX = in_atom("c", "box")
ATOMS = [BOX, *(Sees(k, i) for k in AGENTS for i in AGENTS if k != i)]
PAIRS = [(k, i) for k in AGENTS for i in AGENTS if k != i]


@st.composite
def sighted_models(draw) -> PlausibilityModel:
    """Contracted models of four agents whose worlds disagree on who sees whom."""
    size = draw(st.integers(1, 3))
    labels = [draw(st.frozensets(st.sampled_from(ATOMS))) for _ in range(size)]
    ranking = st.dictionaries(st.integers(0, size - 1), st.integers(0, 1), min_size=1)
    model = PlausibilityModel(labels, {agent: [draw(ranking) for _ in range(size)] for agent in AGENTS})
    return model.reachable_part(0)[0].contracted(0)[0]


@st.composite
def tellings(draw) -> Tell:
    speaker = draw(st.sampled_from(AGENTS))
    others = [a for a in AGENTS if a != speaker]
    listeners = draw(st.one_of(st.none(), st.frozensets(st.sampled_from(others), min_size=1)))
    positive = draw(st.booleans())
    claim = BOX if positive else Not(BOX)
    repair = frozenset({Assignment(BOX, positive)})
    other = Claim(Not(BOX) if positive else BOX, frozenset({Assignment(BOX, not positive)}))
    return Tell(
        speaker,
        listeners,
        claim,
        repair,
        accepting=draw(st.frozensets(st.sampled_from(others))),
        known=draw(st.one_of(st.none(), st.frozensets(st.sampled_from(PAIRS)))),
        alternatives=draw(st.sampled_from([(), (other,)])),
    )


def literal_tell(model: PlausibilityModel, tell: Tell, watched: frozenset) -> tuple[PlausibilityModel, int]:
    """`Tell`'s update as first written: each agent's row at each copy of each world, sight of
    the speaker decided per world, then the reachable part from the actual "said" copy, contracted."""
    n = len(model)
    sets = tell.acceptance_sets(model.agents)
    speaker = tell.speaker
    seeing = [frozenset(k for k in model.agents if sees(model, 0, w, watched, k, speaker)) for w in range(n)]
    bystanders: list[frozenset[str]] = [frozenset()] * n
    if tell.listeners is None:
        hearers = seeing
    else:
        hearers = [tell.listeners | {speaker}] * n
        bystanders = [s - tell.listeners - {speaker} for s in seeing]
    claims = [Claim(tell.claim, tell.repair)]
    if any(bystanders):
        claims += [c for c in tell.alternatives if c != claims[0]]
    labels = list(model.labels)
    for claim in claims:
        for _ in sets:
            labels += model.labels + [Action(speaker, claim.repair).apply_to(lb) for lb in model.labels]

    def offset(said: int, hidden: bool, accepting: frozenset[str]) -> int:
        return (1 + 2 * (said * len(sets) + sets.index(accepting)) + hidden) * n

    def row(agent: str, w: int, said: int, hidden: bool, presumed: frozenset[str]) -> dict[int, int]:
        ranking = model.rankings[agent][w]
        if agent in bystanders[w]:
            return {v + offset(c, False, presumed): r for c in range(len(claims)) for v, r in ranking.items()}
        if agent not in hearers[w]:
            return ranking
        done = offset(said, hidden and agent == speaker, presumed)
        if agent == speaker or agent not in presumed:
            return {v + done: r for v, r in ranking.items()}
        formula = claims[said].formula
        sincere = {
            v: holds(model, v, formula) and holds(model, v, Believes(tell.speaker, formula)) for v in ranking
        }
        keys = {v + done: (not sincere[v], 0, r) for v, r in ranking.items()}
        keys |= {v + offset(said, True, presumed): (False, 1, r) for v, r in ranking.items()}
        return normalised(keys)

    rankings = {
        agent: [
            *model.rankings[agent],
            *(
                row(agent, w, said, hidden, tell.presumed(agent, accepting))
                for said in range(len(claims))
                for accepting in sets
                for hidden in (False, True)
                for w in range(n)
            ),
        ]
        for agent in model.agents
    }
    product = PlausibilityModel(labels, rankings)
    reachable, at = product.reachable_part(offset(0, False, tell.accepting))
    return literal_contracted(reachable, at)


@settings(max_examples=examples(3))
@given(sighted_models(), tellings(), st.frozensets(st.sampled_from(PAIRS)))
def test_a_telling_is_the_literal_update(model, tell, watched):
    fast, fast_at = tell_update(model, 0, tell, watched, step=0)
    literal, literal_at = literal_tell(model, tell, watched)
    assert fast_at == literal_at and same_model(fast, literal)


def test_a_doubter_s_row_ranks_what_it_missed_after_what_it_believes():
    row = {0: 0, 1: 1}
    assert doubting((2,))(row) == {0: 0, 1: 1, 2: 2, 3: 3}  # nothing happened first, each in order
    assert doubting((2,), lambda world: world != 2)(row) == {0: 0, 1: 1, 3: 2}  # only possible copies
    made = doubting((2,))
    assert made(row) is made(row)  # once per row object, as every row of an update is


def test_an_object_is_in_one_container_at_most():
    assert one_place(frozenset({in_atom("c", "box"), in_atom("d", "box"), Sees("A", "B")}))
    assert not one_place(frozenset({in_atom("c", "box"), in_atom("c", "basket")}))
