"""The words of an explanation's events: each event is said from its own sentence.

The faithfulness properties (`test_view.py`, `test_general.py`) check which events an
explanation names; these check what it says of each one: the objects, containers and agents
it names are its own sentence's (a room's containers for a coming in with open containers),
and nobody is said to have missed their own action.
"""

from __future__ import annotations

import re

from hypothesis import given
from hypothesis import strategies as st

from tests.support.room_stories import OBJECTS, PLACED, ROOMS, SETUP
from tests.support.storytelling import told
from tomcli.logic.formulas import in_atom
from tomcli.story.explain.explanation import Target, explain
from tomcli.story.session import Session

AGENTS = ("Ann", "Bo", "Cy")
CHAINS = [("Ann",), ("Bo",), ("Ann", "Bo"), ("Bo", "Cy"), ("Cy", "Ann", "Bo")]
EVENT = re.compile(r"(?:^|\. )([^.:;]*?) (saw|did not see) (.+?) \(line (\d+)\)")

draws = st.lists(st.tuples(st.integers(0, 2), st.integers(0, 6), st.integers(0, 5)), max_size=14)


def plan(draws: list[tuple[int, int, int]]) -> list[str]:
    """Sentences the story accepts: comings (alone or together) and goings, moves, looks, and
    facts narrated mid-story (true ones, so the story takes them)."""
    room: dict[str, str] = {}
    where = {"cube": "box", "ball": "jar"}
    lines = list(SETUP)
    for who, what, which in draws:
        agent = AGENTS[who]
        here = room.get(agent)
        if here is None:
            goes = ROOMS[what % 2]
            others = [a for a in AGENTS if a not in room and a != agent]
            if what >= 4 and others:
                friend = others[which % len(others)]
                lines.append(f"{agent} and {friend} entered the {goes}.")
                room[friend] = goes
            else:
                lines.append(f"{agent} entered the {goes}.")
            room[agent] = goes
            continue
        boxes = [c for c, r in PLACED.items() if r == here]
        movable = [o for o in OBJECTS if where[o] in boxes]
        if what < 2:
            lines.append(f"{agent} exited the {here}.")
            del room[agent]
        elif what == 2:
            elsewhere = ROOMS[1 - ROOMS.index(here)]
            lines.append(f"{agent} entered the {elsewhere}.")
            room[agent] = elsewhere
        elif what == 3 and movable:
            obj, target = movable[which % len(movable)], boxes[which % len(boxes)]
            lines.append(f"{agent} moved the {obj} to the {target}.")
            where[obj] = target
        elif what == 4 and movable:
            obj = movable[which % len(movable)]
            lines.append(f"The {obj} is in the {where[obj]}.")
        else:
            lines.append(f"{agent} looked in the {boxes[which % len(boxes)]}.")
    return lines


def _names(text: str, names: tuple[str, ...] | list[str]) -> set[str]:
    return {name for name in names if re.search(rf"\b{name}\b", text)}


def _assert_worded_from_their_sentences(session: Session, lines: list[str], target: Target) -> None:
    explanation = explain(session.story, target, lambda index: (index + 1, lines[index]))
    for who, verb, event, line in EVENT.findall(explanation.say):
        sentence = lines[int(line) - 1]
        shown = set(_names(sentence, [*OBJECTS, *PLACED]))
        for room in _names(sentence, ROOMS) if "entered" in sentence else ():
            shown |= {c for c, r in PLACED.items() if r == room}  # open containers: what coming in shows
        assert _names(event, [*OBJECTS, *PLACED]) <= shown, (event, sentence, explanation.say)
        assert _names(event, AGENTS) <= _names(sentence, AGENTS), (event, sentence, explanation.say)
        if verb == "did not see":
            assert not _names(event, AGENTS) & _names(who, AGENTS), (who, event, explanation.say)


@given(draws, st.booleans())
def test_every_event_an_explanation_names_is_worded_from_its_own_sentence(draws, open_containers):
    lines = plan(draws)
    session = told("\n".join(lines), open_containers=open_containers)
    named = set(session.story.world.agents)
    for chain in (chain for chain in CHAINS if set(chain) <= named):
        for obj in OBJECTS:
            for container in PLACED:
                for negated in (False, True):
                    target = Target(chain, in_atom(obj, container), negated)
                    _assert_worded_from_their_sentences(session, lines, target)


def test_a_fact_narrated_mid_story_is_said_as_it_was_told():
    lines = [
        "Emily and Nathan entered the attic.",
        "The onion is in the blue_chest.",
        "Emily exited the attic.",
        "Nathan moved the onion to the red_drawer.",
        "The onion is in the red_drawer.",
    ]
    session = told("\n".join(lines), open_containers=True)
    said = explain(
        session.story, Target(("Emily",), in_atom("onion", "blue_chest")), lambda i: (i + 1, lines[i])
    )
    assert "that the onion was in the red_drawer (line 5)" in said.say
    assert "the onion was in the blue_chest (line 5)" not in said.say


def test_nobody_misses_their_own_coming_in():
    lines = [
        "The pear is in the crate.",
        "The crate is in the hall.",
        "Emily entered the hall.",
        "Emily exited the hall.",
        "Owen and Nathan entered the hall.",
        "Emily entered the hall.",
    ]
    session = told("\n".join(lines[:5]), open_containers=True)
    said = explain(
        session.story, Target(("Emily", "Nathan"), in_atom("pear", "crate")), lambda i: (i + 1, lines[i])
    )
    assert "did not see Owen come in" in said.say, said.say
    assert "Nathan did not see Owen and Nathan" not in said.say
