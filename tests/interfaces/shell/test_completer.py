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
