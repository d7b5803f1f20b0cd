"""Speech recogniser output, made into the story language.

Recognisers emit lower-case, unpunctuated, noisy text: "um robot where does sally think
the red cube is", "anne moves the cube in to box two".  `normalise` undoes the noise:
fillers and a wake word go, number words become digits, split words are joined, `a`
becomes `the`, and agent names get their capital back (known agents as the story spells
them, new ones from where they stand: before any verb the grammar knows, after "does").
`reading` tells the repair only where the line as heard does not read as well: a story file read
aloud is told as `tom run` reads it.  `utterances` reads the three input formats of `tom
listen`: plain text lines, JSON Lines with a `text` field, and Vosk's multi-line JSON objects.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Iterable, Iterator
from functools import cache

from tomcli.errors import TomError
from tomcli.language import ast, vocabulary
from tomcli.language.node import Node
from tomcli.language.parser import parse_line
from tomcli.sources import InputLimits, json_prefix, json_value

FILLERS = {"um", "umm", "uh", "uhh", "uhm", "er", "erm", "ah", "hmm", "mm", "mhm", "okay", "ok", "please"}
OPENERS = {"so", "well", "now", "and", "then", "alright", "right"}  # fillers only at the start
WAKE_WORDS = ("hey robot", "ok robot", "okay robot", "robot", "hey pepper", "pepper")

UNITS = (
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen "
    "sixteen seventeen eighteen nineteen"
)
NUMBERS = {word: n for n, word in enumerate(UNITS.split())}
TENS = {
    "twenty": 20,
    "thirty": 30,
    "forty": 40,
    "fifty": 50,
    "sixty": 60,
    "seventy": 70,
    "eighty": 80,
    "ninety": 90,
}

JOINED = {
    ("in", "to"): "into",
    ("on", "to"): "into",
    ("onto",): "into",
    ("in", "side"): "inside",
    ("where's",): "where is",
    ("what's",): "what is",
    ("who's",): "who is",
}

# Applied last: a lowercase `a` is an article, not an agent called A; `i` is the speaker.
LAST_WORDS = {"a": "the", "an": "the", "i": "I", "i'm": "I'm", "i've": "I've", "i'd": "I'd"}

DETERMINERS = frozenset({"the", "a", "an", "her", "his", "their"})  # a thing's name follows, not an agent's
SAYS = frozenset({"says", "said"})  # `sally says i have come …`: the speaker, before a colon
FIRST_PERSON = frozenset({"i", "i'm", "i've", "im", "ive"})  # how an intent (Section 6.3) begins


@cache
def agent_verbs() -> frozenset[str]:
    """Words that follow an agent's name: the first word of every verb form the grammar accepts."""
    return frozenset(form.split()[0] for form in vocabulary.verb_forms()) | SAYS


@cache
def keywords() -> frozenset[str]:
    """Words never taken for an agent's name: the verbs' words (`made no moves and stayed in`), and more."""
    return (
        frozenset(word for form in vocabulary.verb_forms() for word in form.split())
        | SAYS
        | vocabulary.KEYWORDS
    )


# A word keeps its letters in any script, and the hyphens and apostrophes inside it (Zoë, Mary-Ann, O'Brien).
_TOKEN = re.compile(r"[\w'’]+(?:-[\w'’]+)*|[.?:,]")


def normalise(text: str, agents: Iterable[str] = ()) -> str:
    """The utterance in the story language (maybe still wrong; the parser will say)."""
    known = {a.lower(): a for a in agents}
    words = _TOKEN.findall(_split_digits(re.sub(r"\[[^\]]*\]|\([^)]*\)", " ", text.lower())))
    spoken = [part for w in words if w not in FILLERS for part in _number_parts(w)]
    return " ".join(filter(None, (_sentence(words, known) for words in _sentences(spoken))))


def reading(heard: str, agents: Iterable[str], known: Callable[[str], bool]) -> str:
    """What to tell for an utterance: as heard wherever the grammar reads it (a story line as
    `tom run` reads it: `t - shirt`, `A1`, `really`, formal queries, comments, expectations), the
    repair (`normalise`) only where the grammar refuses it, or where the repair reads better (but
    never by dropping a wake word the line names as one of its agents): with agents where the line
    as heard has things of the same words (`sally and anne are in the room`: a recogniser writes no
    capitals), with fewer names the story does not know (`Um, Sally and Anne are …`: no agent
    `Um`), or the same names with numbers said in words written as digits (`box two` is `box 2`)."""
    repaired = normalise(heard, agents)
    try:
        as_heard = parse_line(heard)
    except TomError:
        return repaired
    try:
        as_repaired = parse_line(repaired)
    except TomError:
        return heard
    if as_repaired == as_heard:
        return heard
    things_heard = _names(as_heard)
    dropped = {name.lower() for name in things_heard} - {name.lower() for name in _names(as_repaired)}
    if dropped and dropped <= set(WAKE_WORDS):  # `Pepper, Sally and Anne are …`: the robot is in the story
        return heard
    if any(name[:1].isupper() and name.lower() in things_heard for name in _names(as_repaired)):
        return repaired
    unknown_heard = sum(not known(name) for name in _names(as_heard))
    unknown_repaired = sum(not known(name) for name in _names(as_repaired))
    if unknown_repaired < unknown_heard:
        return repaired
    if unknown_repaired == unknown_heard and _parses_as(_with_digits(heard), as_repaired):
        return repaired
    return heard


def _parses_as(text: str, items: tuple[ast.Item, ...]) -> bool:
    """Does `text` read as `items`?"""
    try:
        return parse_line(text) == items
    except TomError:
        return False


def _names(items: object) -> set[str]:
    """Every name a parsed line uses (agents, things, rooms, those an aside mentions)."""
    if isinstance(items, ast.Name):
        return {items.text}
    if isinstance(items, Node):
        return set().union(*(_names(getattr(items, field)) for field in items.fields))
    if isinstance(items, tuple | list | frozenset | set):
        return set().union(*(_names(item) for item in items))
    return set()


_NUMBER_WORD = "|".join([*NUMBERS, *TENS])
# Numbers said in words, one or several (`twenty two`, `twenty-two`), but not the `one` of `no one`.
_NUMBER_RUN = re.compile(rf"(?<!\bno )\b(?:{_NUMBER_WORD})(?:[ -](?:{_NUMBER_WORD}))*\b")


def _with_digits(text: str) -> str:
    """A line with its numbers said in words written in digits (`box twenty two`: `box 22`), and
    nothing else changed."""
    return _NUMBER_RUN.sub(
        lambda run: " ".join(_numbers([part for word in run[0].split() for part in _number_parts(word)])),
        text,
    )


def _sentences(words: list[str]) -> list[list[str]]:
    """A line's words cut after each `.` and `?`: recognisers often write several sentences a line."""
    sentences: list[list[str]] = [[]]
    for word in words:
        sentences[-1].append(word)
        if word in (".", "?"):
            sentences.append([])
    return [sentence for sentence in sentences if sentence]


def _sentence(words: list[str], known: dict[str, str]) -> str:
    """One sentence in the story language: each gets its own capitals, lists and speaker."""
    words = _numbers(_joined(_drop_openers(_drop_wake_word(words))))
    return _spell([LAST_WORDS.get(w, w) for w in _capitalise(words, known)])


def _number_parts(word: str) -> list[str]:
    """`twenty-two` is two number words; any other hyphenated word (`mary-ann`) stays one."""
    parts = word.split("-")
    return parts if len(parts) > 1 and all(p in NUMBERS or p in TENS for p in parts) else [word]


def _split_digits(text: str) -> str:
    """`box1` is `box 1`."""
    return re.sub(r"(?<=[a-z])(?=\d)|(?<=\d)(?=[a-z])", " ", text)


def _drop_wake_word(words: list[str]) -> list[str]:
    for wake in WAKE_WORDS:
        parts = wake.split()
        if words[: len(parts)] == parts:
            rest = words[len(parts) :]
            return rest[1:] if rest[:1] == [","] else rest
    return words


def _drop_openers(words: list[str]) -> list[str]:
    while words and (words[0] in OPENERS or words[0] == ","):
        words = words[1:]
    return words


def _joined(words: list[str]) -> list[str]:
    out: list[str] = []
    i = 0
    while i < len(words):
        for size in (2, 1):
            key = tuple(words[i : i + size])
            if len(key) == size and key in JOINED:
                out.extend(JOINED[key].split())
                i += size
                break
        else:
            out.append(words[i])
            i += 1
    return out


def _numbers(words: list[str]) -> list[str]:
    """`box twenty one` is `box 21`; `no one` is nobody, not a number."""
    out: list[str] = []
    for word in words:
        if word == "one" and out[-1:] == ["no"]:
            out.append(word)
        elif word in NUMBERS and out and out[-1] in TENS:
            out[-1] = str(TENS[out[-1]] + NUMBERS[word])
        elif word in NUMBERS:
            out.append(str(NUMBERS[word]))
        else:
            out.append(word)
    return [str(TENS[w]) if w in TENS else w for w in out]


def _capitalise(words: list[str], known: dict[str, str]) -> list[str]:
    """Give agent names their capital, joining a list of them with commas."""
    out = list(words)
    verbs = agent_verbs()
    in_a_thing = False  # after `the`, `a`, `her`, … until a keyword: the words of an object's name
    for i, word in enumerate(words):
        before = words[i - 1] if i else ""
        if before in DETERMINERS:
            in_a_thing = True
        elif before in keywords() or before in verbs:
            in_a_thing = False
        if not _NAME_WORD.fullmatch(word):
            continue
        after = words[i + 1] if i + 1 < len(words) else ""
        listener = before == "to" and i > 1 and words[i - 2] in vocabulary.SPEAKING_TO
        positioned = not in_a_thing and (
            after in verbs or before in vocabulary.BEFORE_AGENT or after == ":" or listener
        )
        one_letter_agent = len(word) == 1 and word != "i" and after in verbs  # `a enters`
        if (word in known and len(word) > 1) or (positioned and word not in keywords()) or one_letter_agent:
            out[i] = known.get(word, _capitalised(word))
        elif positioned and word in known:  # a one-letter agent ('a') only where an agent stands
            out[i] = known[word]
    return _speaker_prefix(_room_list(_listed(out), known))


# A name as the grammar's AGENT reads it: letters, joined by hyphens or apostrophes (not a possessive 's).
_NAME_WORD = re.compile(r"[^\W\d_]+(?:[-'’][^\W\d_]+)*(?<!'s)(?<!’s)")


def _capitalised(name: str) -> str:
    """`mary-ann` is `Mary-Ann`, `o'brien` is `O'Brien`: each part of a name gets its capital."""
    return re.sub(r"(^|[-'’])(\w)", lambda match: match[1] + match[2].upper(), name)


def _listed(words: list[str]) -> list[str]:
    """`Liam Jack and Hannah entered` is `Liam, Jack and Hannah entered`."""
    out: list[str] = []
    for i, word in enumerate(words):
        following = words[i + 1] if i + 1 < len(words) else ""
        out.append(word)
        if word[:1].isupper() and following[:1].isupper() and following != ":":
            out.append(",")
    return out


def _room_list(words: list[str], known: dict[str, str]) -> list[str]:
    """`sally anne and bob are in the room` names three agents."""
    try:
        verb = next(i for i, w in enumerate(words) if w in ("is", "are") and words[i + 1 : i + 2] == ["in"])
    except StopIteration:
        return words
    if [w for w in words[verb + 2 :] if w not in (".", "?")] not in (["room"], ["the", "room"]) or verb == 0:
        return words
    names = [known.get(w, _capitalised(w)) for w in words[:verb] if w not in ("and", ",")]
    if not all(n[:1].isupper() and (len(n) == 1 or n.lower() not in keywords()) for n in names):
        return words
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
    return [listed, *words[verb:]]


def _speaker_prefix(words: list[str]) -> list[str]:
    """`sally says i have come to …` is `Sally: I have come to …` (but `sally says that …` a claim)."""
    if len(words) > 2 and words[0][:1].isupper() and words[1] in SAYS and words[2] in FIRST_PERSON:
        return [words[0], ":", *words[2:]]
    return words


def _spell(words: list[str]) -> str:
    """Words back into a line; a keyword opening it gets a capital, as a sentence does."""
    if words and words[0] in keywords():
        words = [words[0].capitalize(), *words[1:]]
    return re.sub(r" ([.?:,])", r"\1", " ".join(words)).strip()


# ---------------------------------------------------------------- input formats

INPUT_FORMATS = ("text", "jsonl", "vosk")


def utterances(lines: Iterable[str], form: str, warn: Callable[[str], None]) -> Iterator[tuple[int, str]]:
    """(line number, text) of each final utterance, as soon as its line has arrived."""
    if form == "text":
        yield from ((n, line.strip()) for n, line in enumerate(lines, start=1) if line.strip())
    elif form == "jsonl":
        yield from _json_lines(lines, warn)
    else:
        yield from _vosk(lines, warn)


def _final_text(record: object) -> str | None:
    """The `text` of a final result; partial results (`partial`, `final: false`) are skipped."""
    if not isinstance(record, dict) or "partial" in record:
        return None
    if record.get("final") is False or record.get("is_final") is False or record.get("type") == "partial":
        return None
    text = record.get("text")
    return text.strip() if isinstance(text, str) and text.strip() else None


def _json_lines(lines: Iterable[str], warn: Callable[[str], None]) -> Iterator[tuple[int, str]]:
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json_value(line)
        except json.JSONDecodeError as error:
            warn(f"line {number}: not a JSON object ({error.msg}); skipped")
            continue
        if not isinstance(record, dict) or not isinstance(record.get("text", ""), str):
            warn(f"line {number}: expected an object with a string 'text'; skipped")
            continue
        text = _final_text(record)
        if text:
            yield number, text


_NEXT_OBJECT = re.compile(r"\n\s*[{\[]")  # Vosk starts each object on a line of its own


def _vosk(lines: Iterable[str], warn: Callable[[str], None]) -> Iterator[tuple[int, str]]:
    """Vosk prints each result as a JSON object over several lines; decode each when complete."""
    reader = _VoskReader(warn)
    for number, line in enumerate(lines, start=1):
        yield from reader.take(number, line)
    yield from reader.take(None, "")


class _VoskReader:
    """What has arrived of Vosk's next object, and the line it starts on.  A broken object is
    skipped up to the next line that opens one, so one stray line loses nothing after it; an
    object that grows past the line limit is dropped."""

    def __init__(self, warn: Callable[[str], None]) -> None:
        self.warn = warn
        self.limit = InputLimits.from_environment().line_bytes
        self.buffer, self.start = "", 1

    def take(self, number: int | None, line: str) -> Iterator[tuple[int, str]]:
        """Add line `number` (None: the input has ended); yield each final text now complete."""
        if number is not None and not self.buffer.strip():
            self.buffer, self.start = "", number
        self.buffer += line
        while self.buffer.strip():
            text = self.buffer.lstrip()
            try:
                record, end = json_prefix(text)
            except json.JSONDecodeError as error:
                if not text.startswith(("{", "[")):
                    self.warn(f"line {self.start}: not Vosk JSON ({error.msg}); skipped")
                    self.buffer = ""
                elif number is None or error.pos < len(text.rstrip()):  # broken, not still arriving
                    self._resume(text, error.msg, ended=number is None)
                    continue
                elif len(text) > self.limit:
                    self.warn(f"line {self.start}: a JSON object longer than {self.limit} bytes; skipped")
                    self.buffer = ""
                break  # an object still arriving
            self.buffer = text[end:]
            for item in record if isinstance(record, list) else [record]:
                said = _final_text(item)
                if said:
                    yield self.start, said
            self.start = number or self.start

    def _resume(self, text: str, why: str, ended: bool) -> None:
        """Skip a broken object (or one the input `ended` inside): to the next line that opens
        one, or, if none, all of it."""
        resume = _NEXT_OBJECT.search(text)
        if resume is None:
            problem = "the input ends inside a JSON object" if ended else f"not Vosk JSON ({why})"
            self.warn(f"line {self.start}: {problem}; skipped")
            self.buffer = ""
            return
        self.warn(f"line {self.start}: not Vosk JSON ({why}); skipped to the next object")
        self.start += text[: resume.start() + 1].count("\n")
        self.buffer = text[resume.start() :]
