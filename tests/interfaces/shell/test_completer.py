"""Completion offers only what fits: the verb form after "does", sentences the story would take,
containers where a sentence moves something."""

from __future__ import annotations

from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document

from tests.support.storytelling import tell
from tomcli.interfaces.shell.completer import StoryCompleter

STORY = "Sally and Anne are in the room.\nSally puts the red cube in box 1."


def offered(text: str, story_text: str = STORY) -> set[str]:
    session = tell(story_text)
    found = StoryCompleter(lambda: session.story).get_completions(
        Document(text), CompleteEvent(completion_requested=True)
    )
    return {completion.text for completion in found}


def test_after_does_an_agent_the_verb_comes_in_its_plain_form():
    """`Where does Sally th` + Tab inserted "thinks that"."""
    assert "think that " in offered("Where does Sally th")
    assert "thinks that " not in offered("Where does Sally th")
    assert "believe " in offered("Does Anne b") and "believes " not in offered("Does Anne b")
    assert "thinks that " in offered("Where is the red cube? Anne th")  # no "does": as told


def test_openings_are_only_sentences_the_story_would_take_now():
    """`Anne ` offered "Anne enters the room." though Anne was in."""
    assert "Anne enters the room." not in offered("Anne")
    assert "Anne leaves the room." in offered("Anne")
    assert "Anne is in the room." not in offered("Anne")  # the story has begun
    gone = STORY + "\nAnne leaves the room."
    assert "Anne enters the room." in offered("Anne", gone)
    assert not {"Anne leaves the room.", "Anne puts the ", "Anne moves the "} & offered("Anne", gone)
    assert "Anne is in the room." in offered("Anne", "Sally and Anne are in the room.")


def test_after_a_verb_that_moves_something_only_containers_are_offered():
    """`… to the ` offered rooms where a container is meant."""
    rooms = (
        "Sally is in the kitchen.\nAnne is in the hall.\nThe box is in the kitchen.\n"
        "Sally puts the ball in the box.\nThe basket is in the hall."
    )
    assert offered("Sally moves the ball to the ", rooms) == {"box", "basket"}
    assert offered("Sally puts the ball in the ", rooms) == {"box", "basket"}
    assert offered("Sally takes the ball out of the ", rooms) >= {"box", "basket"} - {"hall"}
    assert {"hall", "kitchen"} <= offered("Bob is in the ", rooms)  # where a room stands, rooms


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
    assert ("Anne leaves the room.", -2) in completions("an")  # Anne is in: not "enters"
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
    assert ("believe ", -1) in completions("Does Anne b")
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
    assert {text for text, _ in completions("Anne puts the ball in the ", ROOMS_STORY)} == {"box", "basket"}
    assert {text for text, _ in completions("Sally enters the ")} == {"room"}  # the one room
