"""An agent's own point of view: answers as that agent believes them, hedged by what it knows.

The narrator's point of view (the default) takes the story to be true.  An agent's own
(`--as Pepper`, `Tom(as_agent="Pepper")`) answers every question as that agent believes
it: the question is asked under `B_Pepper`, as if it began `Where does Pepper think …`.
The story is told with the agent among the engine's doubters
(`tomcli.logic.engines.general.edge_conditioned`): where it did not observe an event, it
believes that nothing happened, but considers, less plausibly, that the event did, or that it
was anyone's taking any object from its place or putting it anywhere.  So it *knows* (truth in
every world it considers) only what nothing it missed could have changed, and an answer says
which:

    The cube is in box 2.                                  (it knows)
    I think the cube is in box 2, but I did not see what Anne did.   (it only believes)
    I don't know where the cube is.                        (it believes no answer)

Each answer carries `knows`.  Who is in the room is known to everyone (Section 5.1) and
answered as the narrator does; questions the narrator answers from the story's sentences
rather than from beliefs (`Where was …`, `Where did … put …`) are answered so too while the
agent has missed nothing, and refused once it has: it may not have seen them happen.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace
from functools import reduce
from itertools import combinations
from typing import Any, cast

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.actions import GeneralSpec
from tomcli.logic.engines import BeliefEngine, DoubtingEngine
from tomcli.logic.formulas import (
    IN,
    And,
    Atom,
    Believes,
    Formula,
    Implies,
    Not,
    Sees,
    Var,
    in_atom,
    substitute,
    variables,
)
from tomcli.logic.models import EpistemicState
from tomcli.story import english
from tomcli.story.announcements import announce
from tomcli.story.explain.explanation import Explanation, Grounds, Placing
from tomcli.story.handlers import actor_of
from tomcli.story.imagining import acted_by
from tomcli.story.queries import X, whereabouts
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.registry import ask, off_the_model, rests_on
from tomcli.story.story import Story


def not_a_name(name: str) -> str | None:
    """Why `name` cannot be the agent answers are asked of (`--as`), if it cannot: it must be
    written as stories write agents, capitalised (`Pepper`, `Mary-Ann`)."""
    if name[:1].isupper() and name.replace("-", "").replace("'", "").isalnum():
        return None
    return f"{name!r} is not an agent's name: write it capitalised, e.g. 'Pepper'"


def unknown_agent(story: Story, agent: str) -> TomError | None:
    """Why questions cannot be answered as `agent` yet (it is not in the story), if they cannot."""
    if agent in story.world.agents:
        return None
    return TomError(
        f"{agent} is not in the story yet: questions are answered as {agent} believes",
        column=None,
        hint=f"name {agent} first, e.g. '{agent} and Anne are in the room.'",
    )


def ask_as(story: Story, agent: str, question: ast.Question) -> tuple[Answer, tuple[Grounds, ...]]:
    """The agent's own answer to `question`, and what it rests on (for `Why?`)."""
    refused = unknown_agent(story, agent)
    if refused is not None:
        raise refused
    question = _of_itself(story, agent, question)
    if (
        isinstance(question, ast.Knows | ast.KnowsThat)
        and not question.believers
        and story.world.resolve_agent(question.agent) == agent
    ):
        return _knows_itself(story, agent, question)
    if isinstance(question, ast.InRoom):  # everyone observes who is in the room (Section 5.1)
        answer = ask(story, question)
        return replace(answer, knows=True), rests_on(story, question, answer)
    why_not = off_the_model(question)
    if why_not is not None and not story.missed.get(agent):  # it saw every sentence happen
        answer = ask(story, question)
        return replace(answer, knows=True), rests_on(story, question, answer)
    if why_not is not None:
        raise TomError(
            f"asked as {agent}, this is not answered: {why_not}",
            column=None,
            hint=f"ask what {agent} believes, e.g. 'Where is the …?'",
        )
    engine = story.engine
    assert isinstance(engine, DoubtingEngine), "an agent's own story is told on a doubting engine"
    with _believed_by(story, agent):
        answer = ask(story, question)
    claim = _claim(story, answer.formula, answer.value)
    believes = claim is not None and story.holds(Believes(agent, claim))
    knows = believes and claim is not None and engine.knows(agent, _physically(story, claim))
    if knows:
        say = answer.say
    elif believes:
        say = hedged(answer.say, missed(story, agent))
    else:
        say = not_known(story, question)
    rewritten = _asked_of(question, agent)
    grounds: tuple[Grounds, ...] = ()
    formula: Formula = Believes(agent, answer.formula)
    if rewritten is not None:
        own = ask(story, rewritten)
        grounds, formula = rests_on(story, rewritten, own), own.formula
    return replace(answer, formula=formula, say=say, knows=knows), grounds


def _of_itself(story: Story, agent: str, question: ast.Question) -> ast.Question:
    """`Where does Pepper think …` asked of Pepper is `Where is …`: it believes that it believes φ
    exactly when it believes φ (introspection), and says it in the first person."""
    believers = getattr(question, "believers", ())
    if not (believers and story.world.resolve_agent(believers[0]) == agent):
        return question
    return _with_believers(question, believers[1:])


def _knows_itself(
    story: Story, agent: str, question: ast.Knows | ast.KnowsThat
) -> tuple[Answer, tuple[Grounds, ...]]:
    """`Do I know where the cube is?` (or `that it is in box 2`): whether it knows, which it knows
    (it knows what it considers possible); if not, what it believes instead."""
    asked: ast.Question = (
        ast.Where((), question.obj)
        if isinstance(question, ast.Knows)
        else ast.Whether((), question.proposition)
    )
    answer, grounds = ask_as(story, agent, asked)
    knows = bool(answer.knows) and answer.value is not False
    say = "Yes." if knows else f"No. {answer.say}"
    return replace(answer, value=knows, say=say, knows=True), grounds


def own_explanation(story: Story, agent: str, explanation: Explanation, placing: Placing) -> Explanation:
    """An explanation (`Why?`, `--explain`) as the agent itself can give it: the events it saw, and
    the lines where it saw nothing, never what happened on them."""
    missed_lines = {placing(index)[0] for index, _ in story.missed.get(agent, ())}
    if not explanation.because or not missed_lines:
        return explanation
    because, said = [], []
    for event in explanation.because:
        if event.line in missed_lines:
            because.append(replace(event, sentence="", seen=False, reason=f"{agent} did not see it"))
            said.append(f"I did not see what happened on line {event.line}.")
        else:
            because.append(event)
            noted = "" if event.seen else f"; {event.reason}"
            said.append(f'I saw "{event.sentence}" (line {event.line}){noted}.')
    say = " ".join(dict.fromkeys(said))
    return replace(explanation, because=tuple(because), say=say, short=None)


def _asked_of(question: ast.Question, agent: str) -> ast.Question | None:
    """The question with the agent as its first believer (`Where does Pepper think …`), for the
    forms that have believers; None for the others."""
    if not isinstance(
        question,
        ast.Where | ast.Whether | ast.WhatIn | ast.Who | ast.Knows | ast.KnowsThat | ast.KnowsKnowing,
    ):
        return None
    return _with_believers(question, (ast.Name(agent), *question.believers))


def _with_believers(question: ast.Question, believers: tuple[ast.Name, ...]) -> ast.Question:
    """The question with these believers instead of its own."""
    fields = (believers if field == "believers" else getattr(question, field) for field in question.fields)
    return cast(ast.Question, cast(Any, type(question))(*fields))


def _claim(story: Story, formula: Formula, value: object) -> Formula | None:
    """What an answer asserts, as one formula: the formula or its negation for a yes or no; for a
    query, the rows found and, for a query of one variable, that nothing else fits (an answer
    lists them all: `Anne believes the ball is in the box.` says she believes it in no other
    place, so it is known only where that is known too).  A thing is in one place, so where it
    is needs only the place found.  None where the answer asserts nothing one formula says (no
    row of a query of several variables)."""
    if isinstance(value, bool):
        return formula if value else Not(formula)
    assert isinstance(value, tuple)
    free = variables(formula)
    rows = [row if isinstance(row, tuple) else (row,) for row in value]
    found: list[Formula] = [substitute(formula, dict(zip(free, row, strict=True))) for row in rows]
    if len(free) != 1 or (found and _where_it_is(formula)):
        return reduce(And, found) if found else None
    world = story.world
    fits = {row[0] for row in rows}
    names = sorted({*world.containers, *world.objects, *world.agents} - fits)
    others: list[Formula] = [Not(substitute(formula, {free[0]: name})) for name in names]
    return reduce(And, found + others) if found or others else None


def _where_it_is(formula: Formula) -> bool:
    """Is the query where a thing really is (`In(cube, x)`), which has one answer at most?"""
    return (
        isinstance(formula, Atom)
        and formula.predicate == IN
        and not isinstance(formula.args[0], Var)
        and isinstance(formula.args[1], Var)
    )


def _physically(story: Story, claim: Formula) -> Formula:
    """The claim wherever each thing it speaks of is in one container at most, as it really is:
    the agent knows that much of the world, though not every world it considers keeps it (a put
    it saw is made even where it considers that the removal it missed did not happen)."""
    world = story.world
    things = sorted(_placed(claim))
    pairs = list(combinations(sorted(world.containers), 2))
    law: list[Formula] = [Not(And(in_atom(o, a), in_atom(o, b))) for o in things for a, b in pairs]
    return Implies(reduce(And, law), claim) if law else claim


def _placed(formula: Formula) -> set[str]:
    """The things whose place the formula speaks of: the first argument of each of its `In` atoms."""
    placed: set[str] = set()
    stack = [formula]
    while stack:
        current = stack.pop()
        if isinstance(current, Atom):
            if current.predicate == IN and isinstance(current.args[0], str):
                placed.add(current.args[0])
        elif isinstance(current, Believes | Not):
            stack.append(current.operand)
        elif not isinstance(current, Sees):
            stack.extend((current.left, current.right))
    return placed


def missed(story: Story, agent: str) -> str:
    """What the agent did not see, as the clause after "but" (who acted, never what they did)."""
    actors: list[str] = []
    unattributed = False
    world = story.world
    for index, action in story.missed.get(agent, ()):
        written = actor_of(story.statement(index)) if index < story.mark() else None
        actor = acted_by(action) or (world.agents.get(written) if written else None)
        if actor is None:
            unattributed = True
        elif actor not in actors:
            actors.append(actor)
    if not actors:
        return "I did not see everything that happened"
    clause = f"I did not see what {english.listing(actors)} did"
    return clause + (", nor everything else that happened" if unattributed else "")


def hedged(say: str, but: str) -> str:
    """An answer the agent believes but does not know: `I think …, but …`."""
    body = say.rstrip(".")
    if body in ("Yes", "No"):
        return f"I think {'so' if body == 'Yes' else 'not'}, but {but}."
    return f"I think {_lowered(body)}, but {but}."


def _lowered(say: str) -> str:
    """A sentence to go after other words: its first word in lower case, unless it is a name."""
    first, _, rest = say.partition(" ")
    return f"{first.lower()} {rest}" if first in ("The", "Nothing", "Nobody", "At", "If") else say


def not_known(story: Story, question: ast.Question) -> str:
    """What the agent says when it believes no answer to the question."""
    if isinstance(question, ast.Where):
        world = story.world
        believers = [world.resolve_agent(name) for name in question.believers]
        obj = english.the(world.resolve_thing(question.obj))
        if question.looks and believers:
            *outer, searcher = believers
            return f"I don't know where {english.believing(outer)}{searcher} will look for {obj}."
        return f"I don't know where {english.believing(believers)}{obj} is."
    return "I don't know."


@contextmanager
def _believed_by(story: Story, agent: str) -> Iterator[None]:
    """While in the block, the story's engine answers every formula φ as `B_agent φ`."""
    engine = story.engine
    story.engine = _Believed(engine, agent)
    try:
        yield
    finally:
        story.engine = engine


class _Believed:
    """An engine seen through an agent's beliefs: `holds(φ)` is `B_agent φ` (nothing else changes)."""

    def __init__(self, engine: BeliefEngine, agent: str) -> None:
        self._engine = engine
        self._agent = agent
        self.max_worlds = engine.max_worlds
        self.past_bound = engine.past_bound

    def add_agent(self, agent: str) -> None:
        self._engine.add_agent(agent)

    def apply(self, action: GeneralSpec) -> None:
        raise AssertionError("an agent's point of view answers questions; it tells nothing")

    def holds(self, formula: Formula) -> bool:
        return self._engine.holds(Believes(self._agent, formula))

    def constants_at(self, predicate: str, position: int) -> frozenset[str]:
        return self._engine.constants_at(predicate, position)

    def explicit_state(self) -> EpistemicState:
        return self._engine.explicit_state()


def announce_as(story: Story, agent: str, item: ast.Announcing, speaker: str | None = None) -> list[Answer]:
    """Section 6.3 from the agent's beliefs: it tells someone where a thing is when it believes
    them wrong, plainly if it knows it, hedged if it only believes it; it asks when it does not
    know where the thing is itself."""
    refused = unknown_agent(story, agent)
    if refused is not None:
        raise refused
    engine = story.engine
    assert isinstance(engine, DoubtingEngine), "an agent's own story is told on a doubting engine"
    with _believed_by(story, agent):
        said = announce(story, item, speaker)
        if isinstance(item, ast.Intent):
            obj = story.world.resolve_thing(item.obj)
            if not whereabouts(story, obj):
                question = f"Does anyone know where {english.the(obj)} is?"
                return [Answer(Believes(agent, in_atom(obj, X)), (), question, knows=False)]
        # where it believes each thing it would speak of is: said too, so known too if said plainly
        objects = [story.world.resolve_thing(item.obj)] if isinstance(item, ast.Intent) else []
        places = {obj: whereabouts(story, obj) for obj in objects or [_announced(a) for a in said]}
    person = story.world.resolve_agent(
        item.agent if isinstance(item, ast.Reach) else _intent_speaker(item, speaker)
    )
    spoken = []
    for answer in said:
        claim = _claim(story, answer.formula, answer.value)
        obj = objects[0] if objects else _announced(answer)
        where = _claim(story, in_atom(obj, X), places[obj])
        knows = (
            claim is not None
            and where is not None
            and engine.knows(agent, _physically(story, And(claim, where)))
        )
        body = _lowered(answer.say)
        if not knows:  # `I think the cube is …`; `if you are looking for the cube, I think it is …`
            condition, comma, rest = body.partition(", ") if body.startswith("if ") else ("", "", body)
            body = f"{condition}{comma}I think {rest}"
        say = f"{person}, {body}"
        spoken.append(replace(answer, formula=Believes(agent, answer.formula), say=say, knows=knows))
    return spoken


def _announced(answer: Answer) -> str:
    """The object an announcement to someone reaching for a box is about (`announce_reach`'s value)."""
    assert isinstance(answer.value, tuple) and answer.value, "a reach's announcement names its object"
    return str(answer.value[0])


def _intent_speaker(item: ast.Intent, speaker: str | None) -> ast.Name:
    """Who says an intent (`announce` has refused one that names nobody)."""
    name = item.speaker or (ast.Name(speaker) if speaker else None)
    assert name is not None, "announce refuses an intent that names no speaker"
    return name
