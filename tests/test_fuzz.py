"""Hostile input: story lines built from the grammar's own words, then mutated, and
random bytes, through a `Session` and through `tom run`.

Exactly these properties: nothing but `TomError` is ever raised; a refused line changes
nothing; replaying the accepted lines rebuilds the same state (the same answers to a fixed
battery of questions); `tom run` exits 0, 1 or 2 without a traceback.
"""

from __future__ import annotations

import subprocess
import sys

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tomcli.errors import TomError
from tomcli.story.session import Session

AGENTS = ["Sally", "Anne", "Bob"]
THINGS = ["ball", "red cube"]
CONTAINERS = ["box 1", "basket"]
TEMPLATES = [
    "{a} and {b} are in the room.",
    "{a} is in the kitchen.",
    "The {o} is in the {c}.",
    "The {c} is in the kitchen.",
    "{a} enters the room.",
    "{a} entered the kitchen.",
    "{a} leaves the room.",
    "{a} puts the {o} in the {c}.",
    "{a} moves the {o} to the {c}.",
    "{a} takes the {o} out of the {c}.",
    "{a} picks up the {o}.",
    "{a} secretly watches {b}.",
    "{a} watches {b} through the window.",
    "{a} stops watching.",
    "{a} tells {b} that the {o} is in the {c}.",
    "{a} announces that the {o} is not in the {c}.",
    "Agents trust nobody.",
    "The containers are open.",
    "{a}: I have come to pick up the {o}.",
    "{a} reaches for the {c}.",
    "Where is the {o}?",
    "Where does {a} believe that {b} thinks the {o} is?",
    "Who believes the {o} is in the {c}? => {a}",
    "Does {a} see {b}?",
    "B_x In({o}, y) & ~In(z, {c})?",
    "{a} enters the room. Where is the {o}?",
    "Who knows where the {o} is?",
    "{a} said to {b} that the {o} is in the {c}.",
    "There is a {o} in the {c}.",
    "The {c} contains the {o}.",
    "{a} moves the {o} to the {c} while {b} is away.",
    "{a} walked in.",
]
BATTERY = [
    "Where is the ball?",
    "Where does Sally believe the ball is?",
    "Where does Anne believe that Sally believes the red cube is?",
    "Who believes the ball is in the basket?",
    "What does Bob believe is in box 1?",
    "Does Anne see Sally?",
]
NOISE = [
    "",
    " ",
    ".",
    ",",
    "?",
    "=>",
    "and",
    "the",
    "(",
    ")",
    "~",
    "&",
    "B_",
    "In(",
    "\t",
    "é",
    "\u2028",
    "\x00",
]


@st.composite
def story_lines(draw) -> str:
    """A sentence of the story language, perhaps with words dropped, doubled, swapped or garbled."""
    text = draw(st.sampled_from(TEMPLATES)).format(
        a=draw(st.sampled_from(AGENTS)),
        b=draw(st.sampled_from(AGENTS)),
        o=draw(st.sampled_from(THINGS)),
        c=draw(st.sampled_from(CONTAINERS)),
    )
    words = text.split(" ")
    for _ in range(draw(st.integers(0, 2))):
        at = draw(st.integers(0, len(words)))
        mutation = draw(st.sampled_from(["drop", "double", "swap", "noise", "chars"]))
        if mutation == "drop" and words:
            del words[min(at, len(words) - 1)]
        elif mutation == "double" and words:
            words.insert(at, words[min(at, len(words) - 1)])
        elif mutation == "swap" and len(words) > 1:
            k = min(at, len(words) - 2)
            words[k], words[k + 1] = words[k + 1], words[k]
        elif mutation == "noise":
            words.insert(at, draw(st.sampled_from(NOISE)))
        else:
            words.insert(at, draw(st.text(max_size=6)))
    return " ".join(words)


LINES = st.lists(st.one_of(story_lines(), story_lines(), st.text(max_size=30)), max_size=14)


def state(session: Session) -> tuple:
    """What a story holds, and its answers to the battery (an error's message is an answer too)."""
    story = session.story
    world = story.world
    answers = []
    for question in BATTERY:
        try:
            answers.append(tuple(reply.answer.value for reply in session.feed(question)))
        except TomError as error:
            answers.append(error.message)
    return (
        story.statements,
        story.actions,
        list(world.agents),
        set(world.present),
        dict(world.location),
        story.engine_name,
        tuple(answers),
    )


def told_checked(lines: list[str]) -> None:
    """Feed the lines (any exception but `TomError` fails the test), checking that a refused one
    changed nothing and that the accepted ones, replayed, rebuild the same state."""
    session = Session("<fuzz>")
    for line in lines:
        before = state(session)
        try:
            session.feed(line)
        except TomError:
            assert state(session) == before, f"refused, yet changed: {line!r}"
    replayed = Session("<fuzz>")
    for number, text in session.accepted:
        replayed.feed(text, number)
    assert state(replayed) == state(session)


@settings(suppress_health_check=[HealthCheck.too_slow])
@given(LINES)
def test_mutated_lines_raise_only_tom_errors_and_refusals_change_nothing(lines):
    told_checked(lines)


@settings(max_examples=examples(0.4))
@given(st.binary(max_size=200))
def test_random_bytes_raise_only_tom_errors(data):
    told_checked(data.decode("utf-8", errors="replace").split("\n"))


def test_tom_run_exits_0_1_or_2_without_a_traceback(tmp_path):
    """A few files through the real command: random bytes, mutated lines, and a good story."""
    import random

    rng = random.Random(16)
    lines = []
    for template in TEMPLATES:
        words = template.format(a="Sally", b="Anne", o="ball", c="basket").split(" ")
        words.insert(rng.randrange(len(words) + 1), rng.choice(NOISE))
        del words[rng.randrange(len(words))]
        lines.append(" ".join(words))
    mutated = tmp_path / "mutated.tom"
    mutated.write_text("\n".join(lines), encoding="utf-8")
    noise = tmp_path / "noise.tom"
    noise.write_bytes(bytes(rng.randrange(256) for _ in range(400)))
    good = tmp_path / "good.tom"
    good.write_text(
        "Sally and Anne are in the room.\nSally puts the ball in the basket.\nWhere is the ball?\n"
    )
    for files in ([mutated], [noise], [good, noise], ["--bogus", good]):
        done = subprocess.run(
            [sys.executable, "-m", "tomcli", "run", *map(str, files)],
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert done.returncode in (0, 1, 2), done.stderr
        assert "Traceback" not in done.stderr, done.stderr
