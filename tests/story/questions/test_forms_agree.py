"""Forms of one query answer alike: `Where does A think c is?` and `Where will A look for c?` are
both `B_A In(c, x)` (README, Questions), so they find the same places and say the same of them:
the places, no container, or that the chain is not sure."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support import general_stories, room_stories
from tests.support.examples import examples
from tests.support.storytelling import question, told
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.registry import ask
from tomcli.story.session import Session

ONE = (  # B_A In(c, x)
    "Where does {a} think the {c} is?",
    "Where will {a} look for the {c}?",
    "Which container does {a} think the {c} is in?",
    "In which container will {a} look for the {c}?",
    "Where is {a} going to look for the {c}?",
)
TWO = (  # B_A B_B In(c, x)
    "Where does {a} think {b} thinks the {c} is?",
    "Where does {a} think that {b} will look for the {c}?",
    "Where does {a} think {b} looks for the {c}?",
    "In which container does {a} think {b} will look for the {c}?",
    "Which container does {a} think {b} thinks the {c} is in?",
)
EACH = ("Where do {a} and {b} think the {c} is?", "Where will {a} and {b} look for the {c}?")


def reading(answer: Answer) -> tuple[object, ...]:
    """What an answer says, whatever its words: for each agent asked, the places or the lack of them."""
    parts = answer.parts or (answer,)
    return tuple(
        (part.value, "not sure" if "not sure" in part.say else "none" if not part.value else "found")
        for part in parts
    )


def assert_forms_agree(session: Session, agents: list[str], things: tuple[str, ...]) -> None:
    for obj in things:
        for a in agents:
            for b in (b for b in agents if b != a):
                for forms in (ONE, TWO, EACH):
                    answers = [ask(session.story, question(form.format(a=a, b=b, c=obj))) for form in forms]
                    assert len({answer.formula for answer in answers}) == 1, forms
                    readings = {reading(answer) for answer in answers}
                    assert len(readings) == 1, [
                        (form, answer.say) for form, answer in zip(forms, answers, strict=True)
                    ]


@settings(max_examples=examples(0.4))
@given(general_stories.plans)
def test_forms_of_one_query_answer_alike_after_tellings_and_watches(drawn):
    trust, steps = drawn
    session = told("\n".join(general_stories.story_lines(trust, steps)))
    agents = [agent for agent in session.story.world.agents]
    assert_forms_agree(session, agents, general_stories.OBJECTS)


@settings(max_examples=examples(0.4))
@given(room_stories.events, st.booleans())
def test_forms_of_one_query_answer_alike_in_named_rooms(draws, open_containers):
    lines = room_stories.SETUP + room_stories.plan(draws, room_stories.Literal(open_containers))
    session = told("\n".join(lines), open_containers=open_containers)
    agents = [agent for agent in session.story.world.agents]
    assert_forms_agree(session, agents, room_stories.OBJECTS)


PLUM_IN_THE_HALL = ["Zed entered the hall.", "The plum is in the hall."]  # the container `hall`, once …


@settings(max_examples=examples(0.4))
@given(room_stories.events, st.booleans(), st.booleans())
def test_forms_of_one_query_answer_alike_about_an_object_placed_in_a_room(draws, open_containers, moved):
    """… the plum is moved (an object), or stays where it is (then a container placed in the room)."""
    opening = [*PLUM_IN_THE_HALL, *(["Zed moved the plum to the bin."] if moved else [])]
    lines = room_stories.SETUP + opening + room_stories.plan(draws, room_stories.Literal(open_containers))
    session = told("\n".join(lines), open_containers=open_containers)
    agents = [agent for agent in session.story.world.agents]
    assert_forms_agree(session, agents, (*room_stories.OBJECTS, "plum"))


def test_a_bystander_of_a_private_telling_is_not_sure_in_every_form():
    session = told(
        "John, Mary and Ivan are in the park. The van is in the box. Ivan moves the van to the church. "
        "Ivan tells Mary that the van is in the school."
    )
    for form in TWO:
        said = ask(session.story, question(form.format(a="John", b="Mary", c="van"))).say
        assert said.startswith("John is not sure where Mary"), (form, said)
