"""The shape of a refused sentence: known names as placeholders, the sentence the error points into."""

from __future__ import annotations

from tests.support.storytelling import tell
from tomcli.errors import TomError
from tomcli.interfaces.shapes import refused_sentence, sentence_shape


def test_the_sentence_the_error_points_into():
    text = "Ann enters. Ann hung out in the den. Bob leaves."
    assert refused_sentence(TomError("refused", text=text, column=20)) == "Ann hung out in the den."
    assert refused_sentence(TomError("refused", text=text, column=1)) == "Ann enters."
    assert refused_sentence(TomError("refused", text="Ann glorps")) == "Ann glorps"


def test_known_names_and_capitalised_strangers_become_placeholders():
    world = tell("Ann and Bob are in the room.\nAnn puts the red cube in box 1.").story.world
    assert (
        sentence_shape("Ann hid the red cube in box 1.", world) == "<Agent> hid the <object> in <container>."
    )
    assert sentence_shape("Zed glorps.", world) == "<Agent> glorps."
    assert sentence_shape("Where is the red cube?", world) == "Where is the <object>?"
