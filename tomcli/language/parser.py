"""The parser: `grammar/tom.lark`, built once, and the one Transformer that turns it into AST.

The transformer runs inside the LALR parser (no parse tree is built), so a question
nested thousands of beliefs deep costs no recursion.  It keeps no state between rules:
what a rule needs of its children (a question's columns, say) travels up with them.
"""

from __future__ import annotations

import hashlib
import re
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from enum import Enum
from functools import cache, lru_cache
from pathlib import Path
from typing import Any, Generic, TypeVar, cast

import lark
from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from tomcli.cache import private_cache_home, safe_to_load
from tomcli.errors import TomError, pointing_at
from tomcli.language import ast, vocabulary
from tomcli.language.node import Node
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


# Capitalised words the grammar would read as agents' names, but that name no one the story can know.
# `He`, `She`, `They` open a story sentence about the agent the sentence before names (`Referring`);
# the others, and these in a question, are refused rather than taken for new agents.
PERSONAL = frozenset({"He", "She", "They"})
PRONOUNS = frozenset({"he", "she", "they", "him", "her", "them", "it", "we", "you"})
_PERSONAL_WORD = re.compile(r"\b(He|She|They)\b")


def _agent(token: Token) -> ast.Name:
    """An agent's name as written; a pronoun other than `PERSONAL` is refused, not taken for a new agent."""
    name = ast.Name(str(token), _columns(token))
    if name.text.lower() in PRONOUNS and name.text not in PERSONAL:
        raise unknown_pronoun(name)
    return name


def unknown_pronoun(name: ast.Name, named: str = "") -> TomError:
    """`She` where no agent can be meant: `named`, what the sentence before names, if it names several."""
    return pointing_at(
        f"'{name.text}' is a pronoun, and the story does not say whom it means{named}",
        name,
        expected="an agent's name",
        hint="write the agent's name: 'Sally leaves.'",
    )


def _referring(items: tuple[ast.Item, ...]) -> tuple[ast.Item, ...]:
    """Story sentences with `He`, `She` or `They` for an agent marked `Referring`; such a question refused."""
    marked: list[ast.Item] = []
    for item in items:
        pronoun = next((n for n in ast.names_in(item) if n.text in PERSONAL), None)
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


Moving = TypeVar("Moving", ast.Enter, ast.Leave)


def _each(kind: type[Moving], children: Children) -> Moving | ast.Together:
    """`Sally enters.`, or `Liam, Jack and Hannah entered the pantry.`: the sentence for each."""
    group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
    rooms = _of(children, ast.Name)
    span = _span([*group, *children])
    each: tuple[Moving, ...] = tuple(kind(agent, rooms[0] if rooms else None, span) for agent in group)
    return each[0] if len(each) == 1 else ast.Together(each, span)


@dataclass(frozen=True, slots=True)
class _Witnesses:
    """A witness clause on its way up to its action: `and Amir witnessed it` (seen) or `did not`."""

    witnesses: tuple[ast.Name, ...]
    seen: bool


class _Believer(ast.Name):
    """Marks an agent that heads a `believes [that]` clause."""

    __slots__ = ()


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
        return ast.Name(" ".join(map(str, children)), _span(children))

    def thing(self, children: Children) -> ast.Name:
        return _of(children, ast.Name)[0]

    room = thing

    def believer(self, children: Children) -> _Believer:
        agent = _agent(children[0])
        return _Believer(agent.text, agent.span)

    def agents(self, children: Children) -> tuple[ast.Name, ...]:
        return tuple(_agents(children))

    # ------------------------------------------------------------ statements
    def enter(self, children: Children) -> ast.Enter | ast.Together:
        return _each(ast.Enter, children)

    def leave(self, children: Children) -> ast.Leave | ast.Together:
        return _each(ast.Leave, children)

    def look(self, children: Children) -> ast.Look:
        agent, container = _names(children)
        return ast.Look(agent, container, _span(children))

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
        return ast.Aside("liking", _span(children))

    def sighting(self, children: Children) -> ast.Aside:
        return ast.Aside("sighting", _span(children))

    def loss(self, children: Children) -> ast.Aside:
        return ast.Aside("loss", _span(children))

    def ring(self, children: Children) -> ast.Aside:
        return ast.Aside("ring", _span(children))

    def put(self, children: Children) -> ast.Put:
        agent, obj, container = _names(children)
        return ast.Put(agent, obj, container, _span(children))

    def remove(self, children: Children) -> ast.Remove:
        agent, obj, container = _names(children)
        return ast.Remove(agent, obj, container, _span(children))

    def pick_up(self, children: Children) -> ast.Remove:
        agent, obj = _names(children)
        return ast.Remove(agent, obj, None, _span(children))

    def move(self, children: Children) -> ast.Move:
        agent, obj, *places = _names(children)
        source = places[0] if len(places) == 2 else None
        return ast.Move(agent, obj, source, places[-1], _span(children))

    def and_put_it(self, children: Children) -> ast.Move:
        """`Anne takes the marble out of the basket and puts it in the box.`: a move."""
        taken, *_, target = children
        if not isinstance(taken, ast.Remove):
            put = next(c for c in children if isinstance(c, Token) and c.type == "PUT")
            raise pointing_at(
                "'and puts it in …' follows taking something out or picking it up",
                ast.Name(str(put), _columns(put)),
                expected="'takes the … out of …' or 'picks up the …' before 'and puts it in …'",
                hint="write the second action as a sentence of its own",
            )
        return ast.Move(taken.agent, taken.obj, taken.container, target, _span(children))

    def and_leave(self, children: Children) -> ast.Together:
        """`Sally puts the marble in the basket and leaves.`: the action, then her leaving."""
        action, *rest = children
        rooms = [c for c in rest if isinstance(c, ast.Name)]
        span = _span(children)
        return ast.Together((action, ast.Leave(action.agent, rooms[0] if rooms else None, span)), span)

    def while_away(self, children: Children) -> ast.Together:
        """`While Sally is away, Anne moves the marble.`: the sentence, then the check that Sally was away."""
        statement = children[-1]
        actor = statement.agent if isinstance(statement, (ast.Put, ast.Remove, ast.Move, ast.Look)) else None
        absent = ast.Away(_agents(children)[0], actor, _span(children[:3]))
        parts = statement.statements if isinstance(statement, ast.Together) else (statement,)
        return ast.Together((*parts, absent), _span(children))

    def away_after(self, children: Children) -> ast.Together:
        """`Anne moves the marble while Sally is away.`: read as `While Sally is away, Anne moves …`."""
        statement, rest = children[0], children[1:]
        return self.while_away([*rest, statement])

    def contains(self, children: Children) -> ast.Fact:
        container, obj = _of(children, ast.Name)
        return ast.Fact(obj, container, _span(children))

    def possession(self, children: Children) -> ast.Aside:
        return ast.Aside("possession", _span(children))

    def reach(self, children: Children) -> ast.Reach:
        agent, container = _names(children)
        return ast.Reach(agent, container, _span(children))

    def intent(self, children: Children) -> ast.Intent:
        speaker = _agents(children)
        obj = _of(children, ast.Name)[-1]
        return ast.Intent(speaker[0] if speaker else None, obj, _span(children))

    def fact(self, children: Children) -> ast.Fact:
        obj, container = _of(children, ast.Name)
        return ast.Fact(obj, container, _span(children))

    def presence(self, children: Children) -> ast.Presence:
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        room = _of(children, ast.Name)[-1]
        return ast.Presence(group, room, (group[0].span[0], room.span[1]))

    def witnessed(self, children: Children) -> ast.Observed:
        action, clause = children
        return ast.Observed(action, clause.value.witnesses, clause.value.seen, _span([action, clause]))

    def witnesses(self, children: Children) -> _Spanned[_Witnesses]:
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        seen = not any(isinstance(t, Token) and t.type == "NOT" for t in children)
        return _Spanned(_Witnesses(group, seen), _span([*group, *children]))

    def noticed(self, children: Children) -> ast.Noticed:
        group: tuple[ast.Name, ...] = next(c for c in children if isinstance(c, tuple))
        return ast.Noticed(group, children[-1], _span([*group, *children]))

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

    def whether_in(self, children: Children) -> _Spanned[ast.Question]:
        obj, container = _of(children, ast.Name)
        return _Spanned(ast.Whether((), ast.InProp(obj, container)), _span(children))

    def what_in(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.WhatIn(_believers(children), _things(children)[-1]), _span(children))

    def who(self, children: Children) -> _Spanned[ast.Question]:
        return _Spanned(ast.Who(_believers(children), children[-1]), _span(children))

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


def _fold(children: Children, kind: type[f.And | f.Or | f.Iff | f.Implies]) -> _Spanned[f.Formula]:
    """`a & b & c` as `(a & b) & c`; a chain of one is that one."""
    result, *rest = _values(children)
    for operand in rest:
        result = kind(result, operand)
    return _Spanned(result, _span(children))


class StoryParser:
    """The grammar, built once with a transformer of its own: `parse` gives a line's items."""

    def __init__(self) -> None:
        grammar = vocabulary.grammar_path().read_text(encoding="utf-8")
        self._lark = Lark(
            grammar,
            parser="lalr",
            lexer="contextual",
            transformer=StoryTransformer(),
            maybe_placeholders=False,
            cache=grammar_cache_path(grammar) or False,
        )

    def parse(self, text: str) -> tuple[ast.Item, ...]:
        """The items of one line; raises `TomError` with the column, what was expected and a hint."""
        try:
            # The transformer runs inside the parser, so this is what `start` built (Lark types it a tree).
            items = cast("tuple[ast.Item, ...]", self._lark.parse(text))
        except UnexpectedInput as error:
            raise syntax_error(text, error) from None
        except RecursionError:
            raise TomError(
                "this line nests too deeply to read", column=1, hint="split the question into smaller ones"
            ) from None
        return _referring(items) if _PERSONAL_WORD.search(text) else items


def grammar_cache_path(grammar: str) -> str | None:
    """Where Lark keeps the built parser between runs: the private user cache directory, one file
    per grammar, Lark and Python version (Lark checks the hash inside too).  None (build without a
    cache: slower, never unsafe) where there is no such directory or the file there may have been
    written by someone else, since loading it unpickles it; never Lark's own file in `$TMPDIR`,
    whose predictable name anyone could plant first."""
    folder = private_cache_home()
    if folder is None:
        return None
    key = f"{grammar}{lark.__version__}{sys.version_info[:2]}"
    path = folder / f"grammar-{hashlib.sha256(key.encode()).hexdigest()[:16]}.lark-cache"
    if not safe_to_load(path):
        return None
    if not path.exists():  # about to be built: the parsers of older grammars need not pile up
        _forget_old_parsers(folder)
    return str(path)


KEPT_PARSERS = 3  # built parsers of other grammars kept (other installed versions, other Pythons)


def _forget_old_parsers(folder: Path) -> None:
    """Remove all but the `KEPT_PARSERS` most recently written built parsers (another process may be
    removing them too: a file already gone is fine)."""

    def written(path: Path) -> float:
        try:
            return path.stat().st_mtime
        except OSError:
            return 0.0

    built = sorted(folder.glob("grammar-*.lark-cache"), key=written, reverse=True)
    for old in built[KEPT_PARSERS:]:
        old.unlink(missing_ok=True)


# ---------------------------------------------------------------- lines of one shape

# A line's shape: its digits all read as 0.  Every character class of the grammar's terminals
# holds all ten ASCII digits or none, and no pattern spells a digit (tests/language/test_shapes.py
# checks the grammar for it), so every regular expression, `\b` and lookahead included, matches
# the same way at the same place in two lines of one shape: the lexer gives the same tokens, but
# for the digits in their text, and the parser the same rules.  Two lines of one shape therefore
# parse to the same nodes, but for the digits of the names in them (flags and policies come from
# the rules and from keywords, which hold no digits).
_ZERO_DIGITS = str.maketrans("123456789", "000000000")
SHAPE_CACHE = 65536  # shapes remembered

Slices = tuple[tuple[int, int], ...]  # a name's tokens, as slices of its line
Read = Callable[[str], Any]  # a line of one shape -> a value as that line spells it


def shape_of(text: str, items: tuple[ast.Item, ...]) -> Read | None:
    """How every line of the shape of `text` reads: its items, with the names as that line spells
    them; None if the items hold text that is not a name's (an expectation, a formula)."""
    return _reader(items, text)


def _reader(value: Any, text: str) -> Read | None:
    if isinstance(value, ast.Name):
        slices = _spelling(text, value)
        if slices is None:
            return None
        kind, span = type(value), value.span
        if len(slices) == 1:
            ((start, end),) = slices
            return lambda line: kind(line[start:end], span)
        return lambda line: kind(" ".join([line[start:end] for start, end in slices]), span)
    if isinstance(value, ast.Asked) and value.expected is not None:
        return None  # an expected yes or no is the answer word's meaning: not read by shape
    if isinstance(value, Node):
        parts = _every(  # the columns (`span`) are the same on every line of the shape
            _constant(getattr(value, field)) if field == "span" else _reader(getattr(value, field), text)
            for field in value.fields
        )
        if parts is None:
            return None
        node = type(value)
        return lambda line: node(*[part(line) for part in parts])
    if isinstance(value, tuple):
        members = _every(_reader(part, text) for part in value)
        if members is None:
            return None
        return lambda line: tuple([member(line) for member in members])
    if value is None or isinstance(value, (bool, Enum)):
        return _constant(value)
    return None  # text outside a name: not read by shape


def _every(readers: Iterable[Read | None]) -> list[Read] | None:
    """The readers, unless one of them is None (something of the line not read by shape)."""
    known = list(readers)
    return None if any(reader is None for reader in known) else cast("list[Read]", known)


def _constant(value: Any) -> Read:
    return lambda line: value


def _spelling(text: str, name: ast.Name) -> Slices | None:
    """The slices of `text` whose tokens, joined by spaces, are the name (as the grammar's `name`
    rule joins them); None if the name is not spelled so within its columns."""
    start, end = name.span
    if start < 1:
        return None
    position, slices = start - 1, []
    for token in name.text.split(" "):
        while position < end - 1 and text[position].isspace():
            position += 1
        if not token or text[position : position + len(token)] != token:
            return None
        slices.append((position, position + len(token)))
        position += len(token)
    return tuple(slices) if position == end - 1 else None


class ShapeCache:
    """Parses lines, each shape once: a line of a known shape is read off the first one."""

    def __init__(self, parse: Callable[[str], tuple[ast.Item, ...]]) -> None:
        self._parse = parse
        self._shapes: dict[str, Read | None] = {}

    def parse(self, text: str) -> tuple[ast.Item, ...]:
        key = text.translate(_ZERO_DIGITS)
        read = self._shapes.get(key)
        if read is not None:
            return cast("tuple[ast.Item, ...]", read(text))
        items = self._parse(text)
        if key not in self._shapes and key != text:  # a line without digits is its shape's only line
            if len(self._shapes) > SHAPE_CACHE:
                self._shapes.clear()
            self._shapes[key] = shape_of(text, items)
        return items


@cache
def _story_parser() -> StoryParser:
    return StoryParser()


@cache
def _shapes() -> ShapeCache:
    return ShapeCache(_story_parser().parse)


@lru_cache(maxsize=65536)
def parse_line(text: str) -> tuple[ast.Item, ...]:
    """The items of one line of a story (none for a blank or comment line).

    Raises `TomError` with the column, what was expected and a hint.  Results are
    cached: stories repeat their sentences, and a known line need not be parsed again;
    a new line of a known shape (`ShapeCache`) is read off the first line of that shape.
    """
    return _shapes().parse(text)


# ---------------------------------------------------------------- syntax errors

# Where a lowercase word stands but an agent could: a line's or a question's opening.
_AGENT_MAY_STAND = {
    "AGENT",
    "THE",
    "WORD",
    "WHERE",
    "WHAT",
    "WHO",
    "DOES",
    "IS",
    "BELIEF",
    "PREDICATE",
    "SEES_FN",
    "NOT_OP",
    "_LPAR",
}


def _expected(terminals: set[str]) -> str:
    described = sorted({vocabulary.describe(t) for t in terminals})
    if len(described) > 8:
        described = [*described[:8], "…"]
    return ", ".join(described)


def syntax_error(text: str, error: UnexpectedInput) -> TomError:
    """Turn Lark's exception into a message a story writer understands."""
    found = _described(text, error)
    agent = _lowercase_agent(text)
    return replace(found, hint=f"agent names are capitalised: write '{agent}'") if agent else found


def _lowercase_agent(text: str) -> str | None:
    """`sally enters.`: a line that opens with a lowercase name and a verb means an agent: `Sally`."""
    first, _, rest = text.strip().partition(" ")
    if not (first.isalpha() and first.islower()) or first in vocabulary.KEYWORDS:
        return None
    rest = " ".join(rest.lower().split())
    fits = any(re.match(re.escape(form) + r"\b", rest) for form in vocabulary.verb_forms())
    return first.capitalize() if fits else None


def _described(text: str, error: UnexpectedInput) -> TomError:
    column = getattr(error, "column", None)
    if isinstance(error, UnexpectedEOF) or (
        isinstance(error, UnexpectedToken) and error.token.type == "$END"
    ):
        return TomError(
            "the sentence stops too early",
            column=len(text.rstrip()) + 1,
            expected=_expected(set(error.expected)),
            hint="finish the sentence, e.g. 'Sally puts the marble in the basket.'",
        )
    if isinstance(error, UnexpectedCharacters):
        position = error.pos_in_stream or 0
        char = text[position] if position < len(text) else ""
        if char.isupper():
            word = text[position:].split()[0]
            return TomError(
                f"unexpected capitalised word '{word}'",
                column=column,
                width=len(word),
                expected=_expected(set(error.allowed)),
                hint="object and container names are lowercase; agent names are capitalised",
            )
        if char.isalpha() or char.isdigit():
            word = text[position:].split()[0].rstrip(".?,")
            return TomError(
                f"unexpected word '{word}'",
                column=column,
                width=len(word),
                expected=_expected(set(error.allowed)),
                hint=_word_hint(word, set(error.allowed)),
            )
        return TomError(
            f"unexpected character {char!r}",
            column=column,
            expected=_expected(set(error.allowed)),
            hint="names use lowercase letters, digits, '_' and '-'; '#' starts a comment",
        )
    assert isinstance(error, UnexpectedToken)
    token = error.token
    word = str(token)
    expected = set(error.expected)
    hint: str | None
    if token.type == "AGENT" and "WORD" in expected:
        hint = f"object and container names are lowercase: write '{word.lower()}'"
    elif token.type == "WORD" and "AGENT" in expected and expected <= _AGENT_MAY_STAND:
        hint = f"agent names are capitalised: write '{word.capitalize()}'"
    else:
        hint = _word_hint(word, expected)
    return TomError(
        f"unexpected {'word' if word.strip() else 'token'} '{word}'",
        column=token.column,
        width=len(word),
        expected=_expected(expected),
        hint=hint,
    )


def _word_hint(word: str, expected: set[str]) -> str | None:
    """A "did you mean": first among the forms that fit here (`believe` after `does`), then any."""
    import difflib  # only a line with a slip needs it

    fitting = [form for terminal in sorted(expected) for form in vocabulary.forms(terminal)]
    close = difflib.get_close_matches(word.lower(), fitting, n=1, cutoff=0.6) or difflib.get_close_matches(
        word.lower(), vocabulary.SUGGESTED, n=1, cutoff=0.6
    )
    if close:
        return f"did you mean '{close[0]}'?"
    if expected & {"ENTER", "LEAVE", "PUT", "MOVE"}:
        return "a story sentence is e.g. 'Sally enters the room.' or 'Anne moves the marble to the box.'"
    return None
