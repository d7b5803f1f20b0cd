"""Recogniser text into the story language, and the three transcript formats."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS
from tomcli.interfaces.transcripts import normalise, reading, utterances
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.story.session import Session

AGENTS = ["Sally", "Anne"]


@pytest.mark.parametrize(
    ("heard", "agents", "text"),
    [
        # numbers as words, split words, fillers
        ("um sally puts the red cube in to box one", AGENTS, "Sally puts the red cube into box 1"),
        ("anne moves the cube uh to box twenty two", AGENTS, "Anne moves the cube to box 22"),
        ("okay so sally reaches for box1", AGENTS, "Sally reaches for box 1"),
        # a wake word, whisper's capitals and punctuation, bracketed noise
        ("Robot, where does Sally think the red cube is?", AGENTS, "Where does Sally think the red cube is?"),
        ("hey pepper [BLANK_AUDIO] where's the red cube", AGENTS, "Where is the red cube"),
        # missing and indefinite articles
        ("where is red cube", AGENTS, "Where is red cube"),
        ("sally puts a marble in an basket", AGENTS, "Sally puts the marble in the basket"),
        # agent names: known ones, and new ones from where they stand
        ("sally and anne are in the room", [], "Sally and Anne are in the room"),
        ("a b and c are in the room", [], "A, B and C are in the room"),
        ("bob enters the room", AGENTS, "Bob enters the room"),
        ("does sally see anne", AGENTS, "Does Sally see Anne"),
        (
            "where does anne think that sally believes the cube is",
            AGENTS,
            "Where does Anne think that Sally believes the cube is",
        ),
        ("what does sally believe is in box one", AGENTS, "What does Sally believe is in box 1"),
        ("where does a believe the red cube is", ["A", "B"], "Where does A believe the red cube is"),
        ("a puts a red cube in box two", ["A", "B"], "A puts the red cube in box 2"),
        # speech for the announcements
        (
            "sally says i have come to pick up the red cube",
            AGENTS,
            "Sally: I have come to pick up the red cube",
        ),
        ("i'm looking for the red cube", AGENTS, "I'm looking for the red cube"),
        # saying is telling unless an intent follows; the listener after `said to` is an agent
        ("sally says that the cube is in box one", [], "Sally says that the cube is in box 1"),
        (
            "sally said to anne that the cube is in box one",
            [],
            "Sally said to Anne that the cube is in box 1",
        ),
        (
            "anne moves the cube to box two while sally is away",
            [],
            "Anne moves the cube to box 2 while Sally is away",
        ),
        ("where might sally look for the cube", [], "Where might Sally look for the cube"),
        ("uh um", AGENTS, ""),
        # several sentences on one line: each is repaired by itself
        ("Sally is in the room. Anne enters.", [], "Sally is in the room. Anne enters."),
        ("sally and anne are in the room. anne leaves.", [], "Sally and Anne are in the room. Anne leaves."),
        ("robot, sally enters. so where is the cube?", [], "Sally enters. Where is the cube?"),
        # real people's names, as the grammar reads them: other letters, hyphens, apostrophes
        ("zoë enters the room", [], "Zoë enters the room"),
        ("mary-ann puts the cube in box one", [], "Mary-Ann puts the cube in box 1"),
        ("zoë and mary-ann are in the room", [], "Zoë and Mary-Ann are in the room"),
        ("o'brien leaves", [], "O'Brien leaves"),
        ("where does zoë think the cube is", ["Zoë"], "Where does Zoë think the cube is"),
        ("anne moves the cube to box twenty-two", AGENTS, "Anne moves the cube to box 22"),
        # `no one` is nobody, not a number
        # the paraphrases the grammar reads: their words are no agent's
        ("where was the red cube first", AGENTS, "Where was the red cube first"),
        ("where will sally first look for the cube", AGENTS, "Where will Sally first look for the cube"),
        ("where is sally going to look for the cube", AGENTS, "Where is Sally going to look for the cube"),
        ("sally comes back", [], "Sally comes back"),
        (
            "where is the red cube placed",
            AGENTS,
            "Where is the red cube placed",
        ),  # a thing's name, not an agent's
        ("sally puts her marble in her basket", [], "Sally puts her marble in her basket"),
        ("agents trust no one", [], "agents trust no one"),
        (
            "anne phones sally and tells her that it is in box one",
            [],
            "Anne phones Sally and tells her that it is in box 1",
        ),
        (
            "anne wrote to sally that the cube is in box one",
            [],
            "Anne wrote to Sally that the cube is in box 1",
        ),
        ("who believes the cube is in box one? no one", AGENTS, "Who believes the cube is in box 1? No one"),
    ],
)
def test_normalise(heard, agents, text):
    assert normalise(heard, agents) == text


@pytest.mark.parametrize(
    "heard",
    [
        "um sally and anne are in the room",
        "sally puts the red cube in to box one",
        "robot where will sally look for the red cube",
        "who believes that the red cube is in box two",
        "is the red cube in box one",
        "okay sally leaves the room. anne moves the red cube to box two.",
        "zoë and mary-ann are in the room. mary-ann puts the red cube in box one.",
        "where does o'brien think zoë believes the red cube is",
        "agents trust no one",
        "anne calls sally and tells her that the red cube is in box one",
        "sally saw anne put the red cube in box two",
    ],
)
def test_normalised_text_parses(heard):
    assert parse_line(normalise(heard, AGENTS))


def test_plain_text_lines_skip_blanks():
    assert list(utterances(["where is it\n", "\n", "  sally enters \n"], "text", print)) == [
        (1, "where is it"),
        (3, "sally enters"),
    ]


def test_json_lines_skip_partial_results_and_report_bad_lines():
    lines = [
        '{"partial": "where"}\n',
        '{"text": "where is the cube"}\n',
        "not json\n",
        '{"text": "", "final": true}\n',
        '{"text": "x", "final": false}\n',
        '{"text": "sally leaves"}\n',
    ]
    warnings: list[str] = []
    assert list(utterances(lines, "jsonl", warnings.append)) == [
        (2, "where is the cube"),
        (6, "sally leaves"),
    ]
    assert warnings == ["line 3: not a JSON object (Expecting value); skipped"]


def test_vosk_objects_span_lines():
    lines = [
        "{\n",
        '  "partial" : "where is"\n',
        "}\n",
        "{\n",
        '  "result" : [{"conf": 1.0, "word": "where"}],\n',
        '  "text" : "where is the red cube"\n',
        '}{"text": "sally leaves"}\n',
        "{\n",
        '  "text" : ""\n',
        "}\n",
    ]
    assert list(utterances(lines, "vosk", print)) == [(4, "where is the red cube"), (7, "sally leaves")]


def test_vosk_reports_garbage_and_a_truncated_object():
    warnings: list[str] = []
    assert list(utterances(["garbage\n", '{"text": "sally\n'], "vosk", warnings.append)) == []
    assert warnings[0].startswith("line 1: not Vosk JSON")
    assert warnings[1] == "line 2: the input ends inside a JSON object; skipped"


def spoken(line: str) -> str:
    """A story line as a recogniser would hear it: lower case, no punctuation, numbers as words."""
    words = {"1": "one", "2": "two", "3": "three"}
    return " ".join(words.get(w, w) for w in line.lower().replace(",", " ").rstrip(".?").split())


@pytest.mark.parametrize("scenario", ["sally_anne.tom", "second_order.tom"])
def test_every_english_line_of_the_papers_tasks_survives_being_heard(scenario):
    session = Session(scenario)
    checked = 0
    for number, line in enumerate((SCENARIOS / scenario).read_text().splitlines(), start=1):
        text = line.split("#")[0].split("=>")[0].strip()
        items = parse_line(text)
        if items and not any(isinstance(i, ast.Asked) and isinstance(i.question, ast.Formal) for i in items):
            assert parse_line(normalise(spoken(text), session.story.world.agents)) == items, text
            checked += 1
        session.feed(line, number)
    assert checked > 20


def test_json_lines_that_are_not_text_records_are_reported():
    warnings: list[str] = []
    assert list(utterances(['{"text": 5}\n', "[1]\n", '{"text": "hi"}\n'], "jsonl", warnings.append)) == [
        (3, "hi")
    ]
    assert warnings == [
        "line 1: expected an object with a string 'text'; skipped",
        "line 2: expected an object with a string 'text'; skipped",
    ]


def test_a_stray_line_in_vosk_loses_nothing_after_it():
    lines = ["{\n", "{\n", '  "text" : "sally enters"\n', "}\n", '{"text": "where is the cube"}\n']
    lines += ["[[[[\n", '{"text": "anne leaves"}\n']
    warnings: list[str] = []
    assert list(utterances(lines, "vosk", warnings.append)) == [
        (2, "sally enters"),
        (5, "where is the cube"),
        (7, "anne leaves"),
    ]
    assert warnings == [
        "line 1: not Vosk JSON (Expecting property name enclosed in double quotes); "
        "skipped to the next object",
        "line 6: not Vosk JSON (Expecting ',' delimiter); skipped to the next object",
    ]


@pytest.mark.parametrize("form", ["jsonl", "vosk"])
def test_json_nested_too_deeply_is_one_bad_line(form):
    warnings: list[str] = []
    lines = ["[" * 100_000 + "]" * 100_000 + "\n", '{"text": "sally enters"}\n']
    assert list(utterances(lines, form, warnings.append)) == [(2, "sally enters")]
    assert len(warnings) == 1 and "nested too deeply" in warnings[0]


def test_a_vosk_object_that_never_ends_is_dropped_at_the_line_limit(monkeypatch):
    monkeypatch.setenv("TOM_MAX_LINE_BYTES", "100")
    warnings: list[str] = []
    lines = ['{"words": [\n', *(["1,\n"] * 100), "2]}\n", '{"text": "sally enters"}\n']
    assert list(utterances(lines, "vosk", warnings.append)) == [(103, "sally enters")]
    assert warnings[0] == "line 1: a JSON object longer than 100 bytes; skipped"


def _reading_after(story: str, heard: str) -> str:
    """What `tom listen` tells for `heard`, after the story lines `story`."""
    session = Session("<stdin>")
    for number, line in enumerate(story.splitlines(), start=1):
        session.feed(line, number)
    return reading(heard, session.story.world.agents, session.story.world.knows)


@pytest.mark.parametrize(
    ("story", "heard"),
    [
        ("Anne is in the room.", "Anne puts the t - shirt in the box."),
        ("", "A1 entered the room."),
        ("Jack is in the room.", "Jack saw a cat."),
        ("", "Pepper, Sally and Anne are in the room."),  # the robot's name, not a wake word
        ("Mia is in the room. The plum is in the box.", "Where does Mia really think the plum is?"),
        ("Sally is in the room. The marble is in the box.", "B_Sally In(marble, x) => box"),
        ("Sally is in the room. The marble is in the box.", "Where is the marble? # a comment"),
        (
            "Sally and Anne are in the room. The cube is in box 1.",
            "Where do Sally and Anne think the cube is? => (Sally, box 1), (Anne, box 1)",
        ),
    ],
)
def test_a_line_the_grammar_reads_is_told_as_heard(story, heard):
    assert _reading_after(story, heard) == heard


@pytest.mark.parametrize(
    ("story", "heard", "told"),
    [
        ("", "Um, Sally and Anne are in the room.", "Sally and Anne are in the room."),
        # A recogniser writes no capitals: as heard, two things in a room; repaired, two agents.
        ("", "sally and anne are in the room", "Sally and Anne are in the room"),
        (
            "Sally and Anne are in the room.",
            "Anne moves the red cube to box two.",
            "Anne moves the red cube to box 2.",
        ),
        (
            "Sally and Anne are in the room.",
            "sally puts the cube in to box one",
            "Sally puts the cube into box 1",
        ),
    ],
)
def test_the_repair_is_told_where_it_reads_better_or_the_grammar_refuses(story, heard, told):
    assert _reading_after(story, heard) == told
