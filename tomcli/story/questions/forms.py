"""The question forms: each one's model query (Definition 4), its answer and what the answer rests on.

Example 4 of the paper: "Where is c?" is `In(c, x)`, "Where does i believe c is?" is
`B_i In(c, x)`, and belief iterates to any depth.  Each form resolves the names its question
uses, builds its formula and runs it on the story's engine (`tomcli.story.queries`);
`tomcli.story.english` says the result, and `tomcli.story.explain` what it rests on.  Each form
registers in `tomcli.story.questions.registry`, in the order the hint of a `Why?` lists them.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import reduce
from typing import cast

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic.formulas import (
    And,
    Atom,
    Believes,
    Formula,
    Not,
    Sees,
    believes_chain,
    in_atom,
    map_terms,
    split_beliefs,
    substitute,
    terms,
    variables,
)
from tomcli.story import checks, english
from tomcli.story.explain.explanation import (
    Because,
    Clock,
    Explanation,
    Grounds,
    Placing,
    Target,
    sentence_of,
    target_of,
)
from tomcli.story.explain.grounds import FirstPlace, Headed, KnowsThat, KnowsWhere, Presence, Sight, Unplaced
from tomcli.story.explain.words import event_words
from tomcli.story.handlers import actor_of, placed_by, witnessed_of
from tomcli.story.queries import X, Y, knows_where, present_query, query, solutions
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.registry import answers, explains, rests_on
from tomcli.story.questions.why import explain_all
from tomcli.story.story import Story


def _believed(story: Story, _question: ast.Question, answer: Answer) -> tuple[Grounds, ...]:
    """An answer of one formula: who sees whom, or the belief `B_… [¬]In(o, c)` it asks (a found
    place filled in); nothing for other formulas."""
    if isinstance(answer.formula, Sees) and isinstance(answer.value, bool):
        return (Sight(answer.formula, answer.value, answer.formula),)
    target = target_of(answer.formula, answer.value)
    return (target,) if target else ()


# ---------------------------------------------------------------------- where things are


@answers(ast.Where)
def where(story: Story, q: ast.Where) -> Answer:
    """`B_… In(c, x)`; with no place found, whether the chain believes c is in no container."""
    believers = _believers(story, q.believers)
    obj = story.world.resolve_thing(q.obj)
    formula = believes_chain(believers, in_atom(obj, X))
    room = _room_of_container(story, obj)
    if room is not None:  # `The van is in the park.` with a room `park`: the room it stands in
        say = english.where(
            believers, obj, (room,), story.world.containers, looks=q.looks and bool(believers)
        )
        return Answer(formula, (room,), say)
    places = solutions(story, formula)
    looks = q.looks and bool(believers)
    sure = bool(places) or not believers or _believes_in_none(story, believers, obj)
    say = english.where(
        believers, obj, places, story.world.containers, looks=looks, sure=sure, at=story.world.at
    )
    return Answer(formula, places, say)


def _room_of_container(story: Story, name: str) -> str | None:
    """The room a container (never an object) was placed in: containers do not move, and where the
    story placed one is common ground (`The van is in the park.`, `The box is in the kitchen.`)."""
    world = story.world
    if name in world.objects or name not in world.containers:
        return None
    return world.rooms.container_room.get(name)


@explains(ast.Where, "where something is or where someone thinks it is")
def _where_rests_on(story: Story, q: ast.Where, answer: Answer) -> tuple[Grounds, ...]:
    """The belief in the place found; with none, the places the chain does not rule out, or those
    it does; nothing for a container's room (read off the story, not the model)."""
    if _room_of_container(story, story.world.resolve_thing(q.obj)) is not None:
        return ()
    if answer.value:
        return _believed(story, q, answer)
    believers = _believers(story, q.believers)
    return (Unplaced(answer.formula, believers, story.world.resolve_thing(q.obj)),)


def each_asked(q: ast.WhereEach) -> list[ast.Where]:
    """The question of `WhereEach` as each agent of its group is asked it (as its first believer)."""
    return [ast.Where((agent, *q.question.believers), q.question.obj, q.question.looks) for agent in q.group]


@answers(ast.WhereEach)
def where_each(story: Story, q: ast.WhereEach) -> Answer:
    """`B_x B_… In(c, y)` for x among the group: each agent's answer, said in turn."""
    answered = [where(story, each) for each in each_asked(q)]
    group = [story.world.resolve_agent(agent) for agent in q.group]
    rows = tuple(
        (agent, place)
        for agent, answer in zip(group, answered, strict=True)
        for place in cast(tuple[str, ...], answer.value)  # a `Where`'s answer: containers
    )
    believers = _believers(story, q.question.believers)
    formula = believes_chain((X, *believers), in_atom(story.world.resolve_thing(q.question.obj), Y))
    return Answer(formula, rows, " ".join(answer.say for answer in answered), tuple(answered))


@explains(ast.WhereEach, "where each of several thinks it is")
def _where_each_rests_on(story: Story, q: ast.WhereEach, answer: Answer) -> tuple[Grounds, ...]:
    """Each agent's answer, explained in turn."""
    return tuple(
        ground
        for each, part in zip(each_asked(q), answer.parts, strict=True)
        for ground in rests_on(story, each, part)
    )


def _believes_in_none(story: Story, believers: tuple[str, ...], obj: str) -> bool:
    """Does the chain believe the object is in no container (rather than have no definite belief)?"""
    nowhere: list[Formula] = [Not(in_atom(obj, x)) for x in sorted(story.world.containers)]
    return not nowhere or story.engine.holds(believes_chain(believers, reduce(And, nowhere)))


@answers(
    ast.WhereWas,
    off_the_model="'Where was …' is answered from the first state that placed the object, not from this one",
)
def _where_was(story: Story, q: ast.WhereWas) -> Answer:
    """Memory: `In(c, x)` in the first state of the story's history that placed c."""
    obj = story.world.resolve_thing(q.obj)
    first = story.world.first_location.get(obj)
    return Answer(in_atom(obj, X), (first,) if first else (), english.where_was(obj, first, story.world.at))


@explains(ast.WhereWas, "where it was at the beginning")
def _where_was_rests_on(story: Story, q: ast.WhereWas, answer: Answer) -> tuple[Grounds, ...]:
    """The first sentence of the history that placed it there."""
    first = answer.value[0] if isinstance(answer.value, tuple) and answer.value else None
    if not isinstance(first, str):
        return ()
    return (FirstPlace(answer.formula, story.world.resolve_thing(q.obj), first),)


def last_put(
    story: Story, agent: str | None, obj: str, into: str | None = None
) -> tuple[int, ast.Statement, str] | None:
    """The agent's (anyone's, with None) last put of the object (into `into`, if given: a put, hiding
    or move, as a sentence kind registers what it places and who acts; a put back, by the place its
    action put it): the index of its sentence, the sentence or its part, and the container."""
    world = story.world
    for index in reversed(range(story.mark())):
        statement = story.statement(index)
        if isinstance(statement, ast.Observed):
            statement = statement.action
        for told in reversed(statement.statements if isinstance(statement, ast.Together) else (statement,)):
            placed, actor = placed_by(told), actor_of(told)
            if actor is None or agent not in (None, world.agents.get(actor)):
                continue
            if placed is None:  # a put back names no container: its one action does
                container = _put_by_actions(story, index, obj) if told is statement else None
            elif world.things.get(placed[0].text) == obj:
                container = world.things.get(placed[1].text)
            else:
                container = None
            if container is not None and into in (None, container):
                return index, told, container
    return None


def _put_by_actions(story: Story, index: int, obj: str) -> str | None:
    """The container the actions of the `index`-th sentence put the object in, if they put it in one."""
    for action in story.told(index).actions:
        for assignment in getattr(action, "assignments", ()):
            atom = assignment.atom
            if assignment.positive and isinstance(atom, Atom) and len(atom.args) == 2 and atom.args[0] == obj:
                return str(atom.args[1])
    return None


@answers(
    ast.WherePut,
    off_the_model="'Where did … put …' is answered from the story's sentences, "
    "not from the worlds of the model",
)
def _where_put(story: Story, q: ast.WherePut) -> Answer:
    """Memory: `In(c, x)` for the container of the agent's last put of c, as its sentence said it."""
    agent, obj = story.world.resolve_agent(q.agent), story.world.resolve_thing(q.obj)
    found = last_put(story, agent, obj)
    if found is None:
        return Answer(in_atom(obj, X), (), _put_nowhere(agent, obj))
    _index, told, container = found
    _subject, _base, done = event_words(told, in_atom(obj, container), "")
    return Answer(in_atom(obj, X), (container,), f"{english.capitalise(done)}.")


@answers(
    ast.WhoPut,
    off_the_model="'Who put …' is answered from the story's sentences, not from the worlds of the model",
)
def _who_put(story: Story, q: ast.WhoPut) -> Answer:
    """Memory: the agent of the story's last put of c (in b, if the question names it)."""
    world = story.world
    obj = world.resolve_thing(q.obj)
    container = world.resolve_thing(q.container) if q.container is not None else None
    found = last_put(story, None, obj, container)
    formula = in_atom(obj, container or X)
    if found is None:
        return Answer(formula, (), _nobody_put(obj, container))
    _index, told, placed = found
    _subject, _base, done = event_words(told, in_atom(obj, placed), "")
    actor = world.agents.get(actor_of(told) or "")
    return Answer(formula, (actor,) if actor else (), f"{english.capitalise(done)}.")


def _nobody_put(obj: str, container: str | None) -> str:
    return f"Nobody put {english.the(obj)}{f' in {english.the(container)}' if container else ''}."


@explains(ast.WhoPut, "who put it somewhere")
def _who_put_rests_on(story: Story, q: ast.WhoPut, answer: Answer) -> tuple[Grounds, ...]:
    """The sentence of that put."""
    world = story.world
    into = world.resolve_thing(q.container) if q.container is not None else None
    return (LastPut(answer.formula, None, world.resolve_thing(q.obj), into),)


@answers(
    ast.WhoHas,
    off_the_model="'Who has …' is answered from the story's sentences, not from the worlds of the model",
)
def _who_has(story: Story, q: ast.WhoHas) -> Answer:
    """Memory: the last sentence about the object says who has it: a take with no put since, or
    `Sally has a marble.`; a sentence that puts it somewhere says no one does."""
    world = story.world
    obj = world.things.get(q.obj.text) or q.obj.text  # `Sally has a marble.` names it for no one else
    found = _holding(story, obj)
    holder = None if found is None else found[2]
    formula = in_atom(obj, X)
    if holder is None:
        world.resolve_thing(q.obj)  # a name no sentence told is refused, with the closest one
        return Answer(formula, (), f"Nobody has {english.the(obj)}.")
    return Answer(formula, (holder,), f"{holder} has {english.the(obj)}.")


def _holding(story: Story, obj: str) -> tuple[int, ast.Statement, str | None] | None:
    """The story's last sentence (or part) that says who has the object: the index of its sentence,
    the part, and who has it (a take, `Sally has a marble.`; None for a sentence that puts it somewhere)."""
    world = story.world
    for index in reversed(range(story.mark())):
        statement = story.statement(index)
        for told in reversed(statement.statements if isinstance(statement, ast.Together) else (statement,)):
            if isinstance(told, ast.Aside):
                pairs = zip(told.mentioned_agents, told.mentioned_things, strict=False)
                owner = next(
                    (a for a, thing in pairs if (world.things.get(thing.text) or thing.text) == obj), None
                )
                if told.kind == "possession" and owner is not None:
                    return index, told, world.agents.get(owner.text)
            elif isinstance(told, ast.Remove) and world.things.get(told.obj.text) == obj:
                return index, told, world.agents.get(told.agent.text)
            elif _put_by_actions(story, index, obj) is not None:
                return index, statement, None
    return None


@explains(ast.WhoHas, "who has it")
def _who_has_rests_on(story: Story, q: ast.WhoHas, answer: Answer) -> tuple[Grounds, ...]:
    """The story's last sentence that says who has the object."""
    return (Holding(answer.formula, story.world.things.get(q.obj.text) or q.obj.text),)


@dataclass(frozen=True)
class Holding:
    """`Who has the marble?`: the last sentence that gave it to someone (a take, `Sally has a
    marble.`) or put it somewhere, so that no one has it."""

    formula: Formula
    obj: str

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        found = _holding(story, self.obj)
        if found is None:
            return Explanation(self, (), f"No sentence gave {english.the(self.obj)} to anyone.", holds=True)
        index, told, holder = found
        line, sentence = sentence_of(told, placing(index))
        if isinstance(told, ast.Aside):  # `Sally has a marble.`: said as the story said it
            done = sentence.rstrip(".")
        else:
            container = _put_by_actions(story, index, self.obj) or self.obj
            done = event_words(told, in_atom(self.obj, container), sentence)[2]
        said = english.capitalise(done)
        reason = "it put it somewhere" if holder is None else f"{holder} had it from then on"
        because = Because(line, sentence, True, reason)
        return Explanation(self, (because,), f"{said} (line {line}).", short=f"{said}.", holds=True)


@answers(
    ast.WhoSaw,
    off_the_model="'Who saw …' is answered from the story's sentences and who saw whom then, "
    "not from the worlds of the model",
)
def _who_saw(story: Story, q: ast.WhoSaw) -> Answer:
    """Memory: the observers of the story's last such action, in the state before it (Definition 3:
    the actor and whoever saw the actor; a witness sentence names them, a hiding has none but the actor)."""
    world = story.world
    asked = q.action
    actor, obj = world.resolve_agent(asked.agent), world.resolve_thing(asked.obj)
    found = _last_such(story, asked, actor, obj)
    formula = Sees(X, actor)
    if found is None:
        into = placed_by(asked)
        _subject, asked_words, _done = event_words(asked, in_atom(obj, into[1].text if into else obj), "")
        raise TomError(
            f"the story does not tell that {asked_words}",
            column=None,
            expected="an action the story told",
            hint=f"ask of a sentence the story told, e.g. 'Where did {actor} put {english.the(obj)}?'",
        )
    index, told = found
    agents = tuple(sorted(_observers(story, index, actor)[0]))
    _subject, base, _done = event_words(told, _atom_of(story, told, obj), "")
    return Answer(formula, agents, f"{english.listing(agents)} saw {base}.")


def _observers(story: Story, index: int, actor: str) -> tuple[set[str], set[str] | None]:
    """Who observed the actor's action at the `index`-th sentence (Definition 3: the actor and whoever
    saw the actor, in the state before it; a witness sentence says who did), and whom that sentence
    names as witnesses (None: it names none)."""
    world = story.world
    before = story.before(index)
    seeing = {k for k in before.world.agents if k != actor and before.holds(Sees(k, actor))}
    witnessed = witnessed_of(story.statement(index))
    if witnessed is None:
        return {actor} | seeing, None
    named = {world.resolve_agent(name) for name in witnessed[0]}
    return ({actor} | named if witnessed[1] else ({actor} | seeing) - named), named


def _atom_of(story: Story, told: ast.Statement, obj: str) -> Atom[str]:
    """`In(obj, c)` for the container the sentence placed it in (the object itself, if none)."""
    container = placed_by(told)
    return in_atom(obj, story.world.resolve_thing(container[1]) if container else obj)


def _last_such(
    story: Story, asked: ast.Put | ast.Hide | ast.Remove | ast.Move, actor: str, obj: str
) -> tuple[int, ast.Statement] | None:
    """The story's last sentence (or part) of the asked kind, by that agent, of that object (and into
    the container the question names, if any)."""
    world = story.world
    into = placed_by(asked)
    for index in reversed(range(story.mark())):
        statement = story.statement(index)
        if isinstance(statement, ast.Observed):
            statement = statement.action
        for told in reversed(statement.statements if isinstance(statement, ast.Together) else (statement,)):
            if type(told) is not type(asked) or not isinstance(
                told, ast.Put | ast.Hide | ast.Remove | ast.Move
            ):
                continue
            if world.agents.get(told.agent.text) != actor or world.things.get(told.obj.text) != obj:
                continue
            placed = placed_by(told)
            if into is None or (
                placed is not None and world.things.get(placed[1].text) == world.things.get(into[1].text)
            ):
                return index, told
    return None


@explains(ast.WhoSaw, "who saw something done")
def _who_saw_rests_on(story: Story, q: ast.WhoSaw, answer: Answer) -> tuple[Grounds, ...]:
    """The action, then for each other agent why they saw the actor then, or did not."""
    world = story.world
    actor = world.resolve_agent(q.action.agent)
    return (SeenDoing(answer.formula, q.action, actor, world.resolve_thing(q.action.obj)),)


@dataclass(frozen=True)
class SeenDoing:
    """`Who saw Anne move the marble?`: her last such action, then each other agent in turn: named
    by a witness sentence, or whether they saw Anne then, and the last sentence that decided it."""

    formula: Formula
    asked: ast.Put | ast.Hide | ast.Remove | ast.Move
    actor: str
    obj: str

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        found = _last_such(story, self.asked, self.actor, self.obj)
        if found is None:  # the answer refused it; a story rolled back since may have lost it
            return Explanation(self, (), "The story does not tell it.", holds=True)
        index, told = found
        line, sentence = sentence_of(told, placing(index))
        done = english.capitalise(event_words(told, _atom_of(story, told, self.obj), sentence)[2])
        observers, named = _observers(story, index, self.actor)
        before = story.before(index)
        parts: list[tuple[str, Grounds]] = []
        witnesses: list[str] = []
        for agent in (k for k in before.world.agents if k != self.actor):
            saw = agent in observers
            if named is not None and agent in named:
                witnesses.append(f"{agent} saw it" if saw else f"{agent} did not")
                continue
            sight = Sees(agent, self.actor)
            parts.append((f"{agent} saw it" if saw else f"{agent} did not", Sight(sight, saw, sight)))
        seen = Headed(self.formula, True, tuple(parts)).explained(before, placing, times)
        said, short = [f"{done} (line {line})."], [f"{done}."]
        if witnesses:
            said.append(f"{english.capitalise(english.listing(witnesses))}, as line {line} says.")
            short.append(f"{english.capitalise(english.listing(witnesses))}, as the story says.")
        because = (Because(line, sentence, True, "it was the last such action"), *seen.because)
        said_all, short_all = (
            " ".join([*words, seen_words]).strip()
            for words, seen_words in ((said, seen.say), (short, seen.spoken))
        )
        return Explanation(self, because, said_all, short=short_all, holds=True)


@answers(ast.LookingIn)
def _looking_in(story: Story, q: ast.LookingIn) -> Answer:
    """`Which box will Sally look in?`: `Where will Sally look for c?` for the story's one object."""
    objects = sorted(story.world.objects)
    if len(objects) != 1:
        candidates = f": {english.listing(objects)}" if objects else ""
        raise TomError(
            f"the question does not say what {q.agent.text} will look for, and the story has "
            f"{len(objects)} objects{candidates}",
            column=None,
            expected="'… look in for the marble?'",
            hint=f"name it: 'Which box will {q.agent.text} look in for the {(objects or ['marble'])[0]}?'",
        )
    return where(story, _looked_for(story, q))


def _looked_for(story: Story, q: ast.LookingIn) -> ast.Where:
    """`Where will Sally look for c?`, c the story's one object (`_looking_in` refuses any other story)."""
    (obj,) = story.world.objects
    return ast.Where((*q.believers, q.agent), ast.Name(obj), looks=True)


@explains(ast.LookingIn, "which container someone will look in")
def _looking_in_rests_on(story: Story, q: ast.LookingIn, answer: Answer) -> tuple[Grounds, ...]:
    return rests_on(story, _looked_for(story, q), answer)


@answers(
    ast.WhereBefore,
    off_the_model="'Where was … before …' is answered from the state before that sentence, not from this one",
)
def _where_before(story: Story, q: ast.WhereBefore) -> Answer:
    """Memory: `In(c, x)` in reality just before the agent's last put or move of c."""
    agent, obj = story.world.resolve_agent(q.agent), story.world.resolve_thing(q.obj)
    found = last_put(story, agent, obj)
    if found is None:
        return Answer(in_atom(obj, X), (), _put_nowhere(agent, obj))
    index, told, container = found
    past = story.before(index)
    places = cast(tuple[str, ...], where(past, _reality(obj)).value) if obj in past.world.objects else ()
    _subject, _base, done = event_words(told, in_atom(obj, container), "")
    inside = f"in {english.the(places[0])}" if places else "not in any container"
    return Answer(in_atom(obj, X), places, f"Before {done}, it was {inside}.")


def _reality(obj: str) -> ast.Where:
    return ast.Where((), ast.Name(obj))


@explains(ast.WhereBefore, "where it was before someone moved it")
def _where_before_rests_on(story: Story, q: ast.WhereBefore, answer: Answer) -> tuple[Grounds, ...]:
    world = story.world
    return (PlaceBefore(answer.formula, world.resolve_agent(q.agent), world.resolve_thing(q.obj)),)


@dataclass(frozen=True)
class PlaceBefore:
    """`Where was the pear before Mira moved it?`: where it was, explained in the story as it stood
    before her last put of it (or that she put it nowhere, or that it was not yet in the story)."""

    formula: Formula
    agent: str
    obj: str

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        found = last_put(story, self.agent, self.obj)
        if found is None:
            return Explanation(self, (), _put_nowhere(self.agent, self.obj), holds=True)
        index, told, _container = found
        past = story.before(index)
        if self.obj not in past.world.objects:
            line, _sentence = sentence_of(told, placing(index))
            said = f"The story had not placed {english.the(self.obj)} before line {line}."
            return Explanation(self, (), said, holds=True)
        asked = _reality(self.obj)
        explained = explain_all(past, _where_rests_on(past, asked, where(past, asked)), placing, times)
        return replace(explained, target=self, holds=True)  # a memory: true of the story as it stood


def _put_nowhere(agent: str, obj: str) -> str:
    return f"{agent} did not put {english.the(obj)} anywhere."


@explains(ast.WherePut, "where someone put it")
def _where_put_rests_on(story: Story, q: ast.WherePut, answer: Answer) -> tuple[Grounds, ...]:
    """The sentence of that put."""
    world = story.world
    return (LastPut(answer.formula, world.resolve_agent(q.agent), world.resolve_thing(q.obj)),)


@dataclass(frozen=True)
class LastPut:
    """`Where did Sally put the marble?`: the sentence of her last put of it, if she put it anywhere;
    `Who put the marble [in the box]?` (no agent): the last put of it by anyone (into that container)."""

    formula: Formula
    agent: str | None
    obj: str
    into: str | None = None

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        found = last_put(story, self.agent, self.obj, self.into)
        if found is None:
            nowhere = _put_nowhere(self.agent, self.obj) if self.agent else _nobody_put(self.obj, self.into)
            return Explanation(self, (), nowhere, holds=True)
        index, told, container = found
        line, sentence = sentence_of(told, placing(index))
        _subject, _base, done = event_words(told, in_atom(self.obj, container), sentence)
        said = english.capitalise(done)
        because = Because(line, sentence, True, "it was the last put")
        return Explanation(self, (because,), f"{said} (line {line}).", short=f"{said}.", holds=True)


@answers(ast.WhatIn)
def _what_in(story: Story, q: ast.WhatIn) -> Answer:
    believers = _believers(story, q.believers)
    container = story.world.resolve_thing(q.container)
    formula = believes_chain(believers, in_atom(X, container))
    objects = solutions(story, formula)
    return Answer(formula, objects, english.what_in(believers, container, objects, story.world.at))


explains(ast.WhatIn, "what is in a container")(_believed)


# ---------------------------------------------------------------------- beliefs


@answers(ast.Whether)
def _whether(story: Story, q: ast.Whether) -> Answer:
    formula = believes_chain(_believers(story, q.believers), _proposition(story, q.proposition))
    value = story.engine.holds(formula)
    return Answer(formula, value, english.yes_no(value))


explains(ast.Whether, "whether someone believes it is somewhere, or sees someone")(_believed)


@answers(ast.Who)
def _who(story: Story, q: ast.Who) -> Answer:
    """`B_x B_… p`: the unknown is the first believer, so it ranges over agents only."""
    believers = _believers(story, q.believers)
    proposition = _proposition(story, q.proposition)
    formula = believes_chain((X, *believers), proposition)
    agents = tuple(sorted(a for (a,) in query(story, formula, ())))
    return Answer(formula, agents, english.who(believers, proposition, agents))


@explains(ast.Who, "who believes it is somewhere")
def _who_rests_on(story: Story, _q: ast.Who, answer: Answer) -> tuple[Grounds, ...]:
    """`Who believes p?`: B_i p for each agent i, said in turn (Definition 4 asks each)."""
    agents, inner = split_beliefs(answer.formula)
    found = target_of(inner, None)
    if found is None or not isinstance(answer.value, tuple):
        return ()
    chain = tuple(str(agent) for agent in agents[1:])
    believing = frozenset(answer.value)  # (a tuple: asking it of each agent would cost the agents squared)
    parts = tuple(
        (
            f"{agent} believes it" if agent in believing else f"{agent} does not",
            Target((agent, *chain), found.atom, found.negated),
        )
        for agent in story.world.agents
    )
    return (Headed(answer.formula, True, parts),)


# ---------------------------------------------------------------------- knowledge


@answers(ast.Knows)
def _knows(story: Story, q: ast.Knows) -> Answer:
    """`Does [B believe that] A know where c is?`: `knows_where` under the chain of believers."""
    believers = _believers(story, q.believers)
    agent, obj = story.world.resolve_agent(q.agent), story.world.resolve_thing(q.obj)
    formula = believes_chain(believers, knows_where(story, agent, obj, _believers(story, q.inner)))
    value = story.engine.holds(formula)
    return Answer(formula, value, english.yes_no(value))


@explains(ast.Knows, "whether someone knows where it is")
def _knows_rests_on(story: Story, q: ast.Knows, answer: Answer) -> tuple[Grounds, ...]:
    """`Does A know where c is?` (or where Sally thinks it is), its names resolved (the queries
    wait for a `Why?`)."""
    world = story.world
    chain, inner = _believers(story, q.believers), _believers(story, q.inner)
    agent, obj = world.resolve_agent(q.agent), world.resolve_thing(q.obj)
    return (KnowsWhere(answer.formula, answer.value is True, chain, agent, obj, inner),)


@answers(ast.KnowsThat)
def _knows_that(story: Story, q: ast.KnowsThat) -> Answer:
    """`Does A know that p?`: knowledge is true belief, `p ∧ B_A p` (under the chain of believers)."""
    believers = _believers(story, q.believers)
    agent = story.world.resolve_agent(q.agent)
    proposition = believes_chain(_believers(story, q.inner), _proposition(story, q.proposition))
    formula = believes_chain(believers, And(proposition, Believes(agent, proposition)))
    value = story.engine.holds(formula)
    return Answer(formula, value, english.yes_no(value))


@explains(ast.KnowsThat, "whether someone knows that it is there")
def _knows_that_rests_on(story: Story, q: ast.KnowsThat, answer: Answer) -> tuple[Grounds, ...]:
    """`Does A know that p?` (or that Sally thinks p) for p about where something is (not who sees whom)."""
    proposition = q.proposition
    if not isinstance(proposition, ast.InProp):
        return ()
    world = story.world
    chain, inner = _believers(story, q.believers), _believers(story, q.inner)
    atom = in_atom(world.resolve_thing(proposition.obj), world.resolve_thing(proposition.container))
    fact = Target((*chain, *inner), atom, proposition.negated)
    agent = world.resolve_agent(q.agent)
    return (KnowsThat(answer.formula, answer.value is True, chain, agent, fact, inner),)


def _knowing(story: Story, q: ast.KnowsKnowing) -> tuple[tuple[str, ...], str, str, Formula]:
    """The believers, the knower, the object, and the knower's knowing where it is (or not)."""
    world = story.world
    knower, obj = world.resolve_agent(q.knower), world.resolve_thing(q.obj)
    known = knows_where(story, knower, obj)
    return _believers(story, q.believers), knower, obj, Not(known) if q.negated else known


@answers(ast.KnowsKnowing)
def _knows_knowing(story: Story, q: ast.KnowsKnowing) -> Answer:
    """`Does A know that C does not know where c is?`: `k ∧ B_A k` for C's (not) knowing where c is,
    under the chain of believers; with no A, the chain's belief of k."""
    chain, _knower, _obj, known = _knowing(story, q)
    if q.agent is not None:
        known = And(known, Believes(story.world.resolve_agent(q.agent), known))
    formula = believes_chain(chain, known)
    value = story.engine.holds(formula)
    return Answer(formula, value, english.yes_no(value))


@explains(ast.KnowsKnowing, "whether someone knows whether another knows where it is")
def _knows_knowing_rests_on(story: Story, q: ast.KnowsKnowing, answer: Answer) -> tuple[Grounds, ...]:
    """Whether C knows where c is, then (with A) whether A believes C does: each by where they
    believe it is, against where it is (`KnowsWhere`)."""
    chain, knower, obj, _known = _knowing(story, q)
    levels = [chain] if q.agent is None else [chain, (*chain, story.world.resolve_agent(q.agent))]
    knows = f"{knower} knows where {english.the(obj)} is"
    parts = []
    for believers in levels:
        formula = believes_chain(believers, knows_where(story, knower, obj))
        holds = story.engine.holds(formula)
        if believers:  # `Anne believes …` or, failing, `Anne does not believe …`: the outermost's
            first, *inner = believers
            said = " ".join([*(f"{b} believes" for b in inner), knows])
            heading = f"{first} {'believes' if holds else 'does not believe'} {said}"
        else:
            heading = knows if holds else f"{knower} does not know where {english.the(obj)} is"
        parts.append((heading, KnowsWhere(formula, holds, believers, knower, obj)))
    return (Headed(answer.formula, answer.value is True, tuple(parts)),)


@answers(ast.WhoKnows)
def _who_knows(story: Story, q: ast.WhoKnows) -> Answer:
    """`Who knows where c is?`: `Does A know where c is?` with the unknown A ranging over agents."""
    obj = story.world.resolve_thing(q.obj)
    formula = knows_where(story, X, obj)
    agents = tuple(sorted(a for (a,) in query(story, formula, ())))
    return Answer(formula, agents, english.who_knows(obj, agents))


@explains(ast.WhoKnows, "who knows where it is")
def _who_knows_rests_on(story: Story, q: ast.WhoKnows, answer: Answer) -> tuple[Grounds, ...]:
    """`Does A know where c is?` for each agent, said in turn."""
    if not isinstance(answer.value, tuple):
        return _believed(story, q, answer)
    obj = story.world.resolve_thing(q.obj)
    knowing = frozenset(answer.value)  # (a tuple: asking it of each agent would cost the agents squared)
    parts = tuple(
        (
            f"{agent} knows" if agent in knowing else f"{agent} does not",
            KnowsWhere(substitute(answer.formula, {X: agent}), agent in knowing, (), agent, obj),
        )
        for agent in story.world.agents
    )
    return (Headed(answer.formula, True, parts),)


# ---------------------------------------------------------------------- who is where


@answers(
    ast.InRoom,
    off_the_model="who is where is read from the story's record of who entered and left (Section 5.1), "
    "not from the worlds of the model",
)
def _in_room(story: Story, q: ast.InRoom) -> Answer:
    """`Who is in r?`, `Where is i?`, `Is i in r?`: `Present(x, r)`, `Present(i, x)`, `Present(i, r)`."""
    world = story.world
    if q.agent is None:
        room = world.resolve_room(checks.room(world, q.room), q.room)
        agents = tuple(a for a in world.agents if world.room_of(a) == room)
        return Answer(present_query(X, room), agents, english.present(room, agents))
    agent = world.resolve_agent(q.agent)
    here = world.room_of(agent)
    if q.room is None:
        found = (here,) if here is not None else ()
        return Answer(
            present_query(agent, X), found, english.where_agent(agent, here, bool(world.rooms.named))
        )
    room = world.resolve_room(checks.room(world, q.room), q.room)
    return Answer(present_query(agent, room), here == room, english.yes_no(here == room))


@explains(ast.InRoom, "who is where")
def _in_room_rests_on(story: Story, q: ast.InRoom, answer: Answer) -> tuple[Grounds, ...]:
    """Each agent's last coming or going."""
    agents = tuple(story.world.agents) if q.agent is None else (story.world.resolve_agent(q.agent),)
    return (Presence(answer.formula, answer.value is not False, agents),)


# ---------------------------------------------------------------------- formal queries and `Why`


@answers(ast.Formal)
def _formal(story: Story, q: ast.Formal) -> Answer:
    resolved = _spell_names(story, q.formula)
    open_vars = variables(resolved)
    found = query(story, resolved, story.world.things)
    if not open_vars:
        value = bool(found)
        return Answer(resolved, value, english.yes_no(value))
    if len(open_vars) == 1:
        single = tuple(sorted(v[0] for v in found))
        return Answer(resolved, single, english.names(single))
    rows = tuple(sorted(found))
    return Answer(resolved, rows, english.rows(rows))


explains(ast.Formal, "a formula of where things are believed to be, or of who sees whom")(_believed)


@answers(ast.Why)
def _why(_story: Story, _q: ast.Why) -> Answer:
    """A `Why` is answered by a session (`tomcli.story.questions.why`), which keeps the story's lines."""
    raise TomError(
        "a 'Why' question is answered from the story's lines, which only a session keeps",
        column=None,
        hint="ask it in a story file, the shell or `tom listen`",
    )


def _spell_names(story: Story, formula: Formula) -> Formula:
    """Replace each name in a formal query by the story's spelling of it, or refuse."""
    spelling: dict[str, str] = {}
    for term, agent_only in terms(formula):
        if not isinstance(term, str) or (term in spelling and not agent_only):
            continue
        name = ast.Name(term)
        if agent_only and term not in story.world.agents:
            raise TomError(
                f"'{term}' stands where only an agent may (B_i, i ◁ j), but it is not an agent",
                hint="agents are capitalised names the story has mentioned"
                + (f", e.g. {next(iter(story.world.agents))}" if len(story.world.agents) else ""),
                near=term,
            )
        spelling[term] = (
            story.world.resolve_agent(name) if term[:1].isupper() else story.world.resolve_thing(name)
        )
    return map_terms(formula, lambda t: spelling.get(t, t) if isinstance(t, str) else t)


def _believers(story: Story, names: tuple[ast.Name, ...]) -> tuple[str, ...]:
    return tuple(story.world.resolve_agent(name) for name in names)


def _proposition(story: Story, p: ast.Proposition) -> Formula:
    if isinstance(p, ast.SeesProp):
        return Sees(story.world.resolve_agent(p.observer), story.world.resolve_agent(p.observed))
    atom = in_atom(story.world.resolve_thing(p.obj), story.world.resolve_thing(p.container))
    return Not(atom) if p.negated else atom
