"""The parser: `grammar/tom.lark`, built once, and the one Transformer that turns it into AST.

The transformer runs inside the LALR parser (no parse tree is built), so a question
nested thousands of beliefs deep costs no recursion.
"""

from __future__ import annotations

import difflib
from functools import cache, lru_cache
from pathlib import Path

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic import formulas as f

GRAMMAR_NAME = "tom.lark"


def grammar_path() -> Path:
    """The grammar inside the installed package, or at the top of a source checkout."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "grammar" / GRAMMAR_NAME, here.parent / "grammar" / GRAMMAR_NAME):
        if candidate.is_file():
            return candidate
    raise FileNotFoundError(f"cannot find {GRAMMAR_NAME} near {here}")


def _span(children: list) -> ast.Span:
    starts, ends = [], []
    for child in children:
        if isinstance(child, Token):
            starts.append(child.column)
            ends.append(child.end_column)
        elif isinstance(span := getattr(child, "span", None), tuple) and span[0]:
            starts.append(span[0])
            ends.append(span[1])
    return (min(starts), max(ends)) if starts else (0, 0)


def _of(children: list, kind: type) -> list:
    return [c for c in children if isinstance(c, kind)]


def _agents(children: list) -> list[ast.Name]:
    return [
        ast.Name(str(t), (t.column, t.end_column))
        for t in children
        if isinstance(t, Token) and t.type == "AGENT"
    ]


def _names(children: list) -> list[ast.Name]:
    """Every name in order, agents included."""
    out: list[ast.Name] = []
    for c in children:
        if isinstance(c, ast.Name):
            out.append(c)
        elif isinstance(c, Token) and c.type == "AGENT":
            out.append(ast.Name(str(c), (c.column, c.end_column)))
    return out


def _each(kind: type[ast.Enter] | type[ast.Leave], children: list) -> ast.Statement:
    """`Sally enters.`, or `Liam, Jack and Hannah entered the pantry.`: the sentence for each."""
    group = next(c for c in children if isinstance(c, tuple))
    rooms = _of(children, ast.Name)
    span = _span([*group, *children])
    each = tuple(kind(agent, rooms[0] if rooms else None, span) for agent in group)
    return each[0] if len(each) == 1 else ast.Together(each, span)


class _Believer(ast.Name):
    """Marks an agent that heads a `believes [that]` clause."""

    __slots__ = ()


def _believers(children: list) -> tuple[ast.Name, ...]:
    return tuple(ast.Name(b.text, b.span) for b in children if isinstance(b, _Believer))


def _term(value: ast.Name | Token) -> f.Term:
    text = str(value)
    if isinstance(value, ast.Name) and f.VARIABLE_NAME.match(text):
        return f.Var(text)
    return text


class StoryTransformer(Transformer):
    """Builds `tomcli.language.ast` nodes, and formulas for formal queries."""

    # ------------------------------------------------------------ shared pieces
    def start(self, children: list) -> tuple[ast.Item, ...]:
        return tuple(c for c in children if c is not None)

    def name(self, children: list) -> ast.Name:
        return ast.Name(" ".join(map(str, children)), _span(children))

    def thing(self, children: list) -> ast.Name:
        return _of(children, ast.Name)[0]

    room = thing

    def believer(self, children: list) -> _Believer:
        agent = children[0]
        return _Believer(str(agent), (agent.column, agent.end_column))

    def agents(self, children: list) -> tuple[ast.Name, ...]:
        return tuple(_agents(children))

    # ------------------------------------------------------------ statements
    def enter(self, children: list) -> ast.Enter | ast.Together:
        return _each(ast.Enter, children)

    def leave(self, children: list) -> ast.Leave | ast.Together:
        return _each(ast.Leave, children)

    def look(self, children: list) -> ast.Look:
        return ast.Look(*_names(children), span=_span(children))

    def setting(self, children: list) -> ast.Setting:
        word = next(t for t in children if t.type == "CONTAINERS")
        name = ast.Name(str(word), (word.column, word.end_column))
        return ast.Setting(name, any(t.type == "OPEN" for t in children), _span(children))

    def stay(self, children: list) -> ast.Stay:
        agent, room = _names(children)
        return ast.Stay(agent, room, _span(children))

    def liking(self, children: list) -> ast.Aside:
        return ast.Aside("liking", _span(children))

    def sighting(self, children: list) -> ast.Aside:
        return ast.Aside("sighting", _span(children))

    def loss(self, children: list) -> ast.Aside:
        return ast.Aside("loss", _span(children))

    def ring(self, children: list) -> ast.Aside:
        return ast.Aside("ring", _span(children))

    def put(self, children: list) -> ast.Put:
        return ast.Put(*_names(children), span=_span(children))

    def remove(self, children: list) -> ast.Remove:
        return ast.Remove(*_names(children), span=_span(children))

    def pick_up(self, children: list) -> ast.Remove:
        agent, obj = _names(children)
        return ast.Remove(agent, obj, None, _span(children))

    def move(self, children: list) -> ast.Move:
        names = _names(children)
        agent, obj, *places = names
        source = places[0] if len(places) == 2 else None
        return ast.Move(agent, obj, source, places[-1], _span(children))

    def reach(self, children: list) -> ast.Reach:
        return ast.Reach(*_names(children), span=_span(children))

    def intent(self, children: list) -> ast.Intent:
        speaker = _agents(children)
        obj = _of(children, ast.Name)[-1]
        return ast.Intent(speaker[0] if speaker else None, obj, _span(children))

    def fact(self, children: list) -> ast.Fact:
        return ast.Fact(*_of(children, ast.Name), span=_span(children))

    def presence(self, children: list) -> ast.Presence:
        group = next(c for c in children if isinstance(c, tuple))
        room = _of(children, ast.Name)[-1]
        return ast.Presence(group, room, (group[0].span[0], room.span[1]))

    # ------------------------------------------------------------ watching, telling, trust
    def secret_watch(self, children: list) -> ast.Watch:
        watcher, watched = _agents(children)
        return ast.Watch(watcher, watched, secret=True, span=_span(children))

    def watch(self, children: list) -> ast.Watch:
        watcher, watched = _agents(children)
        return ast.Watch(watcher, watched, secret=False, span=_span(children))

    def stop_watching(self, children: list) -> ast.StopWatching:
        watcher, *watched = _agents(children)
        return ast.StopWatching(watcher, watched[0] if watched else None, _span(children))

    def tell(self, children: list) -> ast.Tell:
        speaker, listener = _agents(children)[:2]
        return ast.Tell(speaker, listener, children[-1], _span(children))

    def announce(self, children: list) -> ast.Tell:
        return ast.Tell(_agents(children)[0], None, children[-1], _span(children))

    def trust(self, children: list) -> ast.Trust:
        policy = str(children[-1]).lower()
        if policy.startswith("every"):
            return ast.Trust(ast.TrustPolicy.everyone, _span(children))
        if policy.startswith("no"):
            return ast.Trust(ast.TrustPolicy.nobody, _span(children))
        return ast.Trust(ast.TrustPolicy.hitom, _span(children))

    # ------------------------------------------------------------ questions
    def asked(self, children: list) -> ast.Asked:
        question = children[0]
        expected = children[1] if len(children) > 1 else None
        return ast.Asked(question, expected, getattr(self, "_last_span", (0, 0)))

    def _question(self, node: ast.Question, children: list) -> ast.Question:
        self._last_span = _span(children)
        return node

    def where_is(self, children: list) -> ast.Question:
        return self._question(ast.Where((), _of(children, ast.Name)[-1]), children)

    def where_was(self, children: list) -> ast.Question:
        return self._question(ast.WhereWas(_of(children, ast.Name)[-1]), children)

    def where_believes(self, children: list) -> ast.Question:
        obj = [c for c in _of(children, ast.Name) if not isinstance(c, _Believer)][-1]
        return self._question(ast.Where(_believers(children), obj), children)

    def where_looks(self, children: list) -> ast.Question:
        believers = _believers(children) + tuple(_agents(children))
        obj = [c for c in _of(children, ast.Name) if not isinstance(c, _Believer)][-1]
        return self._question(ast.Where(believers, obj, looks=True), children)

    def whether(self, children: list) -> ast.Question:
        return self._question(ast.Whether(_believers(children), children[-1]), children)

    def whether_sees(self, children: list) -> ast.Question:
        observer, observed = _agents(children)
        return self._question(ast.Whether((), ast.SeesProp(observer, observed)), children)

    def whether_knows(self, children: list) -> ast.Question:
        agent = _agents(children)[-1]
        obj = [c for c in _of(children, ast.Name) if not isinstance(c, _Believer)][-1]
        return self._question(ast.Knows(_believers(children), agent, obj), children)

    def whether_in(self, children: list) -> ast.Question:
        obj, container = _of(children, ast.Name)
        return self._question(ast.Whether((), ast.InProp(obj, container)), children)

    def what_in(self, children: list) -> ast.Question:
        container = [c for c in _of(children, ast.Name) if not isinstance(c, _Believer)][-1]
        return self._question(ast.WhatIn(_believers(children), container), children)

    def who(self, children: list) -> ast.Question:
        return self._question(ast.Who(_believers(children), children[-1]), children)

    def formal(self, children: list) -> ast.Question:
        self._last_span = self._formal_span
        return ast.Formal(children[0])

    def in_prop(self, children: list) -> ast.InProp:
        return ast.InProp(*_of(children, ast.Name), span=_span(children))

    def not_in_prop(self, children: list) -> ast.InProp:
        return ast.InProp(*_of(children, ast.Name), negated=True, span=_span(children))

    def sees_prop(self, children: list) -> ast.SeesProp:
        return ast.SeesProp(*_agents(children), span=_span(children))

    # ------------------------------------------------------------ expectations
    def expectation(self, children: list) -> ast.Expected:
        values = [c for c in children if not (isinstance(c, Token) and c.type in ("EXPECT", "AND"))]
        flat = [v if isinstance(v, tuple) else (str(v),) for v in values]
        if len(flat) == 1 and len(flat[0]) == 1:
            word = flat[0][0].lower()
            if word in ("yes", "true"):
                return True
            if word in ("no", "false"):
                return False
            if word in ("nowhere", "nobody", "nothing", "none", "no one"):
                return ()
        return tuple(flat)

    def expected_tuple(self, children: list) -> tuple[str, ...]:
        return tuple(str(c) for c in children)

    # ------------------------------------------------------------ formal queries
    def _track(self, children: list) -> None:
        span = _span(children)
        old = getattr(self, "_formal_span", None)
        if not span[0]:
            return
        if old and old[0]:
            span = (min(old[0], span[0]), max(old[1], span[1]))
        self._formal_span = span

    def term(self, children: list) -> f.Term:
        self._track(children)
        return _term(children[0])

    def predicate_atom(self, children: list) -> f.Formula:
        self._track(children)
        return f.Atom(str(children[0]), tuple(children[1:]))

    def sees_atom(self, children: list) -> f.Formula:
        self._track(children)
        observer, observed = (c for c in children if not isinstance(c, Token))
        return f.Sees(observer, observed)

    def negation(self, children: list) -> f.Formula:
        self._track(children)
        return f.Not(children[-1])

    def belief(self, children: list) -> f.Formula:
        self._track(children)
        token, operand = children
        agent = str(token)[2:]
        return f.Believes(f.Var(agent) if f.VARIABLE_NAME.match(agent) else agent, operand)

    def _fold(self, children: list, kind: type) -> f.Formula:
        self._track(children)
        operands = [c for c in children if not isinstance(c, Token)]
        result = operands[0]
        for operand in operands[1:]:
            result = kind(result, operand)
        return result

    def and_chain(self, children: list) -> f.Formula:
        return self._fold(children, f.And)

    def or_chain(self, children: list) -> f.Formula:
        return self._fold(children, f.Or)

    def iff_chain(self, children: list) -> f.Formula:
        return self._fold(children, f.Iff)

    def implies(self, children: list) -> f.Formula:
        return self._fold(children, f.Implies)


@cache
def _parser() -> Lark:
    return Lark(
        grammar_path().read_text(encoding="utf-8"),
        parser="lalr",
        lexer="contextual",
        transformer=StoryTransformer(),
        maybe_placeholders=False,
        cache=True,
    )


@lru_cache(maxsize=65536)
def parse_line(text: str) -> tuple[ast.Item, ...]:
    """The items of one line of a story (none for a blank or comment line).

    Raises `TomError` with the column, what was expected and a hint.  Results are
    cached: stories repeat their sentences, and a known line need not be parsed again.
    """
    parser = _parser()
    parser.options.transformer._formal_span = None
    try:
        return parser.parse(text)
    except UnexpectedInput as error:
        raise syntax_error(text, error) from None
    except RecursionError:
        raise TomError(
            "this line nests too deeply to read", column=1, hint="split the question into smaller ones"
        ) from None


# ---------------------------------------------------------------- syntax errors

DESCRIBED = {
    "AGENT": "an agent's name (a capitalised word)",
    "WORD": "a name (lowercase words or numbers)",
    "THE": "'the'",
    "ENTER": "'enters'",
    "LEAVE": "'leaves'",
    "PUT": "'puts'",
    "REMOVE": "'removes'",
    "TAKE": "'takes'",
    "PICK_UP": "'picks up'",
    "REACH_FOR": "'reaches for'",
    "INTENT": "'I have come to pick up'",
    "_COLON": "':'",
    "MOVE": "'moves'",
    "SECRETLY": "'secretly'",
    "WATCH": "'watches'",
    "THROUGH": "'through'",
    "STOP_WATCHING": "'stops watching'",
    "PRIVATELY": "'privately'",
    "PUBLICLY": "'publicly'",
    "TELL": "'tells'",
    "ANNOUNCE": "'announces'",
    "CLAIM": "'claims'",
    "AGENTS": "'agents'",
    "TRUST": "'trust'",
    "TRUST_POLICY": "'everyone', 'nobody' or 'those who left after them'",
    "KNOW": "'knows'",
    "OUT_OF": "'out of'",
    "LOOK_FOR": "'look for'",
    "BELIEVE": "'believes'",
    "SEE": "'sees'",
    "INTO": "'into'",
    "INSIDE": "'inside'",
    "IN": "'in'",
    "FROM": "'from'",
    "TO": "'to'",
    "IS": "'is'",
    "ARE": "'are'",
    "NOT": "'not'",
    "AND": "'and'",
    "THAT": "'that'",
    "WHERE": "'where'",
    "WHAT": "'what'",
    "WHO": "'who'",
    "DOES": "'does'",
    "WILL": "'will'",
    "BELIEF": "a belief operator like B_A",
    "PREDICATE": "a predicate like In(",
    "SEES_FN": "'sees('",
    "NOT_OP": "'~'",
    "AND_OP": "'&'",
    "OR": "'|'",
    "IMPLIES": "'->'",
    "IFF": "'<->'",
    "TRIANGLE": "'◁'",
    "EXPECT": "'=>'",
    "_END": "'.' or '?'",
    "_COMMA": "','",
    "_LPAR": "'('",
    "_RPAR": "')'",
    "$END": "the end of the line",
    "LOOK_IN": "'looked in'",
    "CONTAINERS": "'containers'",
    "OPEN": "'open'",
    "CLOSED": "'closed'",
    "FEEL": "'likes'",
    "ARTICLE": "'a'",
    "LOST": "'lost'",
    "POSSESSIVE": "'his'",
    "PHONE_RANG": "'phone rang'",
    "STAYED": "'made no movements and stayed in'",
    "FOR": "'for'",
    "MINUTES": "'minutes'",
    "REALLY": "'really'",
    "AT_BEGINNING": "'at the beginning'",
}

VERBS = [
    "enters",
    "entered",
    "leaves",
    "left",
    "exits",
    "puts",
    "put",
    "removes",
    "removed",
    "takes",
    "took",
    "picks up",
    "moves",
    "moved",
    "reaches",
    "is",
    "are",
    "believes",
    "thinks",
    "exited",
    "looked in",
    "likes",
    "loves",
    "hates",
    "watches",
    "tells",
    "told",
    "announces",
    "claimed",
]


def _expected(terminals: set[str]) -> str:
    described = sorted({DESCRIBED.get(t, t.lower()) for t in terminals})
    if len(described) > 8:
        described = [*described[:8], "…"]
    return ", ".join(described)


def syntax_error(text: str, error: UnexpectedInput) -> TomError:
    """Turn Lark's exception into a message a story writer understands."""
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
        char = text[error.pos_in_stream] if error.pos_in_stream < len(text) else ""
        if char.isupper():
            word = text[error.pos_in_stream :].split()[0]
            return TomError(
                f"unexpected capitalised word '{word}'",
                column=column,
                width=len(word),
                expected=_expected(set(error.allowed)),
                hint="object and container names are lowercase; agent names are capitalised",
            )
        if char.isalpha() or char.isdigit():
            word = text[error.pos_in_stream :].split()[0].rstrip(".?,")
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
    if token.type == "AGENT" and "WORD" in expected:
        hint = f"object and container names are lowercase: write '{word.lower()}'"
    elif (
        token.type == "WORD"
        and "AGENT" in expected
        and expected
        <= {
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
    ):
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
    close = difflib.get_close_matches(word.lower(), VERBS, n=1, cutoff=0.6)
    if close:
        return f"did you mean '{close[0]}'?"
    if expected & {"ENTER", "LEAVE", "PUT", "MOVE"}:
        return "a story sentence is e.g. 'Sally enters the room.' or 'Anne moves the marble to the box.'"
    return None
