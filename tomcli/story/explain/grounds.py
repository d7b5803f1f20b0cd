"""What answers other than a belief rest on, for `Why?` after them and `--explain`.

A belief `B_… [¬]In(o, c)` rests on a `Target` (`tomcli.story.explain.explanation`).  The other
answers rest on several targets said one after the other (`Who believes p?`: each agent's belief;
`Does A know …?`: A's belief against where the object is), or on the story's own records: the
sentence that first placed an object (`Where was c at the beginning?`), each agent's last coming
or going (presence), and the last sentence that changed who sees whom.  Each question form says
which of these its answer rests on (`tomcli.story.questions.forms`).
"""

from __future__ import annotations

from dataclasses import dataclass

from tomcli.language import ast
from tomcli.logic.actions import sight_set
from tomcli.logic.formulas import Atom, Formula, Not, Sees, believes_chain, in_atom
from tomcli.story import english
from tomcli.story.explain.explanation import (
    Because,
    Clock,
    Explanation,
    Grounds,
    Placing,
    Target,
    sentence_of,
)
from tomcli.story.explain.words import event_words, placings
from tomcli.story.handlers import placed_by, presence_of, sight_of
from tomcli.story.queries import X, solutions
from tomcli.story.story import Story


@dataclass(frozen=True)
class Headed:
    """Targets said in turn, each after a heading (`Sally believes it: …`, `Anne does not: …`)."""

    formula: Formula
    holds: bool
    parts: tuple[tuple[str, Grounds], ...]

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
class Unplaced:
    """`Where does A think c is?` with no place found.  A is not sure: each place A does not rule
    out, and why not (`B_A ¬In(c, b)` fails).  Or A believes c is in no container: each place c
    has been in, and why A believes it is not there.  The queries run only when it is explained."""

    formula: Formula
    believers: tuple[str, ...]
    obj: str

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        ruled_out = {
            c: Target(self.believers, in_atom(self.obj, c), negated=True)
            for c in sorted(story.world.containers)
        }
        possible = [c for c, target in ruled_out.items() if not story.holds(target.formula)]
        at = story.world.at
        if possible:
            parts = tuple(
                (_possibly(self.believers, english.describe(in_atom(self.obj, c), at)), ruled_out[c])
                for c in possible
            )
        else:
            been = _places_of(story, self.obj)
            parts = tuple(
                (_believed(self.believers, english.describe(Not(target.atom), at)), target)
                for c, target in ruled_out.items()
                if c in been
            )
        if not parts:
            return Explanation(self, (), "Nothing in the story placed it.", holds=True)
        return Headed(self.formula, True, parts).explained(story, placing, times)


def _believed(believers: tuple[str, ...], proposition: str) -> str:
    """`A believes that p`, or p itself for no believer."""
    return english.believes(believers, proposition, True) if believers else english.capitalise(proposition)


def _possibly(believers: tuple[str, ...], proposition: str) -> str:
    """`A thinks it possible that B thinks it possible that p`: `¬B_A ¬… ¬p`, as a chain of doubts."""
    return "".join(f"{agent} thinks it possible that " for agent in believers) + proposition


def _places_of(story: Story, obj: str) -> set[str]:
    """Every container the story has put the object in (at the start or by an action)."""
    at_start = {
        str(atom.args[1]) for atom in story.initial_facts if isinstance(atom, Atom) and atom.args[0] == obj
    }
    return at_start | set(placings(story.actions, obj))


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
            placed = placed_by(statement.action if isinstance(statement, ast.Observed) else statement)
            if placed is None:
                continue
            if (things.get(placed[0].text), things.get(placed[1].text)) != (self.obj, self.container):
                continue
            line, sentence = sentence_of(statement, placing(index))
            _subject, _base, done = event_words(statement, in_atom(self.obj, self.container), sentence)
            said = english.capitalise(done)
            because = Because(line, sentence, True, "it placed it first")
            return Explanation(self, (because,), f"{said} (line {line}).", short=f"{said}.", holds=True)
        return Explanation(self, (), "Nothing in the story placed it.", holds=True)


@dataclass(frozen=True)
class Presence:
    """Where agents are: each one's last coming or going, or the opening sentence that put it there."""

    formula: Formula
    holds: bool
    agents: tuple[str, ...]

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        # each agent's last coming or going, in words: read from the newest sentence back, until all are found
        last: dict[str, tuple[int, str]] = {}
        agents, wanted = story.world.agents, set(self.agents)
        for index in reversed(range(story.mark())):
            statement = story.statement(index)
            if isinstance(statement, ast.Observed):
                statement = statement.action
            each = statement.statements if isinstance(statement, ast.Together) else (statement,)
            for told in reversed(each):
                presence = presence_of(told)
                if presence is None:
                    continue
                names, did = presence
                for name in names:
                    agent = agents.get(name.text)
                    if agent is not None and agent in wanted and agent not in last:
                        last[agent] = index, did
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
            index, did = found
            line, sentence = sentence_of(story.statement(index), placing(index))
            event = f"{agent} {did}"
            because.append(Because(line, sentence, True, event))
            said.append(f"{event} (line {line}).")
            short.append(f"{event}.")
        return Explanation(self, tuple(because), " ".join(said), short=" ".join(short), holds=self.holds)


@dataclass(frozen=True)
class Sight:
    """`Does A see B?` (in the actual world): the last action that changed `A ◁ B` (Definition 3's
    postconditions; a presence change of Section 5.1 assigns it for the agents in Φ, so a third
    agent's leaving assigns it too, but changes it only after a look away), or, where none did,
    where the two were in s0."""

    formula: Formula
    holds: bool
    atom: Sees

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        assigned = [
            (index, value)
            for index in range(story.mark())
            for value in [_assigned(story, index, self.atom)]
            if value is not None
        ]
        if assigned:
            was = story.before(assigned[0][0]).holds(self.atom)  # as s0 had it
            changed = None
            for index, value in assigned:
                changed, was = (index if value != was else changed), value
            if changed is not None:
                told = story.told(changed)
                line, sentence = sentence_of(told.statement, placing(changed))
                event = _sight_event(told.statement, sentence)
                because = Because(line, sentence, True, event)
                said = f"{event} (line {line})."
                return Explanation(self, (because,), said, short=f"{event}.", holds=self.holds)
        # s0 decided it: where the two were at the start
        both = (self.atom.observer, self.atom.observed)
        return Presence(self.formula, self.holds, both).explained(story, placing, times)


def _assigned(story: Story, index: int, atom: Sees) -> bool | None:
    """The value the `index`-th sentence's last action assigning `atom` gives it, if one does."""
    values = [value for action in story.told(index).actions if (value := sight_set(action, atom)) is not None]
    return values[-1] if values else None


def _sight_event(statement: ast.Statement, sentence: str) -> str:
    """`Sally left the room`, `Sally looked away`, or the sentence as told."""
    sight = sight_of(statement.action if isinstance(statement, ast.Observed) else statement)
    if sight is None:
        return english.capitalise(sentence)
    agent, did = sight
    return f"{agent.text} {did}"


@dataclass(frozen=True)
class KnowsWhere:
    """`Does A know where c is?`: where A believes c is, against where it is (under the chain);
    of another's belief (`… where Sally thinks c is?`, `inner` Sally), where A believes Sally
    thinks it is, against where Sally does.  The queries run only when it is explained."""

    formula: Formula
    holds: bool
    chain: tuple[str, ...]
    agent: str
    obj: str
    inner: tuple[str, ...] = ()

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        containers = story.world.containers
        view, asked = (*self.chain, self.agent, *self.inner), (*self.chain, *self.inner)
        real, believed = (solutions(story, believes_chain(v, in_atom(self.obj, X))) for v in (asked, view))
        # a view with no place is explained at the other's place (the first container, if neither has one)
        fallback = (real or believed or tuple(sorted(containers)))[:1]
        parts: list[tuple[str, Target]] = []
        for believers, places in ((view, believed), (asked, real)):
            heading = english.where(believers, self.obj, places, containers, sure=bool(places))
            target = Target(believers, in_atom(self.obj, (places or fallback)[0]))
            parts.append((heading.removesuffix("."), target))
        return Headed(self.formula, self.holds, tuple(parts)).explained(story, placing, times)


@dataclass(frozen=True)
class KnowsThat:
    """`Does A know that p?`: whether A believes p, and whether p holds (under the chain); of
    another's belief (`… that Sally thinks p?`, `inner` Sally), whether A believes Sally thinks
    p, and whether she does."""

    formula: Formula
    holds: bool
    chain: tuple[str, ...]
    agent: str
    literal: Target  # p at the view of the chain and the inner believers
    inner: tuple[str, ...] = ()

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        fact = self.literal
        belief = Target((*self.chain, self.agent, *self.inner), fact.atom, fact.negated)
        believes, holds = story.holds(belief.formula), story.holds(fact.formula)
        said = english.describe(Not(fact.atom) if fact.negated else fact.atom, story.world.at)
        if fact.believers:
            real = english.believes(fact.believers, said, holds)
        else:
            real = english.capitalise(
                english.describe(Not(fact.atom) if fact.negated == holds else fact.atom, story.world.at)
            )
        parts = ((english.believes(belief.believers, said, believes), belief), (real, fact))
        return Headed(self.formula, self.holds, parts).explained(story, placing, times)
