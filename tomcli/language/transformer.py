"""The one Transformer that turns `grammar/tom.lark`'s rules into AST, and the pronouns it refuses.

The transformer runs inside the LALR parser (no parse tree is built), so a question
nested thousands of beliefs deep costs no recursion.  It keeps no state between rules:
what a rule needs of its children (a question's columns, say) travels up with them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Generic, TypeVar, cast

from lark import Token, Transformer

from tomcli.errors import TomError, pointing_at
from tomcli.language import ast, vocabulary
from tomcli.logic import formulas as f

Children = list[Any]  # what a rule's callback receives: tokens, and what the rules below it built
T = TypeVar("T")


@dataclass(frozen=True, slots=True)
class _Spanned(Generic[T]):
    """A question or a piece of a formula on its way up, with the columns it covers (its node has none)."""

    value: T
    span: ast.Span


def _columns(token: Token) -> ast.Span:
    return (token.column or 0, token.end_column or 0)


def _span(children: Children) -> ast.Span:
    starts, ends = [], []
    for child in children:
        if isinstance(child, Token):
            starts.append(child.column or 0)
            ends.append(child.end_column or 0)
        elif isinstance(span := getattr(child, "span", None), tuple) and span[0]:
            starts.append(span[0])
            ends.append(span[1])
    return (min(starts), max(ends)) if starts else (0, 0)


def _of(children: Children, kind: type[T]) -> list[T]:
    return [c for c in children if isinstance(c, kind)]


def _is(child: object, terminal: str) -> bool:
    """Whether a child is a token of that terminal."""
    return isinstance(child, Token) and child.type == terminal


# Capitalised words the grammar would read as agents' names, but that name no one the story can know.
# `He`, `She`, `They` open a story sentence about the agent the sentence before names (`Referring`);
# the others, and these in a question, are refused rather than taken for new agents.
# `she` mid-sentence (`Then she leaves.`) is `She`; `it`, `them` stand for an object (`puts it in the box`).
PERSONAL = frozenset({"He", "She", "They"})
PRONOUNS = frozenset({"he", "she", "they", "him", "her", "them", "it", "we", "you"})
OBJECT_PRONOUNS = frozenset({"it", "them"})
# `comes back`, `returned`, `re-enters`, `enters again`: a coming back, to the room last left.
_RETURNING = re.compile(r"\bback\b|\breturn|\bre-?enter|\bagain\b", re.IGNORECASE)
_PRONOUN_WORD = re.compile(r"\b(he|she|they|it|them)\b", re.IGNORECASE)


def is_personal(name: ast.Name) -> bool:
    """Whether the name is `He`, `She` or `They`, however capitalised: an agent the story must say."""
    return name.text.capitalize() in PERSONAL


def is_pronoun(name: ast.Name) -> bool:
    """Whether the name stands for an agent or an object the sentence before offers."""
    return is_personal(name) or name.text in OBJECT_PRONOUNS


# An action's verb, as a hint writes a sentence of it (`Sally puts …`).
_ACTING: dict[type, str] = {ast.Put: "puts", ast.Hide: "hides", ast.Move: "moves", ast.Remove: "takes"}


def _agent(token: Token) -> ast.Name:
    """An agent's name as written; a pronoun other than `PERSONAL` is refused, not taken for a new agent."""
    name = ast.Name(str(token), _columns(token))
    if name.text.lower() in PRONOUNS and not is_personal(name):
        raise unknown_pronoun(name)
    return name


def unknown_pronoun(name: ast.Name, named: str = "") -> TomError:
    """A pronoun where no one thing can be meant: `named`, what the sentence before offers, if several."""
    if name.text in OBJECT_PRONOUNS:
        return pointing_at(
            f"'{name.text}' is a pronoun, and the story does not say what it means{named}",
            name,
            expected="an object's name",
            hint="write the object's name: 'Anne puts the marble in the box.'",
        )
    return pointing_at(
        f"'{name.text}' is a pronoun, and the story does not say whom it means{named}",
        name,
        expected="an agent's name",
        hint="write the agent's name: 'Sally leaves.'",
    )


def referring(text: str, items: tuple[ast.Item, ...]) -> tuple[ast.Item, ...]:
    """The items of line `text`, its story sentences with a pronoun (`She`, `it`) marked `Referring`;
    such a question refused (only a line that spells a pronoun is looked through)."""
    return _marked(items) if _PRONOUN_WORD.search(text) else items


def _marked(items: tuple[ast.Item, ...]) -> tuple[ast.Item, ...]:
    marked: list[ast.Item] = []
    for item in items:
        pronoun = next((n for n in ast.names_in(item) if is_pronoun(n)), None)
        if pronoun is None:
            marked.append(item)
        elif isinstance(item, ast.Asked | ast.Intent | ast.Reach):
            raise unknown_pronoun(pronoun)
        else:
            marked.append(ast.Referring(cast("ast.Statement", item), item.span))
    return tuple(marked)


def _agents(children: Children) -> list[ast.Name]:
    return [_agent(t) for t in children if isinstance(t, Token) and t.type == "AGENT"]


def _names(children: Children) -> list[ast.Name]:
    """Every name in order, agents included."""
    out: list[ast.Name] = []
    for c in children:
        if isinstance(c, ast.Name):
            out.append(c)
        elif isinstance(c, Token) and c.type == "AGENT":
            out.append(_agent(c))
    return out


_AT = {"under": ast.At.under, "underneath": ast.At.under, "beneath": ast.At.under, "behind": ast.At.behind}


def _at(children: Children) -> ast.At:
    """`on the table`, `under the mat`: the place word a sentence uses (`in`, unless it says another)."""
    word = next((str(c).lower() for c in children if isinstance(c, Token) and c.type == "ON"), None)
    return ast.At.inside if word is None else _AT.get(word, ast.At.on)


def _clause_fact(clause: Children, span: ast.Span) -> ast.Fact:
    """One clause of `The marble is in the basket and the ball is on the table.`"""
    obj, container = _of(clause, ast.Name)
    return ast.Fact(obj, container, span, _at(clause))


def _verb(children: Children) -> Token:
    """The `PUT` word of a sentence (`puts`, `hid`, `is putting`, …)."""
    return next(c for c in children if isinstance(c, Token) and c.type in ("PUT", "PUTTING"))


def _hiding(verb: Token) -> bool:
    """`hides`, `hid`, `hide`: the one `PUT` word that makes the put a hiding."""
    return verb.lower().startswith("hid")


Moving = TypeVar("Moving", ast.Enter, ast.Leave)


def _each(kind: type[Moving], children: Children, **flags: bool) -> Moving | ast.Together:
    """`Sally enters.`, or `Liam, Jack and Hannah entered the pantry.`: the sentence for each."""
    group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
    rooms = _of(children, ast.Name)
    room, span = rooms[0] if rooms else None, _span([*group, *children])
    each: tuple[Moving, ...] = tuple(kind(agent, room, span, **flags) for agent in group)
    return each[0] if len(each) == 1 else ast.Together(each, span)


@dataclass(frozen=True, slots=True)
class _Witnesses:
    """A witness clause on its way up to its action: `and Amir witnessed it` (seen) or `did not`."""

    witnesses: tuple[ast.Name, ...]
    seen: bool


class _Believer(ast.Name):
    """Marks an agent that heads a `believes [that]` clause."""

    __slots__ = ()


@dataclass(frozen=True)
class _Told:
    """`… does not know that Anne was told`, until the goal says what Anne should believe."""

    believers: tuple[ast.Name, ...]
    knower: ast.Name
    told: ast.Name

    def what(self, clauses: tuple[ast.Wanted | _Told, ...]) -> ast.Wanted:
        """Not knowing that the told agent believes what another clause wants it to believe."""
        beliefs = [
            c.question.proposition
            for c in clauses
            if isinstance(c, ast.Wanted)
            and not c.negated
            and isinstance(c.question, ast.Whether)
            and c.question.believers == (self.told,)
        ]
        if len(beliefs) != 1:
            told = self.told.text
            raise pointing_at(
                f"the goal does not say what {told} was told",
                self.told,
                expected=f"one clause '{told} believes …'",
                hint=f"say where, e.g. '… that {told} was told where the marble is', or what {told} "
                f"should believe: '{told} believes the marble is in the box and …'",
            )
        knows = ast.KnowsThat(self.believers, self.knower, beliefs[0], (self.told,))
        return ast.Wanted(knows, negated=True)


def _believers(children: Children) -> tuple[ast.Name, ...]:
    return tuple(ast.Name(b.text, b.span) for b in children if isinstance(b, _Believer))


def _things(children: Children) -> list[ast.Name]:
    """The names of objects and containers, believers left out."""
    return [c for c in _of(children, ast.Name) if not isinstance(c, _Believer)]


def _term(value: ast.Name | Token) -> f.Term:
    text = str(value)
    if isinstance(value, ast.Name) and f.VARIABLE_NAME.match(text):
        return f.Var(text)
    return text


def _values(children: Children) -> list[Any]:
    """The formulas (or terms) among a formal rule's children, unwrapped."""
    return [c.value for c in children if isinstance(c, _Spanned)]


class StoryTransformer(Transformer[Token, tuple[ast.Item, ...]]):
    """Builds `tomcli.language.ast` nodes, and formulas for formal queries."""

    # ------------------------------------------------------------ shared pieces
    def start(self, children: Children) -> tuple[ast.Item, ...]:
        return tuple(c for c in children if c is not None)

    def name(self, children: Children) -> ast.Name:
        pronoun = next((t for t in children if t.type == "AGENT" and str(t).islower()), None)
        if pronoun is not None:  # `the he marble`: `he` is read as an agent only where one stands
            raise pointing_at(
                f"'{pronoun}' is a pronoun, and no part of a name",
                ast.Name(str(pronoun), _columns(pronoun)),
                expected="a name (lowercase words or numbers)",
                hint="write the name alone: 'the marble'",
            )
        return ast.Name(" ".join(map(str, children)), _span(children))

    def thing(self, children: Children) -> ast.Name:
        return _of(children, ast.Name)[0]

    def pronoun_thing(self, children: Children) -> ast.Name:
        """`it`, `them`: the object the sentence before offers (`tomcli.story.pronouns`)."""
        return ast.Name(str(children[0]).lower(), _columns(children[0]))

    room = thing

    def believer(self, children: Children) -> _Believer:
        agent = _agent(children[0])
        return _Believer(agent.text, agent.span)

    def agents(self, children: Children) -> tuple[ast.Name, ...]:
        return tuple(_agents(children))

    # ------------------------------------------------------------ statements
    def enter(self, children: Children) -> ast.Enter | ast.Together:
        """A coming back names no room only where the room is the one left: `Sally comes back.`"""
        said = " ".join(str(c) for c in children if isinstance(c, Token) and c.type in ("ENTER", "AGAIN"))
        back = not _of(children, ast.Name) and bool(_RETURNING.search(said))
        return _each(ast.Enter, children, back=back)

    def leave(self, children: Children) -> ast.Leave | ast.Together:
        return _each(ast.Leave, children)

    def look(self, children: Children) -> ast.Look:
        agent, container = _names(children)
        return ast.Look(agent, container, _span(children))

    def sees_empty(self, children: Children) -> ast.Look:
        """`Pepper sees that box 1 is empty.`: a look into the box, which must hold nothing."""
        agent, container = _names(children)
        return ast.Look(agent, container, _span(children), empty=True)

    def cannot_see(self, children: Children) -> ast.Unseen:
        agent, container = _names(children)
        return ast.Unseen(agent, container, False, _span(children))

    def can_see(self, children: Children) -> ast.Unseen:
        agent, container = _names(children)
        return ast.Unseen(agent, container, True, _span(children))

    def sight_of_agent(self, children: Children) -> ast.Unseen:
        """`Pepper cannot see Anne.`: refused, not read as a container called `anne`."""
        agent, other = _names(children)
        again = any(t.type == "CAN_SEE" for t in children if isinstance(t, Token))
        verb, what, instead = (
            ("can see", "see everyone in the room again", "looks back")
            if again
            else (
                "cannot see",
                "stop seeing everyone in the room",
                "looks away",
            )
        )
        raise pointing_at(
            f"'{verb}' takes a container, and {other.text} is an agent",
            other,
            hint=f"for {agent.text} to {what}, write '{agent.text} {instead}.'",
        )

    def gaze(self, children: Children) -> ast.Gaze:
        (agent,) = _names(children)
        return ast.Gaze(agent, any(t.type == "LOOK_AWAY" for t in children), _span(children))

    def setting(self, children: Children) -> ast.Setting:
        word = next(t for t in children if t.type == "CONTAINERS")
        name = ast.Name(str(word), _columns(word))
        return ast.Setting(name, any(t.type == "OPEN" for t in children), _span(children))

    def stay(self, children: Children) -> ast.Stay:
        agent, room = _names(children)
        return ast.Stay(agent, room, _span(children))

    def liking(self, children: Children) -> ast.Aside:
        """`likes`, `loves`, …: a liking; `dislikes`, `hates`, …: a disliking (`Does Anne like …?`)."""
        feeling = next(str(c) for c in children if isinstance(c, Token) and c.type == "FEEL")
        return _aside("disliking" if _dislikes(feeling) else "liking", children)

    def sighting(self, children: Children) -> ast.Aside:
        return _aside("sighting", children)

    def loss(self, children: Children) -> ast.Aside:
        return _aside("loss", children)

    def idle(self, children: Children) -> ast.Aside:
        """`Mira sneezed.`, `Mira smiled at Ravi.`, `Mira is hungry.`: nothing the story tracks."""
        return _aside("idle", children)

    def mood(self, children: Children) -> ast.Aside:
        """`Mira and Ravi are hungry.`: the agents as one list."""
        (agents,) = (c for c in children if isinstance(c, tuple))
        return ast.Aside("idle", (agents[0].span[0], _span(children)[1]), agents)

    def ring(self, children: Children) -> ast.Aside:
        return ast.Aside("ring", _span(children))

    def put(self, children: Children) -> ast.Put | ast.Hide:
        """`puts`, `places`, `drops`, …; `hides` is a put that only the one who hides it sees."""
        agent, obj, container = _names(children)
        if _hiding(_verb(children)):
            return ast.Hide(agent, obj, container, _span(children))
        return ast.Put(agent, obj, container, _span(children), _at(children))

    def put_away(self, children: Children) -> ast.Put | ast.Hide:
        """`puts the coin away in the drawer`: a put; `puts the coin out in …` says something else."""
        away = next(c for c in children if isinstance(c, Token) and c.type == "OUT_AWAY")
        if str(away).lower() != "away":
            raise pointing_at(
                f"'put … {away} in' is not a put this story language reads",
                ast.Name(str(away), _columns(away)),
                expected="'away'",
                hint="write 'puts the coin in the drawer' or 'puts the coin away in the drawer'",
            )
        return self.put(children)

    def remove(self, children: Children) -> ast.Remove:
        agent, obj, container = _names(children)
        return ast.Remove(agent, obj, container, _span(children))

    def pick_up(self, children: Children) -> ast.Remove:
        agent, obj = _names(children)
        return ast.Remove(agent, obj, None, _span(children))

    def move(self, children: Children) -> ast.Move:
        agent, obj, *places = _names(children)
        source = places[0] if len(places) == 2 else None
        verbs = [str(c).lower() for c in children if _is(c, "MOVE") or _is(c, "MOVING")]
        carried = any("carr" in verb for verb in verbs) and any(_is(c, "INTO") for c in children)
        return ast.Move(agent, obj, source, places[-1], _span(children), carried, _at(children))

    def and_put_it(self, children: Children) -> ast.Move:
        """`Anne takes the marble out of the basket and puts it in the box.`: a move."""
        taken, *_, target = children
        put = _verb(children)
        if _hiding(put):
            raise pointing_at(
                "a hiding is a sentence of its own, not an 'and …' after taking something",
                ast.Name(str(put), _columns(put)),
                expected="'and puts it in …'",
                hint="write the hiding as a sentence of its own: 'Anne hides the marble in the box.'",
            )
        if not isinstance(taken, ast.Remove):
            raise pointing_at(
                "'and puts it in …' follows taking something out or picking it up",
                ast.Name(str(put), _columns(put)),
                expected="'takes the … out of …' or 'picks up the …' before 'and puts it in …'",
                hint="write the second action as a sentence of its own",
            )
        return ast.Move(taken.agent, taken.obj, taken.container, target, _span(children), at=_at(children))

    def and_leave(self, children: Children) -> ast.Together:
        """`Sally puts the marble in the basket and [then she] leaves.`: the action, then the leaving
        (of those named, a pronoun being the one who acted)."""
        action, *rest = children
        named = next((c for c in rest if isinstance(c, tuple)), ())
        leavers = tuple(action.agent if is_personal(agent) else agent for agent in named) or (action.agent,)
        rooms = [c for c in rest if isinstance(c, ast.Name)]
        span = _span([*named, *children])
        leaving = tuple(ast.Leave(agent, rooms[0] if rooms else None, span) for agent in leavers)
        return ast.Together((action, *leaving), span)

    def leave_and_enter(self, children: Children) -> ast.Together:
        """`Mira left the pantry and went into the sunroom.`: each named leaves, then enters."""
        (agents,) = (c for c in children if isinstance(c, tuple))
        *left, entered = [c for c in children if isinstance(c, ast.Name)]
        span = (agents[0].span[0], _span(children)[1])
        leaving = tuple(ast.Leave(agent, left[0] if left else None, span) for agent in agents)
        return ast.Together((*leaving, *(ast.Enter(agent, entered, span) for agent in agents)), span)

    def while_away(self, children: Children) -> ast.Together:
        """`While Sally is away, Anne moves the marble.`: the sentence, then the check that Sally was away."""
        statement = children[-1]
        acting = (ast.Put, ast.Hide, ast.Remove, ast.Move, ast.Look)
        actor = statement.agent if isinstance(statement, acting) else None
        absent = ast.Away(_agents(children)[0], actor, _span(children[:3]))
        parts = statement.statements if isinstance(statement, ast.Together) else (statement,)
        return ast.Together((*parts, absent), _span(children))

    def saw_action(self, children: Children) -> ast.Together:
        """`Sally saw Anne put the marble in the basket.`: the action, then the check that Sally saw it;
        `Sally saw Sally put …` is refused (whoever acts sees it: the sentence means the action)."""
        seer, action = _agent(children[0]), children[-1]
        if seer.text.lower() == action.agent.text.lower():
            verb = _ACTING[type(action)]
            raise pointing_at(
                f"'{seer.text} saw {action.agent.text} …': whoever acts sees what they do",
                action.agent,
                hint=f"write '{action.agent.text} {verb} …', without '{seer.text} {children[1]}'",
            )
        return ast.Together((action, ast.Saw(seer, action.agent, _span(children[:2]))), _span(children))

    def away_after(self, children: Children) -> ast.Together:
        """`Anne moves the marble while Sally is away.`: read as `While Sally is away, Anne moves …`."""
        statement, rest = children[0], children[1:]
        return self.while_away([*rest, statement])

    def contains(self, children: Children) -> ast.Fact:
        container, obj = _of(children, ast.Name)
        return ast.Fact(obj, container, _span(children))

    def possession(self, children: Children) -> ast.Aside:
        return _aside("possession", children)

    def reach(self, children: Children) -> ast.Reach:
        agent, container = _names(children)
        return ast.Reach(agent, container, _span(children))

    def intent(self, children: Children) -> ast.Intent:
        speaker = _agents(children)
        obj = _of(children, ast.Name)[-1]
        return ast.Intent(speaker[0] if speaker else None, obj, _span(children))

    def fact(self, children: Children) -> ast.Fact:
        obj, container = _of(children, ast.Name)
        return ast.Fact(obj, container, _span(children), _at(children))

    def presence(self, children: Children) -> ast.Presence:
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        room = _of(children, ast.Name)[-1]
        return ast.Presence(group, room, (group[0].span[0], room.span[1]))

    def witnessed(self, children: Children) -> ast.Observed:
        action, clause = children
        if isinstance(action, ast.Hide):
            raise pointing_at(
                "a hiding is seen by no one but the one who hides it, so no one else witnesses it",
                action.agent,
                expected="'puts' for an action that witnesses see",
                hint=f"'{action.agent.text} puts the {action.obj.text} in the {action.container.text}, "
                "and … witnessed it.'",
            )
        return ast.Observed(action, clause.value.witnesses, clause.value.seen, _span([action, clause]))

    def secretly(self, children: Children) -> ast.Observed | ast.Hide:
        """`Secretly, Sally moves the marble.`: seen by no one but Sally (as a hiding always is)."""
        (action,) = (c for c in children if not isinstance(c, Token))
        if isinstance(action, ast.Hide):
            return action
        return self.witnessed([action, _Spanned(_Witnesses((), True), _span(children))])

    def unseen_by(self, children: Children) -> ast.Observed:
        """`… while Anne is not looking`, `Without Anne noticing, …`: seen by all who see the actor
        but those named (`…, but Anne did not see it`)."""
        group = next((c for c in children if isinstance(c, tuple)), None) or tuple(_agents(children))
        (action,) = (c for c in children if not isinstance(c, (Token, tuple)))
        return self.witnessed([action, _Spanned(_Witnesses(group, False), _span([*group, *children]))])

    def witnesses(self, children: Children) -> _Spanned[_Witnesses]:
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        seen = not any(isinstance(t, Token) and t.type == "NOT" for t in children)
        return _Spanned(_Witnesses(group, seen), _span([*group, *children]))

    def noticed(self, children: Children) -> ast.Noticed:
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        return ast.Noticed(group, children[-1], _span([*group, *children]))

    # ------------------------------------------------------------ the classic tasks as people tell them
    def facts(self, children: Children) -> ast.Together:
        """`The marble is in the basket and the ball is in the box.`: a fact for each clause, in order."""
        clauses: list[Children] = [[]]
        for child in children:
            if _is(child, "AND"):
                clauses.append([])
            else:
                clauses[-1].append(child)
        span = _span(children)
        return ast.Together(tuple(_clause_fact(clause, span) for clause in clauses), span)

    def facts_each(self, children: Children) -> ast.Together:
        """`The marble and the ball are in the box.`: a fact for each object, in order."""
        *objects, container = _of(children, ast.Name)
        span, at = _span(children), _at(children)
        return ast.Together(tuple(ast.Fact(obj, container, span, at) for obj in objects), span)

    def nested_fact(self, children: Children) -> ast.Together:
        """`The cube is in the box in the kitchen.`: the cube in the box, the box in the kitchen."""
        obj, container, room = _of(children, ast.Name)
        span, at = _span(children), _at(children[: children.index(container)])
        placed = ast.Fact(container, room, span, room=True)
        return ast.Together((ast.Fact(obj, container, span, at), placed), span)

    def puts(self, children: Children) -> ast.Together:
        """`Sally puts the marble and the ball in the basket.`: a put of each, in order."""
        agent, *objects, container = _names(children)
        span, at = _span(children), _at(children)
        if _hiding(_verb(children)):
            return ast.Together(tuple(ast.Hide(agent, obj, container, span) for obj in objects), span)
        return ast.Together(tuple(ast.Put(agent, obj, container, span, at) for obj in objects), span)

    def put_back(self, children: Children) -> ast.PutBack:
        agent, obj = _names(children)
        return ast.PutBack(agent, obj, _span(children))

    def put_back_and_leave(self, children: Children) -> ast.Together:
        """`Anne puts the marble back and leaves.`: the put back, then her leaving."""
        at = next(i for i, c in enumerate(children) if _is(c, "BACK_END"))
        return self.and_leave([self.put_back(children[: at + 1]), *children[at + 1 :]])

    def opening(self, children: Children) -> ast.Aside:
        """`Anne opens the tube.`: the engine models no lids, so it changes no belief (a look does)."""
        return _aside("opening", children)

    def open_and_look(self, children: Children) -> ast.Together:
        """`Anne opens the tube and looks inside.`: the opening, then a look into what she opened."""
        opened = self.opening(children[:3])
        agent, container = opened.mentioned_agents[0], opened.mentioned_things[0]
        return ast.Together((opened, ast.Look(agent, container, _span(children))), _span(children))

    def going_away(self, children: Children) -> ast.Leave | ast.Together:
        """`Maxi goes out to the playground.`, `Sally goes home.`: a leaving; where to is out of the story."""
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        span = _span([*group, *children])
        each = tuple(ast.Leave(agent, None, span, out=True) for agent in group)
        return each[0] if len(each) == 1 else ast.Together(each, span)

    def going_to(self, children: Children) -> ast.GoTo | ast.Together:
        """`Maxi goes to the playground.`: a going for each agent named (`tomcli.story.sentences.events`)."""
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        (place,) = _of(children, ast.Name)
        span = _span([*group, *children])
        each = tuple(ast.GoTo(agent, place, span) for agent in group)
        return each[0] if len(each) == 1 else ast.Together(each, span)

    def saw_that(self, children: Children) -> ast.Noticed:
        """`Both Sally and Anne saw that the marble is in the basket.`: a fact seen by those named."""
        group = tuple(_agents(children[: next(i for i, c in enumerate(children) if _is(c, "SEE"))]))
        return ast.Noticed(group, children[-1], _span([*group, *children]))

    def saw_in(self, children: Children) -> ast.Noticed:
        """`Sally and Anne saw the marble in the basket.`: as `… saw that the marble is in the basket`."""
        obj, container = _of(children, ast.Name)
        return self.saw_that([*children[:-2], ast.InProp(obj, container, span=_span([obj, container]))])

    def prior(self, children: Children) -> ast.Prior:
        """`Everyone thinks [that] there are smarties in the tube.`: where all believe something is."""
        claim = children[-1]
        if isinstance(claim, ast.Name):  # `… there are smarties in the tube`
            obj, container = _of(children, ast.Name)
            return ast.Prior(obj, container, _span(children))
        if isinstance(claim, ast.InProp) and not claim.negated:
            return ast.Prior(claim.obj, claim.container, _span(children))
        everyone = children[0]
        raise pointing_at(
            "a belief everyone holds from the start says where something is",
            ast.Name(str(everyone), _columns(everyone)),
            expected="'Everyone thinks there are smarties in the tube.'",
            hint="say where all believe it is: 'Everyone thinks the smarties are in the tube.'",
        )

    # ------------------------------------------------------------ watching, telling, trust
    def secret_watch(self, children: Children) -> ast.Watch:
        watcher, watched = _agents(children)
        return ast.Watch(watcher, watched, secret=True, span=_span(children))

    def watch(self, children: Children) -> ast.Watch:
        watcher, watched = _agents(children)
        return ast.Watch(watcher, watched, secret=False, span=_span(children))

    def stop_watching(self, children: Children) -> ast.StopWatching:
        watcher, *watched = _agents(children)
        return ast.StopWatching(watcher, watched[0] if watched else None, _span(children))

    def tell(self, children: Children) -> ast.Tell:
        listeners: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        return ast.Tell(_agents(children)[0], listeners, children[-1], _span(children))

    def secret_tell(self, children: Children) -> ast.Tell:
        told = self.tell(children)
        return ast.Tell(told.speaker, told.listeners, told.claim, told.span, ast.Way.secretly)

    def write_tell(self, children: Children) -> ast.Tell:
        """`Anne writes to Sally that …`: a telling that needs no meeting."""
        told = self.tell(children)
        return ast.Tell(told.speaker, told.listeners, told.claim, told.span, ast.Way.apart)

    def call(self, children: Children) -> ast.Aside:
        """`Anne phones Sally.`: a call in which nothing is told changes no belief."""
        called: tuple[ast.Name, ...] = children[-1]
        return ast.Aside("call", _span([*children[:-1], *called]), (*_agents(children), *called))

    def call_tell(self, children: Children) -> ast.Tell:
        """`Anne phones Sally and tells her that …`: the one told is the one called."""
        caller, callee, *hearer = _agents(children)
        if hearer and hearer[0].text.lower() != callee.text.lower():
            raise pointing_at(
                f"{caller.text} phoned {callee.text}, so cannot tell {hearer[0].text} on that call",
                hearer[0],
                hint=f"write '{caller.text} phones {hearer[0].text} and tells them that …'",
            )
        return ast.Tell(caller, (callee,), children[-1], _span(children), ast.Way.apart)

    def announce(self, children: Children) -> ast.Tell:
        return ast.Tell(_agents(children)[0], (), children[-1], _span(children))

    def trust(self, children: Children) -> ast.Trust:
        policy = str(children[-1]).lower()
        if policy.startswith("every"):
            return ast.Trust(ast.TrustPolicy.everyone, _span(children))
        if policy.startswith("no"):
            return ast.Trust(ast.TrustPolicy.nobody, _span(children))
        return ast.Trust(ast.TrustPolicy.hitom, _span(children))

    # ------------------------------------------------------------ questions
    # Question nodes keep no columns; each rule hands `asked` its node with the columns it covers.
    def asked(self, children: Children) -> ast.Asked:
        question: _Spanned[ast.Question] = children[0]
        expected = children[1] if len(children) > 1 else None
        return ast.Asked(question.value, expected, question.span)

    def where_is(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.Where((), _of(children, ast.Name)[-1]), _span(children))

    def where_was(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.WhereWas(_of(children, ast.Name)[-1]), _span(children))

    def where_before_put(self, children: Children) -> _Spanned[ast.Question]:
        (agent,) = _agents(children)
        return _Spanned(ast.WhereBefore(agent, _things(children)[0]), _span(children))

    def where_put(self, children: Children) -> _Spanned[ast.Question]:
        (agent,) = _agents(children)
        return _Spanned(ast.WherePut(agent, _of(children, ast.Name)[-1]), _span(children))

    def where_believes(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.Where(_believers(children), _things(children)[-1]), _span(children))

    def where_looks(self, children: Children) -> _Spanned[ast.Question]:
        believers = _believers(children) + tuple(_agents(children))
        return _Spanned(ast.Where(believers, _things(children)[-1], looks=True), _span(children))

    def where_each(self, children: Children) -> _Spanned[ast.Question]:
        each = ast.Where(_believers(children), _things(children)[-1])
        return _Spanned(ast.WhereEach(tuple(_agents(children)), each), _span(children))

    def where_each_looks(self, children: Children) -> _Spanned[ast.Question]:
        each = ast.Where((), _things(children)[-1], looks=True)
        return _Spanned(ast.WhereEach(tuple(_agents(children)), each), _span(children))

    # ------------------------------------------------------------ more hands' wordings of the benchmarks
    def move_to_placed(self, children: Children) -> ast.Together:
        """`Mira moved the pear to the box in the pantry.`: the box in the pantry (refused if the story
        has it elsewhere), then the move."""
        *moved, _in, room = children
        move, span = self.move(moved), _span(children)
        return ast.Together((ast.Fact(move.target, room, span, room=True), move), span)

    def where_believes_according(self, children: Children) -> _Spanned[ast.Question]:
        """`According to Mira, where is the pear?`: where Mira thinks it is (`… where does Ravi think
        the pear is?`: where Mira thinks Ravi thinks it is)."""
        (agent,) = _agents(children)
        return _Spanned(ast.Where((agent, *_believers(children)), _things(children)[-1]), _span(children))

    def where_before(self, children: Children) -> _Spanned[ast.Question]:
        """`Where was the pear before?`: before which event the sentence does not say, so it is refused."""
        before = next(c for c in children if _is(c, "BEFORE"))
        obj = _things(children)[-1].text
        raise pointing_at(
            "'before' does not say before which event",
            ast.Name(str(before), _columns(before)),
            expected="'at the beginning' or 'now'",
            hint=f"ask 'Where was the {obj} at the beginning?' or 'Where is the {obj} now?'",
        )

    def whether(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.Whether(_believers(children), children[-1]), _span(children))

    def whether_sees(self, children: Children) -> _Spanned[ast.Question]:
        observer, observed = _agents(children)
        return _Spanned(ast.Whether((), ast.SeesProp(observer, observed)), _span(children))

    def whether_knows(self, children: Children) -> _Spanned[ast.Question]:
        agent = _agents(children)[-1]
        knows = ast.Knows(_believers(children), agent, _things(children)[-1])
        return _Spanned(knows, _span(children))

    def who_knows(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.WhoKnows(_things(children)[-1]), _span(children))

    def whether_knows_that(self, children: Children) -> _Spanned[ast.Question]:
        agent = _agents(children)[0]
        knows = ast.KnowsThat(_believers(children), agent, children[-1])
        return _Spanned(knows, _span(children))

    def where_agent(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.InRoom(_agents(children)[0], None), _span(children))

    def who_in(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.InRoom(None, _of(children, ast.Name)[-1]), _span(children))

    def whether_present(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.InRoom(_agents(children)[0], _of(children, ast.Name)[-1]), _span(children))

    def whether_in_according(self, children: Children) -> _Spanned[ast.Question]:
        """`Is the pear in the box according to Mira?`: whether Mira believes it is there."""
        (agent,) = _agents(children)
        obj, container = _things(children)
        return _Spanned(ast.Whether((agent,), ast.InProp(obj, container)), _span(children))

    def whether_in(self, children: Children) -> _Spanned[ast.Question]:
        obj, container = _of(children, ast.Name)
        return _Spanned(ast.Whether((), ast.InProp(obj, container)), _span(children))

    def what_in(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.WhatIn(_believers(children), _things(children)[-1]), _span(children))

    def who(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.Who(_believers(children), children[-1]), _span(children))

    def which_looks(self, children: Children) -> _Spanned[ast.Question]:
        """`Which box will Sally look in [for the marble]?`: where she will look (for the one object)."""
        believers = _believers(children)
        agent = _agents(children)[-1]
        things = _things(children)[1:]  # the first is the noun after "which"
        if things:
            return _Spanned(ast.Where((*believers, agent), things[0], looks=True), _span(children))
        return _Spanned(ast.LookingIn(believers, agent), _span(children))

    def looking_in(self, children: Children) -> _Spanned[ast.Question]:
        """`Where will Sally look?`: where she will look for the one object the story has."""
        return _Spanned(ast.LookingIn(_believers(children), _agents(children)[-1]), _span(children))

    def whether_knows_belief(self, children: Children) -> _Spanned[ast.Question]:
        """`Does Anne know that Sally thinks p?`: the believers after "know" hold p, and Anne knows it."""
        at = next(i for i, c in enumerate(children) if _is(c, "KNOW"))
        agent = _agents(children[:at])[-1]
        knows = ast.KnowsThat(_believers(children[:at]), agent, children[-1], _believers(children[at:]))
        return _Spanned(knows, _span(children))

    def whether_knows_knowing(self, children: Children) -> _Spanned[ast.Question]:
        """`Does Anne know that Sally [does not] know(s) where c is?`; `Does Anne think Sally does not
        know where c is?` (the one agent outside the believers is the one who knows or not)."""
        *knowing, knower = _agents(children)
        negated = any(_is(c, "NOT") for c in children)
        knows = ast.KnowsKnowing(
            _believers(children), knowing[0] if knowing else None, knower, _things(children)[-1], negated
        )
        return _Spanned(knows, _span(children))

    def whether_knows_where_belief(self, children: Children) -> _Spanned[ast.Question]:
        """`Does Anne know where Sally thinks the marble is?`: whether Anne's belief about Sally's is true."""
        at = next(i for i, c in enumerate(children) if _is(c, "KNOW"))
        agent = _agents(children[:at])[-1]
        knows = ast.Knows(_believers(children[:at]), agent, _things(children)[-1], _believers(children[at:]))
        return _Spanned(knows, _span(children))

    def who_has(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.WhoHas(_of(children, ast.Name)[0]), _span(children))

    def who_saw(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.WhoSaw(children[-1]), _span(children))

    def who_put(self, children: Children) -> _Spanned[ast.Question]:
        obj, *container = _of(children, ast.Name)
        return _Spanned(ast.WhoPut(obj, container[0] if container else None), _span(children))

    def why_believes(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.Why(_believers(children), children[-1]), _span(children))

    def why_is(self, children: Children) -> _Spanned[ast.Question]:
        obj, container = _of(children, ast.Name)
        return _Spanned(ast.Why((), ast.InProp(obj, container, span=_span(children))), _span(children))

    def why_is_not(self, children: Children) -> _Spanned[ast.Question]:
        obj, container = _of(children, ast.Name)
        return _Spanned(ast.Why((), ast.InProp(obj, container, True, _span(children))), _span(children))

    def why_looks(self, children: Children) -> _Spanned[ast.Question]:
        """`Why will A look for c in b?`: A believes c is in b."""
        believers = _believers(children) + tuple(_agents(children))
        obj, container = _things(children)[-2:]
        return _Spanned(ast.Why(believers, ast.InProp(obj, container)), _span(children))

    def why_last(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.Why((), None), _span(children))

    # ------------------------------------------------------------ desires, attitudes and goals
    def desire(self, children: Children) -> ast.Desire:
        agent, obj = _names(children)
        return ast.Desire(agent, obj, _span(children))

    def enter_and_want(self, children: Children) -> ast.Together:
        """`Sally comes back and [she] wants to play with her marble.`: the coming, then the desire of
        each one named after `and` (a pronoun being those who came), or else of each who came."""
        cut = next(i for i, c in enumerate(children) if _is(c, "AND"))
        entered = self.enter(children[:cut])
        comers = entered.statements if isinstance(entered, ast.Together) else (entered,)
        came = [e.agent for e in comers if isinstance(e, ast.Enter)]
        named = next((c for c in children[cut:] if isinstance(c, tuple)), ())
        wanting = [who for agent in named for who in (came if is_personal(agent) else [agent])] or came
        obj, span = _of(children[cut:], ast.Name)[-1], _span(children)
        return ast.Together((*comers, *(ast.Desire(agent, obj, span) for agent in wanting)), span)

    def expected_back(self, children: Children) -> ast.ExpectedBack:
        return ast.ExpectedBack(_agents(children)[0], _span(children))

    def wait_for(self, children: Children) -> ast.WaitFor:
        waiter, awaited = _agents(children)
        return ast.WaitFor(waiter, awaited, _span(children))

    def whether_likes(self, children: Children) -> _Spanned[ast.Question]:
        """`Does Anne like the apple?`; `Does Anne hate the apple?` asks the same, its answer turned."""
        (agent,) = _agents(children)
        feeling = next(str(c) for c in children if isinstance(c, Token) and c.type == "LIKE")
        return _Spanned(ast.Likes(agent, _things(children)[-1], _dislikes(feeling)), _span(children))

    def what_will_do(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.WhatWillDo(_agents(children)[0]), _span(children))

    def goal(self, children: Children) -> ast.Goal:
        clauses = (c.value if isinstance(c, _Spanned) else c for c in children if not isinstance(c, Token))
        wanted = tuple(c if isinstance(c, ast.Wanted | _Told) else ast.Wanted(c) for c in clauses)
        return ast.Goal(tuple(c.what(wanted) if isinstance(c, _Told) else c for c in wanted))

    def not_knows_told(self, children: Children) -> ast.Wanted | _Told:
        """`Sally does not know that Anne was told [where c is]`: without where, what the goal's other
        clauses say Anne should believe (`Anne believes c is in b and …`), Anne's belief of it."""
        knower, told = _agents(children)
        things = _things(children)
        if things:
            return ast.Wanted(
                ast.KnowsKnowing(_believers(children), knower, told, things[-1], False), negated=True
            )
        return _Told(_believers(children), knower, told)

    def not_knows(self, children: Children) -> ast.Wanted:
        return ast.Wanted(self.whether_knows(children).value, negated=True)

    def not_knows_that(self, children: Children) -> ast.Wanted:
        return ast.Wanted(self.whether_knows_that(children).value, negated=True)

    def not_believes(self, children: Children) -> ast.Wanted:
        """`[B believes] Anne does not believe that [C believes] p`: the chain with Anne in its place."""
        agent = next(i for i, c in enumerate(children) if isinstance(c, Token) and c.type == "AGENT")
        believers = (*_believers(children[:agent]), _agents(children)[0], *_believers(children[agent:]))
        return ast.Wanted(ast.Whether(believers, children[-1]), negated=True)

    def will_look_in(self, children: Children) -> ast.Wanted:
        """`Anne will look for the marble in box 2`: she believes it is there (Section 6.3's reach)."""
        believers = (*_believers(children), _agents(children)[-1])
        obj, container = _things(children)[-2:]
        return ast.Wanted(ast.Whether(believers, ast.InProp(obj, container)))

    def desires_met(self, children: Children) -> ast.Wanted:
        return ast.Wanted(ast.DesiresMet(_things(children)[0]))

    def every_desire_met(self, children: Children) -> ast.Wanted:
        return ast.Wanted(ast.DesiresMet(None))

    def everyone_knows(self, children: Children) -> ast.Wanted:
        return ast.Wanted(ast.EveryoneKnows(_things(children)[-1]))

    def fact_goal(self, children: Children) -> ast.Wanted:
        return ast.Wanted(ast.Whether((), children[-1]))

    def formal(self, children: Children) -> _Spanned[ast.Question]:
        formula: _Spanned[f.Formula] = children[0]
        return _Spanned(ast.Formal(formula.value), formula.span)

    def in_prop(self, children: Children) -> ast.InProp:
        obj, container = _of(children, ast.Name)
        return ast.InProp(obj, container, span=_span(children))

    def not_in_prop(self, children: Children) -> ast.InProp:
        obj, container = _of(children, ast.Name)
        return ast.InProp(obj, container, negated=True, span=_span(children))

    def sees_prop(self, children: Children) -> ast.SeesProp:
        observer, observed = _agents(children)
        return ast.SeesProp(observer, observed, span=_span(children))

    # ------------------------------------------------------------ expectations
    def expectation(self, children: Children) -> ast.Expected:
        values = [c for c in children if not (isinstance(c, Token) and c.type in ("EXPECT", "AND"))]
        said = [str(v)[1:-1] for v in values if isinstance(v, Token) and v.type == "SAID"]
        if said:
            return ast.Said(" ".join(said))
        flat = [v if isinstance(v, tuple) else (str(v),) for v in values]
        if len(flat) == 1 and len(flat[0]) == 1:
            meaning = vocabulary.answer(flat[0][0])
            if meaning is not None:
                return meaning
        return tuple(flat)

    def expected_tuple(self, children: Children) -> tuple[str, ...]:
        return tuple(str(c) for c in children)

    # ------------------------------------------------------------ formal queries
    # Formulas keep no columns either: each piece travels up `_Spanned`, covering its tokens and names.
    def term(self, children: Children) -> _Spanned[f.Term]:
        return _Spanned(_term(children[0]), _span(children))

    def predicate_atom(self, children: Children) -> _Spanned[f.Formula]:
        return _Spanned(f.Atom(str(children[0]), tuple(_values(children))), _span(children))

    def sees_atom(self, children: Children) -> _Spanned[f.Formula]:
        observer, observed = _values(children)
        return _Spanned(f.Sees(observer, observed), _span(children))

    def negation(self, children: Children) -> _Spanned[f.Formula]:
        (operand,) = _values(children)
        return _Spanned(f.Not(operand), _span(children))

    def belief(self, children: Children) -> _Spanned[f.Formula]:
        agent = str(children[0])[2:]
        (operand,) = _values(children)
        believer = f.Var(agent) if f.VARIABLE_NAME.match(agent) else agent
        return _Spanned(f.Believes(believer, operand), _span(children))

    def and_chain(self, children: Children) -> _Spanned[f.Formula]:
        return _fold(children, f.And)

    def or_chain(self, children: Children) -> _Spanned[f.Formula]:
        return _fold(children, f.Or)

    def iff_chain(self, children: Children) -> _Spanned[f.Formula]:
        return _fold(children, f.Iff)

    def implies(self, children: Children) -> _Spanned[f.Formula]:
        return _fold(children, f.Implies)


def _dislikes(feeling: str) -> bool:
    """Is this `FEEL` or `LIKE` word a disliking (`hates`, `dislikes`, `despised`)?"""
    return re.match(r"(dis|hat|desp|detest)", feeling, re.IGNORECASE) is not None


def _aside(kind: str, children: Children) -> ast.Aside:
    """A sentence that changes no belief, with the agents and things it names (a pronoun's candidates)."""
    return ast.Aside(kind, _span(children), tuple(_agents(children)), tuple(_of(children, ast.Name)))


def _fold(children: Children, kind: type[f.And | f.Or | f.Iff | f.Implies]) -> _Spanned[f.Formula]:
    """`a & b & c` as `(a & b) & c`; a chain of one is that one."""
    result, *rest = _values(children)
    for operand in rest:
        result = kind(result, operand)
    return _Spanned(result, _span(children))
