"""The wording of a syntax error: what was expected where, and a hint for the likely slip."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from tomcli.errors import TomError
from tomcli.language import ast, vocabulary
from tomcli.language.transformer import OBJECT_PRONOUNS, unknown_pronoun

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


# The formal queries' own terminals: offered only on a line that already uses the formal syntax.
_FORMAL = {"AND_OP", "OR", "IMPLIES", "IFF", "TRIANGLE", "_LPAR", "_RPAR", "NOT_OP"}
_FORMAL |= {"BELIEF", "PREDICATE", "SEES_FN"}
_FORMAL_SIGN = re.compile(r"[&|~¬!()→↔◁∧∨<>]|\bB_")
# Words that open a question: only after one is an expectation (`=> box`) offered.
_QUESTION_OPENERS = frozenset({"where", "which", "what", "who", "why", "does", "do", "did", "is", "will"})
_QUESTION_OPENERS |= {"in"}  # `In which container …`

Reads = Callable[[str], bool]  # whether the grammar reads a line (the parser's, for rewritten lines)


def _expected(terminals: set[str], before: str) -> str:
    """The terminals that could stand here, as a writer knows them; for a story sentence (`before`,
    the line up to the error, neither formal nor a question) without the formal queries' signs."""
    if not _FORMAL_SIGN.search(before):
        terminals = terminals - _FORMAL
        if before.lower().split()[:1] and before.lower().split()[0] not in _QUESTION_OPENERS:
            terminals = terminals - {"EXPECT"}  # an expectation follows a question only
    described = sorted({vocabulary.describe(t) for t in terminals})
    if len(described) > 8:
        described = [*described[:8], "…"]
    return ", ".join(described)


def syntax_error(text: str, error: UnexpectedInput, reads: Reads) -> TomError:
    """Turn Lark's exception into a message a story writer understands; `reads` tells which
    rewritten line the grammar reads, for a hint that shows one."""
    first, _, rest = text.strip().partition(" ")
    if first.lower() in OBJECT_PRONOUNS and _opens_with_verb(rest):  # `It leaves.`: whom?
        start = text.index(first) + 1
        return unknown_pronoun(ast.Name(first.capitalize(), (start, start + len(first))))
    found = _described(text, error, reads)
    saw = _SAW_IT.match(text.strip())
    if saw:
        return replace(
            found,
            message="who else saw an action is said in the action's own sentence",
            column=text.index(saw[1]) + 1,
            width=len(saw[1]),
            expected=None,
            hint=f"end that sentence with ', and {first} saw it.' (or ', but {first} did not see it.')",
        )
    agent = _lowercase_agent(first, rest)
    return replace(found, hint=f"agent names are capitalised: write '{agent}'") if agent else found


def _lowercase_agent(first: str, rest: str) -> str | None:
    """`sally enters.`: a line that opens with a lowercase name and a verb means an agent: `Sally`."""
    if not (first.isalpha() and first.islower()) or first in vocabulary.KEYWORDS:
        return None
    if first in vocabulary.function_words():  # `it enters.`: a pronoun, no agent's name
        return None
    return first.capitalize() if _opens_with_verb(rest) else None


def _opens_with_verb(text: str) -> bool:
    text = " ".join(text.lower().split())
    return any(re.match(re.escape(form) + r"\b", text) for form in vocabulary.verb_forms())


def _described(text: str, error: UnexpectedInput, reads: Reads) -> TomError:
    column = getattr(error, "column", None)
    before = text[: (column or 1) - 1]
    if isinstance(error, UnexpectedEOF) or (
        isinstance(error, UnexpectedToken) and error.token.type == "$END"
    ):
        return TomError(
            "the sentence stops too early",
            column=len(text.rstrip()) + 1,
            expected=_expected(set(error.expected), text),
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
                expected=_expected(set(error.allowed), before),
                hint="object and container names are lowercase; agent names are capitalised",
            )
        if char.isalpha() or char.isdigit():
            word = text[position:].split()[0].rstrip(".?,")
            return TomError(
                f"unexpected word '{word}'",
                column=column,
                width=len(word),
                expected=_expected(set(error.allowed), before),
                hint=_hint(word, set(error.allowed), text, position, reads),
            )
        return TomError(
            f"unexpected character {char!r}",
            column=column,
            expected=_expected(set(error.allowed), before),
            hint=_rewritten(text, position, reads)
            or "names use lowercase letters, digits, '_' and '-'; '#' starts a comment",
        )
    assert isinstance(error, UnexpectedToken)
    token = error.token
    word = str(token).rstrip(" ,") or str(token)  # (`later `, as `_THEN` reads it with what follows)
    expected = set(error.expected)
    hint: str | None
    if token.type == "AGENT" and "WORD" in expected:
        hint = f"object and container names are lowercase: write '{word.lower()}'"
    elif token.type == "WORD" and "AGENT" in expected and expected <= _AGENT_MAY_STAND:
        hint = f"agent names are capitalised: write '{word.capitalize()}'"
    else:
        hint = _hint(word, expected, text, (token.column or 1) - 1, reads)
    return TomError(
        f"unexpected {'word' if word.strip() else 'token'} '{word}'",
        column=token.column,
        width=len(word),
        expected=_expected(expected, before),
        hint=hint,
    )


def _hint(word: str, expected: set[str], text: str, position: int, reads: Reads) -> str | None:
    """For a word refused at `position`: a "did you mean", else the nearest line read, else an example."""
    return _word_hint(word, expected) or _rewritten(text, position, reads) or _example(expected)


def _word_hint(word: str, expected: set[str]) -> str | None:
    """A "did you mean": first among the forms that fit here (`believe` after `does`), then any; none
    for a word the grammar knows (`believes` told as a story sentence is no slip of `leaves`)."""
    import difflib  # only a line with a slip needs it

    word = word.lower()
    if word in vocabulary.keyword_words():
        return None

    def other(form: str) -> bool:  # never the word refused, nor a phrase around it (`ran away`)
        return word not in form.split()

    fitting = [form for terminal in sorted(expected) for form in vocabulary.forms(terminal) if other(form)]
    suggested = [form for form in vocabulary.SUGGESTED if other(form)]
    close = difflib.get_close_matches(word, fitting, n=1, cutoff=0.6) or difflib.get_close_matches(
        word, suggested, n=1, cutoff=0.7
    )
    return f"did you mean '{close[0]}'?" if close else None


def _example(expected: set[str]) -> str | None:
    """Where a verb could stand: what a story sentence looks like."""
    if expected & {"ENTER", "LEAVE", "PUT", "MOVE"}:
        return "a story sentence is e.g. 'Sally enters the room.' or 'Anne moves the marble to the box.'"
    return None


# `Bob saw it.` after an action: a witness, which the grammar reads only in the action's sentence.
_SAW_IT = re.compile(
    r"[A-Z]\S*\s+(sees|saw|watches|watched|witnesses|witnessed|notices|noticed)\s+(?:it|this|that)\s*[.!]?$"
)
# `Anne watches Sally leave …`: what was seen, as `Anne saw Sally …` (if that reads).
_WATCHED_DOING = re.compile(r"(?P<seer>[A-Z]\S*)\s+(?:watches|watched)\s+(?P<rest>[A-Z]\S*\s+[a-z].*)$")

# `Sally secretly moves the marble to the box.`: read as `Secretly, Sally moves …`.
_SECRETLY_INSIDE = re.compile(r"(?P<agent>[A-Z]\S*)\s+secretly\s+(?P<rest>.*)$")

# `Maxi thinks the smarties are in the tube.`: a belief is asked about, not told.
_BELIEF_TOLD = re.compile(
    r"(?P<agent>[A-Z]\S*)\s+(?P<verb>thinks|believes|knows)\s+(?:that\s+)?(?P<rest>.*?)[.!]?\s*$"
)


def _rewritten(text: str, position: int, reads: Reads) -> str | None:
    """The nearest line the grammar reads, as a hint: the line without what follows the word refused
    at `position` (`… in the park with his van.`: `… in the park.`), or a belief told as a question."""
    for line in _rewrites(text, position):
        if line != text.strip() and reads(line):
            return f"the nearest sentence this reads: '{line}'"
    return None


def _rewrites(text: str, position: int) -> list[str]:
    """The lines `_rewritten` tries, nearest first."""
    lines = []
    watched = _WATCHED_DOING.match(text.strip())
    if watched:  # never `Anne watches Sally.`, which reads but is watching her from then on
        return [f"{watched['seer']} saw {watched['rest']}"]
    secret = _SECRETLY_INSIDE.match(text.strip())
    if secret:  # `Sally secretly moves …`: the grammar reads the adverb first
        lines.append(f"Secretly, {secret['agent']} {secret['rest']}")
    told = _BELIEF_TOLD.match(text.strip())
    if told:
        verb = told["verb"][:-1]  # `thinks` asked as `does … think`
        lines.append(f"Does {told['agent']} {verb} that {told['rest']}?")
    kept = text[:position].rstrip().rstrip(",;")
    opening = kept.lower().split()[:1]
    if opening:
        asks = text.rstrip().endswith("?") or opening[0] in _QUESTION_OPENERS
        lines.append(kept + ("?" if asks else "."))
    words = re.match(r"[a-z]+(?:\s+[a-z0-9]+)+", text[position:])
    if words and words[0].split()[0] in vocabulary.function_words():  # `the first aid kit`: one name
        lines.append(text[:position] + "_".join(words[0].split()) + text[position + len(words[0]) :])
    return lines
