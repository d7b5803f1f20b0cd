"""Why an answer is what it is: the events each point of view saw and missed on the fast engine.

For `B_i1 … B_ik φ` with φ a literal `In(o, c)` or `¬In(o, c)`, the point of evaluation
is the view V = {i1, …, ik} (`tomcli.logic.engines.view`): the initial state changed by
exactly the actions every agent of V observed.  So φ at V is decided by

- the last assignment to `In(o, c)` that every agent of V observed (or s0, if none did), and
- every later assignment to it that some agent of V did not observe, with the reason.

Both come from the engine's own records (the atom's log, each agent's observation flips);
the story's history says which sentence made each action and why an agent missed one (it
had left the room, was in another room, looked away, or a witness sentence left it out).
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Sequence
from typing import Protocol, cast
from weakref import WeakKeyDictionary

from tomcli.language import ast
from tomcli.logic.actions import Assigning, GeneralSpec
from tomcli.logic.formulas import GroundAtom
from tomcli.story import english
from tomcli.story.explain.explanation import (
    UNAVAILABLE,
    Because,
    Clock,
    Explanation,
    Placing,
    Target,
    clock_from_history,
    sentence_of,
)
from tomcli.story.explain.words import decisive_event, from_the_start, together, whole
from tomcli.story.handlers import Event, actor_of, outing_kinds, outing_of, witnessed_of
from tomcli.story.story import Story


class Records(Protocol):
    """What an explanation reads of the fast engine (`view`): its clock, and an atom's log down to the
    last assignment a view observed, with who missed each later one (`ViewEngine.unobserved`)."""

    @property
    def time(self) -> int: ...

    def unobserved(
        self, atom: GroundAtom, agents: Sequence[str]
    ) -> tuple[list[tuple[int, int]], tuple[int, bool] | None]: ...


def clock(story: Story) -> int:
    """The fast engine's `time` now (-1 on another engine): recorded after each sentence, it says
    which sentence made each action time without reading the whole history."""
    return cast("Records", story.engine).time if story.engine_name == "view" else -1


def explain_view(story: Story, target: Target, placing: Placing, times: Clock | None = None) -> Explanation:
    """The decisive events of `target`, read from the fast engine's records.

    `times` is the story's clock as recorded sentence by sentence; without it (or if it does not
    match the story) it is worked out from the history, which costs a pass over every action.
    """
    engine = cast("Records", story.engine)
    told = story.mark()
    if times is None or len(times) != told or (times and times[-1] != engine.time):
        times = clock_from_history(story)
    if (times[-1] if times else 0) != engine.time:
        return Explanation(target, (), UNAVAILABLE, available=False)

    view = tuple(dict.fromkeys(target.believers))
    unobserved, all_saw = engine.unobserved(target.atom, view)
    # The sentences of the assignments some agent of the view did not observe, newest first: one
    # sentence may make several actions (taken out, put in), each with who missed it, oldest first.
    by_sentence: dict[int, list[tuple[int, int]]] = {}
    index = len(times)  # an older assignment's sentence is no later than a newer one's
    for time, who in unobserved:
        index = bisect_right(times, time, 0, index)
        by_sentence.setdefault(index, []).insert(0, (time, who))
    words = _Words(story, target)
    because: list[Because] = []
    said: list[str] = []
    if all_saw is None:
        value = target.atom in story.initial_facts
        said.append(from_the_start(story, target.atom, bool(by_sentence), placing, times))
        short = from_the_start(story, target.atom, bool(by_sentence), placing, times, lines=False)
    else:
        seen_time, value = all_saw
        index = bisect_right(times, seen_time, 0, index)  # the sentence that made it
        statement = story.statement(index)
        line, sentence = sentence_of(statement, placing(index))
        seen = words.seen(view, words.event(statement, sentence, _made(story, times, index, [seen_time])))
        reason = f"{together(view)} saw it" if view else "it happened"
        because.append(Because(line, sentence, True, reason, (seen_time,)))
        said.append(f"{seen} (line {line}).")
        short = f"{seen}."
    if by_sentence:
        why_missed = _Reasons(story, placing, engine)
        agents: dict[int, tuple[list[str], str]] = {}  # each set of agents of the view, named and listed
        for index, missed in reversed(by_sentence.items()):
            who = missed[0][1]  # the first action's: those who missed all the actions named
            missing, listed = agents.get(who) or agents.setdefault(who, _members(view, who))
            statement = story.statement(index)
            line, sentence = sentence_of(statement, placing(index))
            named = [time for time, others in missed if others & who == who]
            event = words.event(statement, sentence, _made(story, times, index, named))
            reasons, recorded = why_missed.all(missing, index, statement)
            because.append(Because(line, sentence, False, recorded, tuple(time for time, _ in missed)))
            said.append(words.missed(missing, event, reasons, line, recorded, listed))
        short = words.missed(missing, event, reasons, listed=listed)  # the newest missed sentence's, short
    return Explanation(target, tuple(because), " ".join(said), short=short, holds=value != target.negated)


def _made(story: Story, times: Clock, index: int, made: Sequence[int]) -> list[GeneralSpec]:
    """The actions of sentence `index` made at these times of the fast engine's clock."""
    counted = [action for action in story.told(index).actions if isinstance(action, Assigning)]
    start = times[index - 1] if index else 0
    return [counted[time - start] for time in made]


def _members(agents: Sequence[str], chosen: int) -> tuple[list[str], str]:
    """The agents a set names (bit j: `agents[j]`), in their order, and listed in English."""
    named = [agent for position, agent in enumerate(agents) if chosen >> position & 1]
    return named, english.listing(named)


Outing = ast.Statement  # a sentence that can take an agent out of sight (`outing_kinds`)


class _Outings:
    """Where each agent's outings are among the story's sentences (leaving, looking away or back,
    entering: what can take it out of sight), read only as far as explanations have looked.

    Kept between explanations, one per engine (`outings`): the sentences low…high-1 have been
    read, from the first sentence asked about on; asked about a later one, it reads up to it,
    and it reads back twice as far each time it must look further back.  So explaining costs
    the missed events it names, not the sentences between them, however many agents the view
    has (the first explanation that reaches a sentence reads it once).
    """

    def __init__(self) -> None:
        self.low = self.high = 0
        self._at: dict[str, tuple[list[int], list[Outing]]] = {}  # agent -> its outings read, in order
        self._names: dict[str, str | None] = {}  # each name as written, resolved once (names repeat)

    def last(self, story: Story, agent: str, index: int) -> tuple[int, int, Outing] | None:
        """The agent's last outing before sentence `index`: its index, the index up to which it
        is the last (the agent's next outing, or as far as read), and the sentence."""
        if self.low == self.high:  # nothing read yet: start reading where asked
            self.low = self.high = index
        if index > self.high:
            self._read(story, self.high, index)
            self.high = index
        while True:
            indexes, sentences = self._at.get(agent, ([], []))
            before = bisect_left(indexes, index)
            if before:
                until = indexes[before] if before < len(indexes) else self.high
                return indexes[before - 1], until, sentences[before - 1]
            if self.low == 0:
                return None
            low = max(0, self.low - max(64, self.high - self.low))
            self._read(story, low, self.low)
            self.low = low

    def _read(self, story: Story, start: int, end: int) -> None:
        """Note every agent's outings among sentences start…end-1 (before or after those read)."""
        read: dict[str, tuple[list[int], list[Outing]]] = {}
        statement, agents, names = story.statement, story.world.agents, self._names
        kinds = outing_kinds()
        holding = kinds | {ast.Together}  # the sentences that may hold an outing
        for index in range(start, end):
            told = statement(index)
            if type(told) not in holding:  # most sentences: a set look-up says so fastest
                continue
            for sentence in told.statements if isinstance(told, ast.Together) else (told,):
                outing = outing_of(sentence) if type(sentence) in kinds else None
                if outing is not None:
                    text = outing[0].text
                    if text not in names:
                        names[text] = agents.get(text)
                    agent = names[text]
                    if agent is not None:
                        indexes, sentences = read.setdefault(agent, ([], []))
                        indexes.append(index)
                        sentences.append(sentence)
        later = start >= self.high
        for agent, (indexes, sentences) in read.items():
            known, outings = self._at.get(agent, ([], []))
            self._at[agent] = (
                ([*known, *indexes], [*outings, *sentences])
                if later
                else ([*indexes, *known], [*sentences, *outings])
            )


_OUTINGS: WeakKeyDictionary[object, _Outings] = WeakKeyDictionary()  # engine -> its story's outings


def outings(story: Story, engine: Records) -> _Outings:
    """The outings read so far of the story on this engine: a story told again (taken back, re-read)
    has a new engine (`Story._begin`), so a story's outings are never read from another history."""
    known = _OUTINGS.get(engine)
    if known is None or known.high > story.mark():
        known = _OUTINGS[engine] = _Outings()
    return known


Reason = tuple[str, str, int | None]  # who missed it, what kept them from seeing it, and its line


class _Reasons:
    """Why an agent did not observe the action of a sentence, from the sentences before it.

    For one explanation: an agent that stayed out misses many sentences for one outing, found
    once, with its words and line, for all the sentences up to the agent's next outing."""

    def __init__(self, story: Story, placing: Placing, engine: Records) -> None:
        self._story, self._placing = story, placing
        self._outings = outings(story, engine)
        # agent -> its last outing found, the sentence up to which it is the last, and what it says
        # (the reason and the records' words for it, if it says why the agent was away)
        self._stays: dict[str, tuple[int, int, tuple[Reason, str] | None]] = {}
        # the agents `all` was last asked about, the sentences after and up to which their stays
        # hold (the latest outing among them, the earliest next one), and what it said of them
        self._last: tuple[Sequence[str], int, int, tuple[list[Reason], str]] | None = None

    def all(self, missing: Sequence[str], index: int, told: ast.Statement) -> tuple[list[Reason], str]:
        """Why each of `missing` did not observe the action of `told`, and as the records say it."""
        if witnessed_of(told) is not None:
            reasons = [self.of(agent, index, told) for agent in missing]
            return reasons, "; ".join(map(_clause, reasons))
        last = self._last  # the same agents, still in the stays found last: the same reasons
        if last is not None and last[1] < index <= last[2] and last[0] == missing:
            return last[3]
        since, until, said = -1, index, []
        for agent in missing:
            stay = self._stays.get(agent)  # most sentences an agent missed are in the stay found last
            if stay is None or not stay[0] < index <= stay[1]:
                stay = self._stay(agent, index)
            if stay is None or stay[2] is None:  # not away: why depends on the sentence
                reasons = [self.of(agent, index, told) for agent in missing]
                return reasons, "; ".join(map(_clause, reasons))
            said.append(stay[2])
            since, until = max(since, stay[0]), stay[1] if len(said) == 1 else min(until, stay[1])
        found = (
            ([said[0][0]], said[0][1])
            if len(said) == 1
            else ([reason for reason, _ in said], "; ".join(recorded for _, recorded in said))
        )
        self._last = (missing, since, until, found)
        return found

    def of(self, agent: str, index: int, told: ast.Statement) -> Reason:
        """Why `agent` did not observe the action of `told`, the sentence told `index`-th."""
        story = self._story
        witnessed = witnessed_of(told)
        if witnessed is not None:
            witnesses, seen = witnessed
            named = {story.world.agents.get(name.text) for name in witnesses}
            if (agent in named) != seen:
                return agent, "did not witness it", self._placing(index)[0]
        stay = self._stay(agent, index)
        if stay is None:
            return agent, "was not there", None
        if stay[2] is None:
            return agent, f"did not see {actor_of(told) or 'it'}", None
        return stay[2][0]

    def _stay(self, agent: str, index: int) -> tuple[int, int, tuple[Reason, str] | None] | None:
        """The agent's last outing before sentence `index`, as far as it is the last, and what it says."""
        stay = self._stays.get(agent)
        if stay is None or not stay[0] < index <= stay[1]:
            found = self._outings.last(self._story, agent, index)
            if found is None:
                return None
            earlier, until, sentence = found
            away = self._absence(earlier, sentence)
            reason = None if away is None else (agent, *away)
            stay = self._stays[agent] = (
                earlier,
                until,
                None if reason is None else (reason, _clause(reason)),
            )
        return stay

    def _absence(self, earlier: int, sentence: Outing) -> tuple[str, int] | None:
        """What an outing says of an agent's absence (`had left the room`) and its line, if anything."""
        outing = outing_of(sentence)
        if outing is None or outing[1] is None:
            return None
        return outing[1], self._placing(earlier)[0]


def _clause(reason: Reason, listener: str | None = None, lines: bool = True) -> str:
    """`Sally had left the room (line 3)`; said to Sally, `you had left the room …`."""
    agent, why, line = reason
    if listener is None and lines and line is not None:  # as the records say it: the common case
        return f"{agent} {why} (line {line})"
    said = english.clause(agent, why, listener)
    return f"{said} (line {line})" if lines and line is not None else said


class _Words:
    """The English of one explanation: the atom's names worked out once, and every agent named as
    the listener hears it (`you` for the one an announcement was said to, if any)."""

    def __init__(self, story: Story, target: Target) -> None:
        self._world = story.world
        self._agents = story.world.agents
        self._listener = target.listener
        self._atom = target.atom

    def event(self, statement: ast.Statement, sentence: str, made: Sequence[GeneralSpec]) -> Event:
        return decisive_event(statement, self._atom, sentence, self._name, made, self._world)

    def seen(self, view: tuple[str, ...], event: Event) -> str:
        """`Anne saw Sally put the cube in box 1`; `Sally put …` where Sally alone saw it (to Sally:
        `You put …`), never `Sally saw Sally put …`; `Anne moved …` for no view."""
        subject, base, past = event
        if not view or view == (subject,):
            return english.capitalise(whole(subject, past))
        if subject == "you" and view == (self._listener,):
            return f"You {past}"
        return self._sentence(f"{together(view, self._listener)} saw {whole(subject, base)}")

    def missed(
        self,
        missing: Sequence[str],
        event: Event,
        reasons: Sequence[Reason],
        line: int | None = None,
        recorded: str = "",
        listed: str = "",
    ) -> str:
        """`Sally did not see Anne move the cube to box 2 (line 4): Sally had left the room (line 3).`;
        without a `line`, the short form: no line numbers.  `recorded` is the reasons as the records
        say them (in the third person, with lines), said as they are if there is no listener, and
        `listed` the missing listed (`Sally and Anne`), both worked out once by the caller."""
        subject, base, _past = event
        if recorded and listed and self._listener is None and line is not None:  # the common case
            return f"{listed} did not see {whole(subject, base)} (line {line}): {recorded}."
        if listed and self._listener is None:
            who = listed
        else:
            who = english.listing([english.addressed(agent, self._listener) for agent in missing])
        heard = "; ".join(_clause(reason, self._listener, line is not None) for reason in reasons)
        at = "" if line is None else f" (line {line})"
        return self._sentence(f"{who} did not see {whole(subject, base)}{at}: {heard}.")

    def _name(self, name: ast.Name) -> str:
        """An agent as its sentence wrote it, or `you`."""
        if self._listener is not None and self._agents.get(name.text) == self._listener:
            return "you"
        return name.text

    def _sentence(self, text: str) -> str:
        """Said to a listener, a sentence may start with `you`."""
        return text if self._listener is None else english.capitalise(text)
