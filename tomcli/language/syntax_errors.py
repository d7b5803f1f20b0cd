"""The wording of a syntax error: what was expected where, and a hint for the likely slip."""

from __future__ import annotations

import re
from dataclasses import replace

from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from tomcli.errors import TomError
from tomcli.language import vocabulary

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
