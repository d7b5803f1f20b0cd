"""The words of the story language, in one place, for everything that names or offers them.

`grammar/tom.lark` says which words a sentence may hold.  This module says how error
messages name each terminal (`TERMINALS`, one row per terminal), which misspellings get a
"did you mean", which words answer a question (`answer`), which openings the shell
completes, and which words speech repair treats as keywords.  The verbs' forms are not
listed again: `verb_forms` reads them from the grammar's own regular expressions, so
completion and speech repair know every form the grammar accepts.

Adding a word to the grammar means adding its row here; `tests/language/test_vocabulary.py`
checks that every terminal has one and that every verb reaches completion and repair.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from lark import Lark

GRAMMAR_NAME = "tom.lark"


def grammar_path(name: str = GRAMMAR_NAME) -> Path:
    """The grammar (the story language's, unless another is named: the planners' domains have
    their own) inside the installed package, or at the top of a source checkout."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "grammar" / name, here.parent / "grammar" / name):
        if candidate.is_file():
            return candidate
    raise FileNotFoundError(f"cannot find {name} near {here}")


# ---------------------------------------------------------------- terminals


@dataclass(frozen=True, slots=True)
class Terminal:
    """What the vocabulary knows of one terminal of the grammar.

    `description` names it in a syntax error (`expected: 'enters', …`); `verb` says it stands
    right after an agent's name (`enters`, `secretly`), so completion and speech repair offer
    its forms; `suggested` are the spellings a misspelt word is compared with ("did you mean").
    """

    description: str
    verb: bool = False
    suggested: tuple[str, ...] = ()


TERMINALS: dict[str, Terminal] = {
    # names
    "AGENT": Terminal("an agent's name (a capitalised word)"),
    "WORD": Terminal("a name (lowercase words or numbers)"),
    # story sentences
    "ENTER": Terminal("'enters'", verb=True, suggested=("enters", "entered")),
    "LEAVE": Terminal("'leaves'", verb=True, suggested=("leaves", "left", "exits", "exited")),
    "PUT": Terminal("'puts'", verb=True, suggested=("puts", "put")),
    "REMOVE": Terminal("'removes'", verb=True, suggested=("removes", "removed")),
    "TAKE": Terminal("'takes'", verb=True, suggested=("takes", "took")),
    "IT": Terminal("'it'"),
    "HAS": Terminal("'has'", verb=True),
    "AGAIN": Terminal("'again'"),
    "WHILE": Terminal("'while'"),
    "WHILE_UNSEEN": Terminal("'while … is not looking'"),
    "NOT_LOOKING": Terminal("'is not looking'", verb=True),
    "WITHOUT": Terminal("'without'"),
    "NOTICING": Terminal("'noticing'", verb=True),  # `Without Anne noticing, …`
    "UNSEEN_BY": Terminal("'unseen by'"),
    "THERE_IS": Terminal("'there is'"),
    "CONTAIN": Terminal("'contains'", suggested=("contains",)),
    "AWAY": Terminal("'away'"),
    "IDLE": Terminal("'sneezed'", verb=True, suggested=("sneezed", "yawned")),
    "IDLE_AT": Terminal("'smiled at'", verb=True, suggested=("smiled",)),
    "MOOD": Terminal("'hungry'", suggested=("hungry", "tired")),
    "HOW_TOLD": Terminal("'falsely'", verb=True, suggested=("falsely",)),
    "LIED": Terminal("'lied that'", verb=True, suggested=("lied that",)),
    "EXPECT_TO_FIND": Terminal("'expects to find'", verb=True, suggested=("expects",)),
    # more hands' wordings of the benchmarks' plots
    "MOVING": Terminal("'is moving'", verb=True, suggested=("is moving",)),
    "PUTTING": Terminal("'is putting'", verb=True, suggested=("is putting",)),
    "ACCORDING_TO": Terminal("'according to'"),
    "END_UP": Terminal("'end up'"),
    "START": Terminal("'start'"),
    "BEFORE": Terminal("'before'"),
    "GO": Terminal("'goes'", verb=True),
    "FOR_A_WALK": Terminal("'for a walk'"),
    "_THEN": Terminal("'after that'"),
    "PICK_UP": Terminal("'picks up'", verb=True, suggested=("picks up",)),
    "REACH_FOR": Terminal("'reaches for'", verb=True, suggested=("reaches",)),
    "INTENT": Terminal("'I have come to pick up'"),
    "MOVE": Terminal("'moves'", verb=True, suggested=("moves", "moved")),
    "OUT_OF": Terminal("'out of'"),
    "INTO": Terminal("'into'"),
    "INSIDE": Terminal("'inside'"),
    "IN": Terminal("'in'"),
    "FROM": Terminal("'from'"),
    "TO": Terminal("'to'"),
    "IS": Terminal("'is'", suggested=("is",)),
    "ARE": Terminal("'are'", suggested=("are",)),
    "NOT": Terminal("'not'"),
    "AND": Terminal("'and'"),
    "THE": Terminal("'the'"),
    "INDEFINITE": Terminal("'a'"),
    "THAT": Terminal("'that'"),
    # the classic tasks as people tell them
    "ON": Terminal("'on'"),
    "THERE_ARE": Terminal("'there are'"),
    "BACK_END": Terminal("'back'"),
    "OPEN_CLOSE": Terminal("'opens'", verb=True, suggested=("opens", "closes")),
    "HOME": Terminal("'home'"),
    "GO_TO": Terminal("'goes to'", verb=True),
    "TO_PLAY": Terminal("'to play'"),
    "OFF": Terminal("'off'"),
    "OUT_AWAY": Terminal("'out'"),
    "PICK": Terminal("'picks'", verb=True),
    "UP": Terminal("'up'"),
    "WHERE_S": Terminal('"where\'s"'),
    "WHAT_S": Terminal('"what\'s"'),
    "TO_BE": Terminal("'to be'"),
    "LOOK_END": Terminal("'look'", verb=True),
    "_IN_FACT": Terminal("'in fact'"),
    # watching, telling, trust (beyond the paper)
    "SECRETLY": Terminal("'secretly'", verb=True),
    "WATCH": Terminal("'watches'", verb=True, suggested=("watches",)),
    "THROUGH": Terminal("'through'"),
    "STOP_WATCHING": Terminal("'stops watching'", verb=True),
    "PRIVATELY": Terminal("'privately'", verb=True),
    "PUBLICLY": Terminal("'publicly'", verb=True),
    "TELL": Terminal("'tells'", verb=True, suggested=("tells", "told")),
    "CALL": Terminal("'phones'", verb=True, suggested=("phones", "calls")),
    "WRITE_TO": Terminal("'writes to'", verb=True, suggested=("writes to",)),
    "HEARER": Terminal("'her', 'him' or 'them'"),
    "ANNOUNCE": Terminal("'announces'", verb=True, suggested=("announces",)),
    "CLAIM": Terminal("'claims'", verb=True, suggested=("claimed",)),
    "EVERYONE": Terminal("'everyone'"),
    "AGENTS": Terminal("'agents'"),
    "TRUST": Terminal("'trust'"),
    "TRUST_POLICY": Terminal("'everyone', 'nobody' or 'those who left after them'"),
    # benchmark stories (ToMi, ToM-bAbI, Hi-ToM)
    "LOOK_IN": Terminal("'looked in'", verb=True, suggested=("looked in",)),
    "LOOK_AWAY": Terminal("'looks away'", verb=True),
    "LOOK_BACK": Terminal("'looks back'", verb=True),
    # described in words, which sort after every quoted keyword: the first eight a syntax error
    # lists after a name stay the commonest verbs
    "CANNOT_SEE": Terminal("a container out of sight ('cannot see')", verb=True),
    "CAN_SEE": Terminal("a container in sight again ('can see')", verb=True),
    "EMPTY": Terminal("'empty'"),
    "CONTAINERS": Terminal("'containers'"),
    "OPEN": Terminal("'open'", verb=True),  # `containers are open`; `Which box will Sally open?`
    "CLOSED": Terminal("'closed'"),
    "FEEL": Terminal("'likes'", verb=True, suggested=("likes", "loves", "hates")),
    "SEE": Terminal("'sees'", verb=True),
    "ARTICLE": Terminal("'a'"),
    "LOST": Terminal("'lost'", verb=True),
    "POSSESSIVE": Terminal("'his'"),
    "PHONE_RANG": Terminal("'phone rang'"),
    "STAYED": Terminal("'made no movements and stayed in'", verb=True),
    "FOR": Terminal("'for'"),
    "MINUTES": Terminal("'minutes'"),
    "SPENT": Terminal("'spent'", verb=True),
    "WAS_TOLD": Terminal("'was told'"),
    # witnesses named by the sentence, names as written
    "WITNESS": Terminal("'witnessed' or 'noticed'", verb=True, suggested=("witnessed", "noticed")),
    "ACTION": Terminal("'the action' or 'it'"),
    "BOTH": Terminal("'both'"),
    "BUT": Terminal("'but'"),
    "NOW": Terminal("'now'"),
    "HYPHEN": Terminal("'-'"),
    # questions
    "WHERE": Terminal("'where'"),
    "WHAT": Terminal("'what'"),
    "WHO": Terminal("'who'"),
    "WHY": Terminal("'why'"),
    "DOES": Terminal("'does'"),
    "WILL": Terminal("'will'"),
    "KNOW": Terminal("'knows'", verb=True),
    "AWARE": Terminal("'aware'", verb=True),  # `Is Sally aware that …?`
    "LOOK_FOR": Terminal("'look for'", verb=True),
    "BELIEVE": Terminal("'believes'", verb=True, suggested=("believes", "thinks")),
    "REALLY": Terminal("'really'"),
    "AT_BEGINNING": Terminal("'at the beginning'"),
    "FIRST": Terminal("'first'"),
    "GOING_TO": Terminal("'going to'"),
    "WHEN": Terminal("'when she comes back'"),
    "LOCATED": Terminal("'located'"),
    "WHICH": Terminal("'which'"),
    "CONTAINER": Terminal("'container'"),
    "EXPECT": Terminal("'=>'"),
    "SAID": Terminal("a sentence in double quotes"),
    # desires, attitudes and goals
    "WANT": Terminal("'wants'", verb=True, suggested=("wants", "needs")),
    "LIKE": Terminal("'like'", verb=True, suggested=("like", "hate")),
    "DO": Terminal("'do'", verb=True),
    "GO_TO_GET": Terminal("'go to get'", verb=True),
    # coming back and waiting (and the standing goal of every desire)
    "BE_BACK": Terminal("'be back'", suggested=("return",)),
    "WAIT_FOR": Terminal("'waits for'", verb=True, suggested=("waits",)),
    "TO_COME_BACK": Terminal("'to come back'"),
    "SOMETHING": Terminal("'something'"),
    "FINDS_IT": Terminal("'finds it'"),
    # formal queries (Definition 4)
    "BELIEF": Terminal("a belief operator like B_A"),
    "PREDICATE": Terminal("a predicate like In("),
    "SEES_FN": Terminal("'sees('"),
    "NOT_OP": Terminal("'~'"),
    "AND_OP": Terminal("'&'"),
    "OR": Terminal("'|'"),
    "IMPLIES": Terminal("'->'"),
    "IFF": Terminal("'<->'"),
    "TRIANGLE": Terminal("'◁'"),
    # punctuation
    "_END": Terminal("'.' or '?'"),
    "_COMMA": Terminal("','"),
    "_COLON": Terminal("':'"),
    "_LPAR": Terminal("'('"),
    "_RPAR": Terminal("')'"),
}

END_OF_LINE = "$END"  # what Lark calls the end of the input: not a terminal of the grammar


def describe(terminal: str) -> str:
    """How a syntax error names a terminal it expected."""
    if terminal == END_OF_LINE:
        return "the end of the line"
    known = TERMINALS.get(terminal)
    return known.description if known else terminal.lower()


SUGGESTED = tuple(word for terminal in TERMINALS.values() for word in terminal.suggested)


# ---------------------------------------------------------------- verbs, from the grammar


@cache
def verb_forms() -> tuple[str, ...]:
    """Every phrase a verb terminal accepts (`enters`, `came into`, `reaches out for`, …), in order."""
    patterns = _terminal_patterns()
    forms = (form for name, t in TERMINALS.items() if t.verb for form in spellings(patterns[name]))
    return tuple(dict.fromkeys(forms))


def forms(terminal: str) -> tuple[str, ...]:
    """Every phrase a keyword terminal accepts (`believes`, `believe`, …); none for a name or a symbol."""
    pattern = _terminal_patterns().get(terminal)
    try:
        return spellings(pattern) if pattern is not None else ()
    except ValueError:
        return ()


@cache
def _terminal_patterns() -> dict[str, str]:
    """Each terminal's regular expression, as Lark compiles the grammar.

    Only read here, never parsed with (that is the parser's, with its transformer); Lark
    loads it from its on-disk cache in milliseconds, and only completion and speech ask.
    """
    grammar = Lark(grammar_path().read_text(encoding="utf-8"), parser="lalr", cache=True)
    return {t.name: t.pattern.value for t in grammar.terminals}


@cache
def function_words() -> frozenset[str]:
    """The pronouns, adverbs and function words no name may hold (`it`, `back`, `with`): read from the
    negative lookahead that opens the grammar's `WORD`."""
    pattern = _terminal_patterns()["WORD"]
    listed = re.match(r"\(\?!\(\?:([a-z|]+)\)", pattern)
    if listed is None:
        raise ValueError(f"WORD does not open with the words it refuses: {pattern!r}")
    return frozenset(listed[1].split("|"))


@cache
def keyword_words() -> frozenset[str]:
    """Every word some keyword terminal spells (`believes`, `out`, `of`): a word the grammar knows,
    so a "did you mean" for it would offer another word, not its spelling."""
    return frozenset(word for terminal in TERMINALS for form in forms(terminal) for word in form.split())


def spellings(pattern: str) -> tuple[str, ...]:
    r"""Every phrase a keyword's regular expression accepts, in the order it lists them.

    Keyword terminals are alternations of words, `(picks|picked|pick)\s+up\b`: `\s+` reads
    as one space, `\b` as nothing, `x?` as with and then without `x`.  Anything else (a
    character class, a repeat, a lookahead) is no finite list of words: ValueError.
    """
    phrases, end = _alternation(pattern, 0)
    if end != len(pattern):
        raise ValueError(f"unbalanced ')' in {pattern!r}")
    return tuple(dict.fromkeys(" ".join(phrase.split()) for phrase in phrases))


def _alternation(pattern: str, at: int) -> tuple[list[str], int]:
    """The phrases of `a|b|…` from `at` up to an unmatched `)` or the end, and where it stopped."""
    phrases, at = _sequence(pattern, at)
    while pattern[at : at + 1] == "|":
        more, at = _sequence(pattern, at + 1)
        phrases += more
    return phrases, at


def _sequence(pattern: str, at: int) -> tuple[list[str], int]:
    phrases = [""]
    while at < len(pattern) and pattern[at] not in "|)":
        piece, at = _atom(pattern, at)
        if pattern[at : at + 1] == "?":
            piece, at = [*piece, ""], at + 1
        phrases = [before + after for before in phrases for after in piece]
    return phrases, at


def _atom(pattern: str, at: int) -> tuple[list[str], int]:
    char = pattern[at]
    if char == "(":
        inner = at + 3 if pattern.startswith("(?:", at) else at + 1
        if pattern[inner : inner + 1] == "?":
            raise ValueError(f"{pattern!r} is not a list of words (it has a lookaround)")
        phrases, end = _alternation(pattern, inner)
        if pattern[end : end + 1] != ")":
            raise ValueError(f"unbalanced '(' in {pattern!r}")
        return phrases, end + 1
    if char == "\\":
        escaped = pattern[at + 1 : at + 2]
        if escaped == "s":
            return [" "], at + (3 if pattern[at + 2 : at + 3] == "+" else 2)
        if escaped == "b":
            return [""], at + 2
        if escaped and not escaped.isalnum():
            return [escaped], at + 2
        raise ValueError(f"{pattern!r} is not a list of words (it has \\{escaped})")
    if char in ".[]{}*+^$":
        raise ValueError(f"{pattern!r} is not a list of words (it has {char!r})")
    return [char], at + 1


# ---------------------------------------------------------------- answers


YES = frozenset({"yes", "true"})
NO = frozenset({"no", "false"})
NONE = frozenset({"nowhere", "nobody", "nothing", "none", "no one"})


def answer(word: str) -> bool | tuple[()] | None:
    """What a word means as an expected answer or a gold label: yes, no, none at all, or None (a name)."""
    word = word.lower()
    if word in YES:
        return True
    if word in NO:
        return False
    if word in NONE:
        return ()
    return None


# ---------------------------------------------------------------- sentences the story layer writes


POLICY_SENTENCES = {
    "everyone": "Agents trust everyone.",
    "nobody": "Agents trust nobody.",
    "hitom": "Agents trust those who left after them.",
}


# ---------------------------------------------------------------- shell completion


QUESTION_OPENINGS = (
    "Where is the ",
    "Where does ",
    "Where will ",
    "Is the ",
    "Does ",
    "What is in ",
    "Who is in the ",
    "What does ",
    "Who believes that ",
    "Why does ",
    "I have come to pick up the ",
)
AGENT_OPENINGS = (  # `{}` is each agent of the story
    "{} enters the room.",
    "{} leaves the room.",
    "{} puts the ",
    "{} moves the ",
    "{} takes the ",
    "{} reaches for ",
    "{}: I have come to pick up the ",
    "{} is in the room.",
)
JOINERS = (
    "believes that ",
    "believe that ",
    "thinks that ",
    "think that ",
    "look for the ",
    "is in ",
    "into ",
    "in the ",
    "from ",
    "to ",
    "the room.",
    "that ",
)


# ---------------------------------------------------------------- speech repair

# Words after which an agent's name stands (`does sally …`, `anne tells sally …`).
BEFORE_AGENT = frozenset(
    {"does", "do", "did", "will", "would", "might", "may", "see", "sees", "saw", "watches", "watched"}
    | {"tells", "told", "informs", "informed", "while"}
    | {"phones", "phoned", "calls", "called", "rings", "rang", "texts", "texted", "emails", "emailed"}
)
# `… said to sally that …`: after these and "to" stands the listener, an agent
SPEAKING_TO = frozenset({"says", "said", "whispers", "whispered", "lies", "lied", "writes", "wrote"})

# Words that are never an agent's name, besides the verbs (recognisers hear some that no sentence uses).
KEYWORDS = frozenset(
    {"the", "a", "an", "where", "what", "who", "whom", "which", "why", "does", "do", "did", "will", "would"}
    | {"is", "are", "was", "were", "in", "into", "inside", "from", "to", "not", "and", "that"}
    | {"it", "i", "box", "room", "nothing", "nobody", "everyone", "anyone", "there", "here", "this"}
    | {"her", "him", "them", "his"}  # `… phones Sally and tells her that …`: the one called, no name
)
