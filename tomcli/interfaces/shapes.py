"""The shape of a refused sentence: its names replaced by placeholders, so that `tom eval` can
count the sentences the language lacks (`12 × "<Agent> hung out in the <room>."`)."""

from __future__ import annotations

import re
from functools import cache

from tomcli.errors import TomError
from tomcli.language.vocabulary import KEYWORDS, verb_forms
from tomcli.story.world import World

SENTENCE_END = re.compile(r"(?<=[.?!])\s+")
CAPITALISED = re.compile(r"(?<![<\w'-])[A-Z][\w'-]*")


def refused_sentence(error: TomError) -> str:
    """The sentence of the refused line that the error's column points into (the first without one)."""
    text = error.text or ""
    at = (error.column or 1) - 1
    start = 0
    for match in SENTENCE_END.finditer(text):
        if at < match.start():
            return text[start : match.start()].strip()
        start = match.end()
    return text[start:].strip()


def sentence_shape(sentence: str, world: World) -> str:
    """The sentence with the story's known names as `<room>`, `<container>`, `<object>`, and every
    agent's name (known or a capitalised word the language does not use otherwise) as `<Agent>`."""
    placeholders = {name: "<Agent>" for name in world.agents}
    placeholders.update({name: "<room>" for name in world.rooms.known})
    for name in world.things:
        if name in world.containers:
            placeholders[name] = "<container>"
        elif name in world.objects:
            placeholders[name] = "<object>"
    shape = sentence
    for name in sorted(placeholders, key=len, reverse=True):
        spelled = r"[\s_]+".join(map(re.escape, name.replace("_", " ").split()))
        shape = re.sub(rf"(?<![\w<]){spelled}(?![\w>])", placeholders[name], shape, flags=re.IGNORECASE)
    return CAPITALISED.sub(_agent_unless_a_word, shape)


def _agent_unless_a_word(match: re.Match[str]) -> str:
    word = match.group(0)
    return word if word.lower() in _words() else "<Agent>"


@cache
def _words() -> frozenset[str]:
    """Words a capitalised sentence opening may be that are no one's name."""
    return KEYWORDS | frozenset(form.lower() for form in verb_forms()) | {"both", "agents", "containers"}
