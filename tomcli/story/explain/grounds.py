"""What each form of question rests on, for `Why?` after it and `--explain` (issue 15).

A belief `B_… [¬]In(o, c)` rests on a `Target` (`tomcli.story.explain.view`).  The other forms rest on
several targets said one after the other (`Who believes p?`: each agent's belief; `Does A know …?`:
A's belief against where the object is), or on the story's own records: the sentence that first
placed an object (`Where was c at the beginning?`) and each agent's last coming or going (presence).
"""

from __future__ import annotations

from dataclasses import dataclass

from tomcli.language import ast
from tomcli.logic.actions import Assigning, PresenceChange
from tomcli.logic.formulas import Formula, Not, Sees, believes_chain, in_atom, split_beliefs, substitute
from tomcli.story import english
from tomcli.story.explain.view import (
    Because,
    Clock,
    Explanation,
    Grounds,
    Placing,
    Target,
    event_words,
    sentence_of,
    target_of,
)
from tomcli.story.questions.forms import Answer, X, each_asked, solutions
from tomcli.story.story import Story


@dataclass(frozen=True)
class Headed:
    """Targets said in turn, each after a heading (`Sally believes it: …`, `Anne does not: …`)."""

    formula: Formula
    holds: bool
    parts: tuple[tuple[str, Target | KnowsWhere], ...]

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        explanations = [(heading, target.explained(story, placing, times)) for heading, target in self.parts]
        return Explanation(
            self,
            tuple(event for _, explanation in explanations for event in explanation.because),
            " ".join(f"{heading}: {_after_colon(explanation.say)}" for heading, explanation in explanations),
            all(explanation.available for _, explanation in explanations),
            " ".join(
                f"{heading}: {_after_colon(explanation.spoken)}" for heading, explanation in explanations
            ),
            self.holds,
        )


def _after_colon(said: str) -> str:
    """An explanation after a heading's colon: `… box: at the start, …` (names keep their capital)."""
    start = "At the start"
    return "at the start" + said[len(start) :] if said.startswith(start) else said


@dataclass(frozen=True)
class FirstPlace:
    """`Where was c at the beginning?`: the first sentence of the history that placed c there."""

    formula: Formula
    obj: str
    container: str

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        things = story.world.things
        for index in range(story.mark()):
            statement = story.statement(index)
            action = statement.action if isinstance(statement, ast.Observed) else statement
            if isinstance(action, (ast.Fact, ast.Put)):
                placed = (action.obj, action.container)
            elif isinstance(action, ast.Move):
                placed = (action.obj, action.target)
            else:
                continue
            if (things.get(placed[0].text), things.get(placed[1].text)) != (self.obj, self.container):
                continue
            line, sentence = sentence_of(statement, placing(index))
            _subject, _base, done = event_words(statement, in_atom(self.obj, self.container), sentence)
            said = english.capitalise(done)
            because = Because(line, sentence, True, "it placed it first")
            return Explanation(self, (because,), f"{said} (line {line}).", short=f"{said}.", holds=True)
        return Explanation(self, (), "Nothing in the story placed it.", holds=True)


Outing = ast.Enter | ast.Leave | ast.Presence


@dataclass(frozen=True)
class Presence:
    """Where agents are: each one's last coming or going, or the opening sentence that put it there."""

    formula: Formula
    holds: bool
    agents: tuple[str, ...]

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        last: dict[str, tuple[int, Outing]] = {}  # read from the newest sentence back, until all are found
        agents, wanted = story.world.agents, set(self.agents)
        for index in reversed(range(story.mark())):
            statement = story.statement(index)
            if isinstance(statement, ast.Observed):
                statement = statement.action
            each = statement.statements if isinstance(statement, ast.Together) else (statement,)
            for told in reversed(each):
                if isinstance(told, ast.Presence):
                    names = told.agents
                elif isinstance(told, (ast.Enter, ast.Leave)):
                    names = (told.agent,)
                else:
                    continue
                for name in names:
                    agent = agents.get(name.text)
                    if agent is not None and agent in wanted and agent not in last:
                        last[agent] = index, told
            if len(last) == len(wanted):
                break
        because: list[Because] = []
        said: list[str] = []
        short: list[str] = []
        for agent in self.agents:
            found = last.get(agent)
            if found is None:
                said.append(f"{agent} has not been in a room.")
                short.append(said[-1])
                continue
            index, told = found
            line, sentence = sentence_of(story.statement(index), placing(index))
            event = _outing(agent, told)
            because.append(Because(line, sentence, True, event))
            said.append(f"{event} (line {line}).")
            short.append(f"{event}.")
        return Explanation(self, tuple(because), " ".join(said), short=" ".join(short), holds=self.holds)


def _outing(agent: str, told: Outing) -> str:
    """`Sally left the room`, `Sally entered the kitchen`, `Sally was in the room from the start`."""
    room = "the room" if told.room is None else english.the(told.room.text)
    if isinstance(told, ast.Enter):
        return f"{agent} entered {room}"
    if isinstance(told, ast.Leave):
        return f"{agent} left {room}"
    return f"{agent} was in {room} from the start"


@dataclass(frozen=True)
class Sight:
    """`Does A see B?` (in the actual world): the last action that assigned `A ◁ B` (Definition 3's
    postconditions; a presence change of Section 5.1 assigns it for the agents in Φ), or, where none
    did, where the two were in s0."""

    formula: Formula
    holds: bool
    atom: Sees

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        for index in reversed(range(story.mark())):
            told = story.told(index)
            if any(_assigns(action, self.atom) is not None for action in told.actions):
                line, sentence = sentence_of(told.statement, placing(index))
                event = _sight_event(told.statement, sentence)
                because = Because(line, sentence, True, event)
                said = f"{event} (line {line})."
                return Explanation(self, (because,), said, short=f"{event}.", holds=self.holds)
        # s0 decided it: where the two were at the start
        both = (self.atom.observer, self.atom.observed)
        return Presence(self.formula, self.holds, both).explained(story, placing, times)


def _assigns(action: object, atom: Sees) -> bool | None:
    """The value `action` gives `atom` in the actual world, or None where it leaves it as it was."""
    if isinstance(action, PresenceChange):
        inside = (atom.observer in action.present) + (atom.observed in action.present)
        return None if inside == 0 else inside == 2
    if isinstance(action, Assigning):
        for assignment in action.assignments:
            if assignment.atom == atom:
                return assignment.positive
    return None


def _sight_event(statement: ast.Statement, sentence: str) -> str:
    """`Sally left the room`, `Sally looked away`, or the sentence as told."""
    told = statement.action if isinstance(statement, ast.Observed) else statement
    if isinstance(told, (ast.Enter, ast.Leave)):
        return _outing(told.agent.text, told)
    if isinstance(told, ast.Gaze):
        return f"{told.agent.text} looked {'away' if told.away else 'back'}"
    return english.capitalise(sentence)


def rests_on(story: Story, question: ast.Question, answer: Answer) -> tuple[Grounds, ...]:
    """What the answer to `question` rests on (none: it cannot be explained yet)."""
    if isinstance(question, ast.WhereWas):
        first = answer.value[0] if isinstance(answer.value, tuple) and answer.value else None
        if not isinstance(first, str):
            return ()
        return (FirstPlace(answer.formula, story.world.resolve_thing(question.obj), first),)
    if isinstance(question, ast.InRoom):
        agents = (
            tuple(story.world.agents)
            if question.agent is None
            else (story.world.resolve_agent(question.agent),)
        )
        return (Presence(answer.formula, answer.value is not False, agents),)
    if isinstance(question, ast.Who):
        return _who(story, answer)
    if isinstance(question, ast.Knows):
        return _knows(story, question, answer)
    if isinstance(question, ast.KnowsThat):
        return _knows_that(story, question, answer)
    if isinstance(question, ast.WhereEach):  # each agent's answer, explained in turn
        return tuple(
            ground
            for each, part in zip(each_asked(question), answer.parts, strict=True)
            for ground in rests_on(story, each, part)
        )
    if isinstance(question, ast.WhoKnows) and isinstance(answer.value, tuple):
        return (_who_knows(story, question, answer.formula, answer.value),)
    if isinstance(answer.formula, Sees) and isinstance(answer.value, bool):
        return (Sight(answer.formula, answer.value, answer.formula),)
    target = target_of(answer.formula, answer.value)
    return (target,) if target else ()


def _who(story: Story, answer: Answer) -> tuple[Grounds, ...]:
    """`Who believes p?`: B_i p for each agent i, said in turn (Definition 4 asks each)."""
    agents, inner = split_beliefs(answer.formula)
    found = target_of(inner, None)
    if found is None or not isinstance(answer.value, tuple):
        return ()
    chain = tuple(str(agent) for agent in agents[1:])
    parts = tuple(
        (
            f"{agent} believes it" if agent in answer.value else f"{agent} does not",
            Target((agent, *chain), found.atom, found.negated),
        )
        for agent in story.world.agents
    )
    return (Headed(answer.formula, True, parts),)


@dataclass(frozen=True)
class KnowsWhere:
    """`Does A know where c is?`: where A believes c is, against where it is (under the chain);
    the queries run only when it is explained."""

    formula: Formula
    holds: bool
    chain: tuple[str, ...]
    agent: str
    obj: str

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        containers = story.world.containers
        view = (*self.chain, self.agent)
        real, believed = (
            solutions(story, believes_chain(v, in_atom(self.obj, X))) for v in (self.chain, view)
        )
        # a view with no place is explained at the other's place (the first container, if neither has one)
        fallback = (real or believed or tuple(sorted(containers)))[:1]
        parts: list[tuple[str, Target]] = []
        for believers, places in ((view, believed), (self.chain, real)):
            heading = english.where(believers, self.obj, places, containers, sure=bool(places))
            target = Target(believers, in_atom(self.obj, (places or fallback)[0]))
            parts.append((heading.removesuffix("."), target))
        return Headed(self.formula, self.holds, tuple(parts)).explained(story, placing, times)


@dataclass(frozen=True)
class KnowsThat:
    """`Does A know that p?`: whether A believes p, and whether p holds (under the chain)."""

    formula: Formula
    holds: bool
    chain: tuple[str, ...]
    agent: str
    literal: Target  # p at the chain's view

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        fact = self.literal
        belief = Target((*self.chain, self.agent), fact.atom, fact.negated)
        believes, holds = story.holds(belief.formula), story.holds(fact.formula)
        said = english.describe(Not(fact.atom) if fact.negated else fact.atom)
        if self.chain:
            real = english.believes(self.chain, said, holds)
        else:
            real = english.capitalise(
                english.describe(Not(fact.atom) if fact.negated == holds else fact.atom)
            )
        parts = ((english.believes(belief.believers, said, believes), belief), (real, fact))
        return Headed(self.formula, self.holds, parts).explained(story, placing, times)


def _who_knows(story: Story, question: ast.WhoKnows, formula: Formula, found: tuple[object, ...]) -> Headed:
    """`Who knows where c is?`: `Does A know where c is?` for each agent, said in turn."""
    obj = story.world.resolve_thing(question.obj)
    parts = tuple(
        (
            f"{agent} knows" if agent in found else f"{agent} does not",
            KnowsWhere(substitute(formula, {X: agent}), agent in found, (), agent, obj),
        )
        for agent in story.world.agents
    )
    return Headed(formula, True, parts)


def _knows(story: Story, question: ast.Knows, answer: Answer) -> tuple[Grounds, ...]:
    """`Does A know where c is?`, its names resolved (the queries wait for a `Why?`)."""
    world = story.world
    chain = tuple(world.resolve_agent(name) for name in question.believers)
    agent, obj = world.resolve_agent(question.agent), world.resolve_thing(question.obj)
    return (KnowsWhere(answer.formula, answer.value is True, chain, agent, obj),)


def _knows_that(story: Story, question: ast.KnowsThat, answer: Answer) -> tuple[Grounds, ...]:
    """`Does A know that p?` for p about where something is (not who sees whom)."""
    proposition = question.proposition
    if not isinstance(proposition, ast.InProp):
        return ()
    world = story.world
    chain = tuple(world.resolve_agent(name) for name in question.believers)
    atom = in_atom(world.resolve_thing(proposition.obj), world.resolve_thing(proposition.container))
    fact = Target(chain, atom, proposition.negated)
    return (
        KnowsThat(answer.formula, answer.value is True, chain, world.resolve_agent(question.agent), fact),
    )
