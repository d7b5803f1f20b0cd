"""Completion: sentence openings, `:commands` and their arguments, names used so far."""

from __future__ import annotations

from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document

from tests.support.storytelling import tell
from tomcli.interfaces.shell.completer import StoryCompleter


def completions(
    text: str, story_text: str = "Sally and Anne are in the room.\nSally puts the red cube in box 1."
):
    story = tell(story_text).story
    found = StoryCompleter(lambda: story).get_completions(
        Document(text), CompleteEvent(completion_requested=True)
    )
    return {(c.text, c.start_position) for c in found}


def test_openings_at_the_start_of_a_line():
    found = completions("Wh")
    assert ("Where is the ", -2) in found and ("Who believes that ", -2) in found
    assert ("Sally puts the ", 0) in completions("")
    assert ("Anne enters the room.", -2) in completions("an")
    assert ("Sally: I have come to pick up the ", -3) in completions("Sal")


def test_names_named_so_far_complete_mid_line():
    assert ("red cube", -1) in completions("Where is the r")
    assert ("red cube", -5) in completions("Where is the red c")
    assert ("box 1", -2) in completions("Is the red cube in bo")
    assert ("Anne", -1) in completions("Does Sally believe that A")
    assert not {text for text, _ in completions("Where is the q")} & {"red cube", "box 1"}


def test_verbs_complete_after_an_agent():
    assert ("picks up ", -2) in completions("Sally pi")
    assert ("stops watching ", -7) in completions("Sally stops w")
    assert ("believes ", -1) in completions("Does Anne b")
    assert not {text for text, _ in completions("Where is the r")} & {"reaches for ", "removes "}


def test_commands_and_their_arguments(tmp_path):
    assert (":history ", -3) in completions(":hi")
    assert (":formula ", -2) in completions(":f")
    assert ("on", -1) in completions(":formula o")
    assert ("Sally", -1) in completions(":speaker S")
    assert ("undo", -2) in completions(":help un")
    (tmp_path / "story.tom").write_text("")
    assert ("ory.tom", 0) in completions(f":load {tmp_path}/st")
    assert completions(":nosuch x") == set()


ROOMS_STORY = (
    "Sally is in the kitchen.\nAnne is in the hall.\nThe box is in the kitchen.\n"
    "Sally puts the ball in the box.\nThe basket is in the hall."
)


def test_after_the_only_names_that_fit_complete_never_the_room():
    """`Where is the ` + Tab completed to "the room."."""
    assert {text for text, _ in completions("Where is the ")} == {"red cube", "box 1"}
    assert {text for text, _ in completions("Anne moves the ")} == {"red cube", "box 1"}
    assert completions("Anne moves the r") == {("red cube", -1)}


def test_to_the_offers_containers_not_believes_that():
    found = completions("Anne moves the red cube to the b")
    assert found == {("box 1", -1)}
    assert completions("Anne moves the red cube to the q") == set()
    assert ("into ", -3) in completions("Sally puts the red cube int")  # a whole name: the sentence goes on


def test_rooms_complete_where_a_room_stands():
    assert {text for text, _ in completions("Sally leaves the ", ROOMS_STORY)} == {"hall", "kitchen"}
    assert completions("Anne enters the k", ROOMS_STORY) == {("kitchen", -1)}
    assert {text for text, _ in completions("Anne puts the ball in the ", ROOMS_STORY)} == {
        "box",
        "basket",
        "hall",
        "kitchen",
    }
    assert {text for text, _ in completions("Sally enters the ")} == {"room"}  # the one room
