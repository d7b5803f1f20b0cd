"""The reality checks: one module, used by the sentence handlers and the perception bridge alike."""

from __future__ import annotations

import traceback

import pytest

from tests.support.storytelling import one, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.perception.bridge import Bridge
from tomcli.perception.events import Event
from tomcli.story import checks
from tomcli.story.rooms import UNNAMED

STORY = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne secretly watches Sally.
"""
REFUSED = [
    "Sally moves the marble to the box.",
    "Anne enters the room.",
    "Sally leaves.",
    "Sally leaves the attic.",
    "Anne puts the marble in the box.",
    "Anne takes the marble out of the box.",
    "Bob is in the room.",
    "The marble is in the box.",
    "Anne puts the box in the box.",
    "Anne puts the basket in the marble.",
    "Anne moves the basket to the marble.",
    "Anne secretly watches Anne.",
    "Sally stops watching.",
    "Anne stops watching Bob.",
    "Anne tells Anne that the marble is in the box.",
    "Anne tells Sally that Bob sees Anne.",
    "The containers are open.",
    "Anne moves the marble quickly to the box.",
    "Anne puts the marble carefully in the basket.",
    "Anne moves the marble to the basket slowly.",
]


@pytest.mark.parametrize("line", REFUSED)
def test_every_refusal_of_a_story_sentence_comes_from_the_checks(line):
    session = tell(STORY)
    with pytest.raises(TomError) as caught:
        session.story.tell(_statement(line))
    frames = [frame.filename for frame in traceback.extract_tb(caught.value.__traceback__)]
    assert any(name.endswith("story/checks.py") for name in frames), frames
    assert caught.value.column is not None


def _statement(line: str) -> ast.Statement:
    statement = one(line)
    assert not isinstance(statement, ast.Asked | ast.Intent | ast.Reach)
    return statement


def test_checks_change_nothing():
    world = tell(STORY).story.world
    revision = world.revision
    sally, box = ast.Name("Sally", (1, 6)), ast.Name("box", (10, 13))
    attempts = [
        lambda: checks.present(world, sally, "move"),
        lambda: checks.leaving(world, sally, UNNAMED),
        lambda: checks.room(world, ast.Name("attic", (1, 6))),
        lambda: checks.located(world, "marble", box),
        lambda: checks.distinct(box, box),
        lambda: checks.setup(True, sally, "it"),
        lambda: checks.unplaced(world, ast.Put(ast.Name("Anne"), ast.Name("marble"), box)),
    ]
    for attempt in attempts:
        with pytest.raises(TomError):
            attempt()
    assert world.revision == revision
    assert checks.is_present(world, "anne") and not checks.is_present(world, "Sally")
    assert checks.room(world, None) == UNNAMED and checks.leaving(world, ast.Name("Anne"), UNNAMED) == "Anne"


def test_the_bridge_asks_the_same_checks(monkeypatch):
    asked: list[str] = []
    real = checks.is_present

    def counting(world, agent):
        asked.append(agent)
        return real(world, agent)

    monkeypatch.setattr(checks, "is_present", counting)
    warnings: list[str] = []
    bridge = Bridge(lambda notice: warnings.append(notice.message), lambda reply: None)
    for number, (kind, data) in enumerate(
        [("appear", {"entity": "sally"}), ("pickup", {"agent": "anne", "object": "cube"})], start=1
    ):
        bridge.handle(Event(number, kind, data, "s", number))
    assert asked == ["Sally", "Anne"]
    assert warnings == ["pickup(anne, cube) at t=2.00 skipped: Anne picks up but is not tracked"]


# ------------------------------------------------ nothing inside itself, no room in a box


@pytest.mark.parametrize(
    ("story", "line", "message"),
    [
        (
            "Sally enters.\nSally puts the ball in the box.",
            "Sally puts the box in the ball.",
            "the box would end up inside itself: the box in the ball, the ball in the box",
        ),
        (
            "Sally enters.\nSally puts the ball in the box.\nSally puts the box in the crate.",
            "Sally moves the crate to the ball.",
            "the crate would end up inside itself: the crate in the ball, the ball in the box, "
            "the box in the crate",
        ),
        ("", "The ball is in the ball.", "the ball cannot go inside itself"),
    ],
)
def test_a_thing_never_ends_up_inside_itself(story, line, message):
    session = tell(story)
    told = session.story.statements
    with pytest.raises(TomError) as caught:
        session.feed(line)
    assert caught.value.message == message
    assert caught.value.column == line.rindex(line.split(" the ")[-1].rstrip(".")) + 1
    assert session.story.statements == told


def test_a_chain_that_does_not_loop_back_is_accepted():
    session = tell("Sally enters.\nSally puts the ball in the box.\nSally puts the box in the crate.")
    session.feed("Sally puts the marble in the ball.")
    assert session.story.world.location == {"ball": "box", "box": "crate", "marble": "ball"}


@pytest.mark.parametrize(
    "line",
    [
        "The kitchen is in the box.",
        "Sally puts the kitchen in the box.",
        "Sally moves the kitchen to the box.",
    ],
)
def test_a_room_never_goes_inside_a_container(line):
    session = tell("Sally entered the kitchen.")
    with pytest.raises(TomError) as caught:
        session.feed(line)
    assert caught.value.message == "the kitchen is a room, so it cannot go inside anything"
    assert caught.value.column == line.index("kitchen") + 1
    assert "kitchen" not in session.story.world.things


@pytest.mark.parametrize(
    ("line", "refused"),
    [
        ("Bob secretly watches Sally.", "Bob is not in the story yet, so cannot watch Sally"),
        ("Anne leaves. Anne watches Bob.", "Bob is not in the story yet, so cannot be watched"),
    ],
)
def test_watching_needs_agents_the_story_brought_in(line, refused):
    """Guards against a confident wrong answer: `Bob secretly watches Sally.` made up a Bob who had
    never been in the story, and `Who knows where the marble is?` then counted him in."""
    session = tell("Sally and Anne are in the room.\nThe marble is in the basket.")
    with pytest.raises(TomError, match=refused):
        session.feed(line, 3)
    (reply,) = session.feed("Who knows where the marble is?")
    assert "Bob" not in reply.say


@pytest.mark.parametrize(
    ("line", "word"),
    [
        ("Anne moves the marble over to the box.", "over"),
        ("Anne takes the marble quickly.", "quickly"),
        ("Anne moves the marble to the basket carefully.", "carefully"),
    ],
)
def test_a_known_name_and_a_word_of_manner_is_refused_not_read_as_a_new_thing(line, word):
    session = tell(STORY + "Sally enters the room.")
    with pytest.raises(TomError) as caught:
        session.feed(line)
    assert f"'{word}' after the" in caught.value.message and f"leave '{word}' out" in caught.value.hint
    assert "marble over" not in session.story.world.things


def test_a_known_room_and_a_word_of_manner_is_refused_not_read_as_a_new_room():
    session = tell("Mira entered the pantry.\nRavi entered the hall.")
    with pytest.raises(TomError, match="'alone' after the pantry"):
        session.feed("Ravi entered the pantry alone.")
    assert "pantry alone" not in session.story.world.room_names
    session.feed("Ravi entered the pantry.")  # the story kept, and the sentence without the word read


@pytest.mark.parametrize(
    ("line", "word"),
    [
        ("Ravi entered the hall quickly.", "quickly"),
        ("Mira put the pear in the new box carefully.", "carefully"),
    ],
)
def test_a_new_name_and_a_word_of_manner_is_refused_not_read_as_one_name(line, word):
    """The first time a name is used there is no known one to compare with: the word is still refused."""
    session = tell("Mira entered the pantry.")
    with pytest.raises(TomError) as caught:
        session.feed(line)
    assert f"'{word}' after" in caught.value.message and f"leave '{word}' out" in caught.value.hint
    assert f"_{word}'" in caught.value.hint  # the way to keep it, where it is part of the name
    assert not any(word in name for name in [*session.story.world.room_names, *session.story.world.things])


def test_a_thing_named_by_a_word_in_ly_is_a_name():
    session = tell("Mira entered the pantry.\nThe pear is in the water lily.")
    assert session.feed("Where is the pear?")[0].answer.value == ("water lily",)


def test_a_known_name_and_a_number_is_a_new_name():
    session = tell(STORY + "Sally enters the room.\nAnne moves the marble to the basket 2.")
    assert session.feed("Where is the marble?")[0].answer.value == ("basket 2",)
