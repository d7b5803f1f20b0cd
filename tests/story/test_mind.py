"""An agent's own point of view (`tomcli.story.mind`): what it believes, hedged by what it knows."""

from __future__ import annotations

import random
from itertools import islice

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from benchmarks.mind import OBJECTS, asked, missed_story
from tests.support.examples import examples
from tests.support.samples import WHOLE_BENCHMARKS
from tests.support.storytelling import SCENARIOS, SHARED
from tomcli.errors import TomError
from tomcli.interfaces.formats import formats
from tomcli.story.mind import hedged, not_a_name
from tomcli.story.session import Reply, Session

ROBOT = "Pepper"
SALLY_ANNE = """\
Pepper, Sally and Anne are in the room.
Sally puts the cube in box 1.
Pepper looks away.
Anne moves the cube to box 2.
Pepper looks back."""


def robot(text: str, **settings: object) -> Session:
    """A session answering as Pepper, told every line of `text`."""
    session = Session("<test>", as_agent=ROBOT, **settings)  # type: ignore[arg-type]
    for number, line in enumerate(text.splitlines(), start=1):
        session.feed(line, number)
    return session


def narrator(text: str) -> Session:
    session = Session("<test>")
    for number, line in enumerate(text.splitlines(), start=1):
        session.feed(line, number)
    return session


def reply(session: Session, question: str) -> Reply:
    (answered,) = session.feed(question)
    return answered


def test_what_it_saw_and_nothing_since_could_change_it_knows():
    session = robot("Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.")
    answer = reply(session, "Where is the cube?")
    assert (answer.say, answer.answer.knows, answer.answer.value) == (
        "The cube is in box 1.",
        True,
        ("box 1",),
    )
    assert str(answer.answer.formula) == "B_Pepper In(cube, x)"
    assert reply(session, "Is the cube in box 1?").say == "Yes."


def test_what_it_missed_it_believes_did_not_happen_but_does_not_know():
    session = robot(SALLY_ANNE)
    answer = reply(session, "Where is the cube?")
    assert answer.say == "I think the cube is in box 1, but I did not see what Anne did."
    assert answer.answer.knows is False and answer.answer.value == ("box 1",)
    assert reply(session, "Is the cube in box 1?").say == "I think so, but I did not see what Anne did."
    assert reply(session, "Is the cube in box 2?").say == "I think not, but I did not see what Anne did."
    # what the others saw, it knows they saw: Anne knows where the cube is, whatever Anne did
    assert reply(session, "Does Anne know where the cube is?").answer.knows is True


def test_what_it_missed_might_have_been_anything_done_to_anything():
    session = robot(
        "Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.\n"
        "Sally puts the ball in box 2.\nPepper looks away.\nAnne moves the ball to box 1.\nPepper looks back."
    )
    # the cube did not move, but Anne might have moved it: Pepper does not know where it is
    assert (
        reply(session, "Where is the cube?").say
        == "I think the cube is in box 1, but I did not see what Anne did."
    )
    session.feed("Pepper looks in box 1.")
    assert reply(session, "Where is the cube?").answer.knows  # looking settles both
    assert reply(session, "Where is the ball?").say == "The ball is in box 1."


def test_the_narrator_says_the_same_story_as_before():
    """The narrator's answers do not change: Pepper is an agent like any other, wrong as Sally is."""
    session = narrator(SALLY_ANNE)
    assert reply(session, "Where is the cube?").say == "The cube is in box 2."
    assert (
        reply(session, "Where does Pepper think the cube is?").say == "Pepper believes the cube is in box 1."
    )
    assert reply(session, "Where does Anne think Pepper thinks the cube is?").answer.value == ("box 1",)
    assert reply(session, "Does Pepper know that the cube is in box 2?").answer.value is False
    assert reply(session, "Where is the cube?").answer.knows is None
    assert "knows" not in reply(session, "Where is the cube?").to_json()


def test_looking_or_being_told_revises_it():
    session = robot(SALLY_ANNE + "\nPepper looks in box 2.")
    assert reply(session, "Where is the cube?").say == "The cube is in box 2."
    told = robot(SALLY_ANNE + "\nAnne tells Pepper that the cube is in box 2.")
    answer = reply(told, "Where is the cube?")
    assert answer.answer.value == ("box 2",) and answer.answer.knows is False  # told, not seen


def test_no_belief_is_said_as_not_knowing():
    session = robot(
        "Pepper, Anne and Bob are in the room.\nAnne puts the marble in the basket.\n"
        "Anne privately told Bob that the marble is in the box."
    )
    assert reply(session, "Where does Bob think the marble is?").say == (
        "I don't know where Bob believes the marble is."
    )
    answer = reply(session, "Does Bob believe the marble is in the basket?")
    assert (answer.say, answer.answer.knows) == ("I don't know.", False)


def test_each_answer_carries_knows_in_json_and_why_explains_it_as_the_agent_saw_it():
    session = robot(SALLY_ANNE)
    assert reply(session, "Where is the cube?").to_json()["knows"] is False
    why = reply(session, "Why?")
    assert why.say == 'I saw "Sally puts the cube in box 1" (line 2). I did not see what happened on line 4.'
    missed = why.to_json()["because"][-1]
    assert missed == {"line": 4, "sentence": "", "seen": False, "reason": "Pepper did not see it"}  # not what
    explained = robot(SALLY_ANNE, explain=True)
    (answered,) = explained.feed("Where is the cube?")
    assert answered.say.endswith("I did not see what happened on line 4.") and "moves" not in answered.say
    seeing = robot("Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.")
    reply(seeing, "Where is the cube?")
    assert reply(seeing, "Why?").say == "Pepper saw Sally put the cube in box 1 (line 2)."  # missed nothing


def test_memory_questions_are_answered_until_it_misses_something():
    session = robot("Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.")
    assert reply(session, "Where was the cube at first?").answer.knows is True
    session.feed("Pepper looks away.")
    session.feed("Anne moves the cube to box 2.")
    with pytest.raises(TomError, match="asked as Pepper, this is not answered"):
        session.feed("Where did Anne put the cube?")


def test_an_agent_not_in_the_story_is_refused_with_a_hint():
    session = Session("<test>", as_agent="Robbie")
    session.feed("Sally is in the room.")
    with pytest.raises(TomError) as refused:
        session.feed("Where is the cube?")
    assert "Robbie is not in the story yet" in refused.value.message
    assert "Robbie and Anne are in the room." in (refused.value.hint or "")
    assert session.story.mark() == 1  # the story so far is intact
    with pytest.raises(TomError, match="Robbie is not in the story yet"):
        session.feed("Sally: I have come to pick up the cube.")


def test_names_are_checked_as_stories_write_agents():
    assert not_a_name("Pepper") is None and not_a_name("Mary-Ann") is None
    assert not_a_name("pepper") is not None and not_a_name("") is not None and not_a_name("Pep per")


def test_hedging_keeps_names_capitalised():
    assert (
        hedged("Anne believes the cube is in box 1.", "x")
        == "I think Anne believes the cube is in box 1, but x."
    )
    assert hedged("The cube is in box 1.", "x") == "I think the cube is in box 1, but x."


# ---------------------------------------------------------------------- announcements (Section 6.3)


def test_it_tells_when_it_knows_hedges_when_it_believes_and_asks_when_it_does_not_know():
    story = "Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.\nSally leaves.\n"
    story += "Anne moves the cube to box 2.\nSally enters."
    session = robot(story)
    known = reply(session, "Sally: I have come to pick up the cube.")
    assert (known.say, known.answer.knows, known.kind) == (
        "Sally, the cube is in box 2.",
        True,
        "announcement",
    )
    session.feed("Pepper looks away.")
    session.feed("Anne moves the cube to box 3.")
    session.feed("Pepper looks back.")
    believed = reply(session, "Sally: I have come to pick up the cube.")
    assert (believed.say, believed.answer.knows) == ("Sally, I think the cube is in box 2.", False)
    unknown = robot(
        "Pepper and Anne are in the room.\nPepper leaves.\nAnne puts the ball in box 1.\nPepper enters."
    )
    asked = reply(unknown, "Anne: I have come to pick up the ball.")
    assert asked.say == "Does anyone know where the ball is?"
    assert reply(session, "Sally reaches for box 1.").say == (
        "Sally, if you are looking for the cube, I think it is now in box 2."
    )


def test_it_keeps_quiet_when_it_believes_the_person_knows():
    session = robot("Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.")
    assert session.feed("Sally: I have come to pick up the cube.") == []


# ---------------------------------------------------------------------- a robot that sees everything


def _answers(session: Session, story: list[str], question: str) -> list[tuple] | str:
    """Each reply's value, words and `knows` to the question after the story; or why it was refused."""
    try:
        for number, line in enumerate(story, start=1):
            session.feed(line, number)
        return [(r.answer.value, r.say, r.answer.knows) for r in session.feed(question)]
    except TomError as error:
        return error.message


def _agree(story: list[str], question: str, open_containers: bool) -> None:
    """The narrator and a robot that saw everything, unseen, answer alike, the robot knowing it."""
    told = _answers(Session("<test>", open_containers=open_containers), story, question)
    seeing = Session("<test>", open_containers=open_containers, as_agent=ROBOT, sees_everything=True)
    seen = _answers(seeing, story, question)
    if isinstance(told, str) or isinstance(seen, str):
        assert told == seen, (story, question)
        return
    assert [(value, say, None) for value, say, _ in told] == [(value, say, None) for value, say, _ in seen]
    assert all(knows for _, _, knows in seen) and told, (story, question)


TRUSTED_CLAIM = """Agents trust those who left after them.
William, Charlotte and Hannah entered the hall.
The carrot is in the red_basket.
William exited the hall.
Charlotte exited the hall.
Hannah exited the hall.
William, Charlotte and Hannah entered the waiting_room.
Charlotte publicly claimed that carrot is in the green_envelope."""


@pytest.mark.parametrize(
    "told",
    ["", "Hannah privately told Charlotte that the carrot is in the blue_container."],
    ids=["claim", "then a private telling"],
)
def test_a_robot_that_sees_everything_knows_who_believed_a_claim_as_the_narrator_does(told):
    """It saw who left the hall first, so it knows that William believes Charlotte (Hi-ToM's rule),
    though it was never in the hall: it used to presume that William kept his mind."""
    story = [*TRUSTED_CLAIM.splitlines(), *([told] if told else [])]
    question = "Where does William think the carrot is?"
    _agree(story, question, open_containers=True)
    seeing = Session("<test>", open_containers=True, as_agent=ROBOT, sees_everything=True)
    assert _answers(seeing, story, question) == [
        (("green_envelope",), "William believes the carrot is in the green_envelope.", True)
    ]


@pytest.mark.parametrize(
    ("name", "path", "count"),
    [
        ("tomi", SHARED / "data/tomi/fb_all_val.txt", 60),
        ("hitom", SHARED / "data/hitom/Hi-ToM_data.json", 40),
    ],
)
def test_a_robot_that_sees_everything_answers_the_shared_benchmarks_as_the_narrator(name, path, count):
    if not path.is_file():
        pytest.skip(f"{path} is not here (the shared benchmark data)")
    reading = formats()[name]
    sample = islice(reading.read(str(path)), 0, count * 7, 7)  # every 7th: all question kinds
    for example in reading.read(str(path)) if WHOLE_BENCHMARKS else sample:
        _agree([text for _, text in example.story], example.question, reading.open_containers)


# ---------------------------------------------------------------------- stories it partly missed


@settings(max_examples=examples(0.5))
@given(seed=st.integers(0, 10**6), missed=st.integers(1, 5), extra=st.integers(0, 4))
def test_it_never_asserts_a_falsehood_and_hedges_what_it_last_missed(seed, missed, extra):
    lines, doubtful = missed_story(seed, missed + extra, missed)
    mind, truth = robot("\n".join(lines)), narrator("\n".join(lines))
    for question, own, real in asked(mind, truth):
        if own.answer.knows:  # said plainly: it is so
            assert own.answer.value == real.answer.value, (lines, question, own.say, real.say)
        else:
            assert own.say.startswith(("I think", "I don't know")), own.say
        if question.startswith("Where is the ") and question[12:-1] in doubtful:
            assert not own.answer.knows, (lines, question, own.say)


def test_seeing_a_box_empty_revises_what_it_thinks_and_why_says_so():
    session = robot(SALLY_ANNE)
    assert reply(session, "Where is the cube?").say.startswith("I think the cube is in box 1")
    assert session.feed("Pepper sees that box 1 is empty.") == []  # a story sentence: no answer
    answer = reply(session, "Where is the cube?")
    assert (answer.say, answer.answer.knows) == (
        "I think the cube is not in any box, but I did not see what Anne did.",
        False,
    )
    why = reply(session, "Why?")
    assert 'I saw "Pepper sees that box 1 is empty" (line 6).' in why.say
    assert "I did not see what happened on line 4." in why.say


def test_seeing_a_box_empty_that_is_not_is_refused_and_changes_nothing():
    session = robot(SALLY_ANNE)
    with pytest.raises(TomError) as refused:
        session.feed("Pepper saw that box 2 was empty.")
    assert refused.value.message == "box 2 is not empty: the cube is in it"
    assert refused.value.hint == "to see what it holds: 'Pepper looks in box 2.'"
    assert (
        reply(session, "Where is the cube?").say
        == "I think the cube is in box 1, but I did not see what Anne did."
    )


# ---------------------------------------------------------------------- rooms: what it imagines it missed

ROOMS = {"kitchen": ("drawer", "box"), "hall": ("basket",)}
ROOMS_ASKED = [
    *(f"Where is the {o}?" for o in OBJECTS),
    *(f"Is the {o} in the {c}?" for o in OBJECTS for containers in ROOMS.values() for c in containers),
    *(f"Where does {a} think the {o} is?" for a in ("Sally", "Anne") for o in OBJECTS),
]


def rooms_story(seed: int, events: int) -> list[str]:
    """Sally, Anne and Pepper walking between the kitchen and the hall, the women putting, moving
    and taking out things within reach (their room's containers), Pepper now and then looking away."""
    rng = random.Random(seed)
    room = dict.fromkeys(("Pepper", "Sally", "Anne"), "kitchen")
    lines = []
    for name, containers in reversed(ROOMS.items()):  # each room named before its containers
        lines += [
            f"Pepper, Sally and Anne entered the {name}.",
            *(f"The {c} is in the {name}." for c in containers),
        ]
        lines += [] if name == "kitchen" else [f"Pepper, Sally and Anne exited the {name}."]
    where: dict[str, str | None] = {}
    away = False
    for _ in range(events):
        agent = rng.choice(["Pepper", "Sally", "Anne"])
        if rng.random() < 0.3:  # to the other room
            other = "hall" if room[agent] == "kitchen" else "kitchen"
            lines += [f"{agent} exited the {room[agent]}.", f"{agent} entered the {other}."]
            room[agent], away = other, away and agent != "Pepper"
        elif agent == "Pepper":
            lines.append("Pepper looks back." if away else "Pepper looks away.")
            away = not away
        else:
            obj = rng.choice(OBJECTS)
            here = ROOMS[room[agent]]
            place = where.get(obj)
            if place is not None and place not in here:
                continue  # out of her reach
            target = rng.choice([c for c in here if c != place] or here)
            if place is None:
                lines.append(f"{agent} put the {obj} in the {target}.")
            elif rng.random() < 0.3 or target == place:
                lines.append(f"{agent} took the {obj} out of the {place}.")
                target = None
            else:
                lines.append(f"{agent} moved the {obj} to the {target}.")
            where[obj] = target
    return lines


@settings(max_examples=examples(0.3))
@given(seed=st.integers(0, 10**6), events=st.integers(4, 12))
def test_with_rooms_it_still_never_asserts_a_falsehood(seed, events):
    lines = rooms_story(seed, events)
    mind, truth = robot("\n".join(lines)), narrator("\n".join(lines))
    for question in ROOMS_ASKED:
        try:
            (own,) = mind.feed(question)
        except TomError:
            continue  # a thing the story never named
        (real,) = truth.feed(question)
        if own.answer.knows:
            assert own.answer.value == real.answer.value, (lines, question, own.say, real.say)


@settings(max_examples=examples(0.2))
@given(seed=st.integers(0, 10**6), events=st.integers(4, 10))
def test_with_rooms_the_symbolic_engine_imagines_and_answers_as_the_general_one(seed, events):
    lines = rooms_story(seed, events)
    general = robot("\n".join(lines))
    symbolic = robot("\n".join(lines), engines=("symbolic", "general"))
    assert symbolic.story.engine_name == "symbolic"
    for question in ROOMS_ASKED:
        try:
            (own,) = general.feed(question)
        except TomError:
            continue
        (other,) = symbolic.feed(question)
        assert (other.answer.value, other.say, other.answer.knows) == (
            own.answer.value,
            own.say,
            own.answer.knows,
        )


def test_an_answer_it_knows_lists_every_place_and_no_other():
    """Anne, in the hall, puts the ball (which Sally took out of the kitchen's box unseen by her)
    in the basket while Pepper looks away.  Pepper knows Anne still believes the ball is in the
    box, not whether she believes it in the basket too, as she does: that it only thinks."""
    text = """\
Pepper, Sally and Anne entered the hall.
The basket is in the hall.
Pepper, Sally and Anne exited the hall.
Pepper, Sally and Anne entered the kitchen.
The box is in the kitchen.
Anne put the ball in the box.
Anne exited the kitchen.
Anne entered the hall.
Pepper looks away.
Sally took the ball out of the box.
Sally exited the kitchen.
Sally entered the hall.
Pepper exited the kitchen.
Pepper entered the hall.
Pepper looks away.
Anne put the ball in the basket."""
    own = reply(robot(text), "Where does Anne think the ball is?")
    real = reply(narrator(text), "Where does Anne think the ball is?")
    assert real.say == "Anne believes the ball is in the basket and the box."
    assert (
        own.say == "I think Anne believes the ball is in the box, but I did not see what Sally and Anne did."
    )
    assert own.answer.knows is False


KITCHEN_THEN_HALL = """\
Pepper, Sally and Anne entered the kitchen.
The basket is in the kitchen.
Sally put the cube in the basket.
Sally and Anne exited the kitchen.
Pepper exited the kitchen.
Pepper entered the hall.
The box is in the hall.
The crate is in the hall.
Sally and Anne entered the hall.
Sally put the ball in the box.
Pepper looks away.
Anne moved the ball to the crate.
Pepper looks back."""


def test_what_it_missed_in_the_hall_cannot_have_moved_what_is_in_the_kitchen():
    session = robot(KITCHEN_THEN_HALL)
    cube = reply(session, "Where is the cube?")
    assert (cube.say, cube.answer.knows) == ("The cube is in the basket.", True)
    ball = reply(session, "Where is the ball?")
    assert (ball.say, ball.answer.knows) == (
        "I think the ball is in the box, but I did not see what Anne did.",
        False,
    )


def test_what_it_missed_in_another_room_is_what_could_be_done_there():
    session = robot(
        "Pepper, Sally and Anne entered the hall.\nThe box is in the hall.\nSally put the ball in the box.\n"
        "Anne exited the hall.\nAnne entered the kitchen.\nThe basket is in the kitchen.\n"
        "Anne put the cube in the basket."
    )
    ball = reply(session, "Where is the ball?")  # Anne, in the kitchen, could not reach the hall's box
    assert (ball.say, ball.answer.knows) == ("The ball is in the box.", True)
    cube = reply(session, "Where is the cube?")
    assert cube.say == "I think the cube is not in any container, but I did not see what Anne did."
    assert reply(session, "Is the cube in the basket?").answer.knows is False


# ---------------------------------------------------------------------- the robot's scenarios


def own_answers(name: str) -> dict[str, list[str]]:
    """Each question of a scenario, with what Pepper answers to it, in order, told as the file says."""
    session = Session(name, as_agent=ROBOT)
    answers: dict[str, list[str]] = {}
    for number, line in enumerate((SCENARIOS / name).read_text(encoding="utf-8").splitlines(), start=1):
        for answered in session.feed(line, number):
            answers.setdefault(answered.question, []).append(answered.say)
    return answers


def test_the_scenarios_show_the_robot_wrong_and_recovering_in_its_own_words():
    wrong = own_answers("robot_false_belief.tom")
    assert wrong["Where is the cube?"] == ["I think the cube is in box 1, but I did not see what Anne did."]
    assert wrong["Does Pepper know where the cube is?"] == [
        "Yes.",
        "No. I think the cube is in box 1, but I did not see what Anne did.",
    ]
    looked = own_answers("robot_recovers_by_looking.tom")["Where does Pepper think the cube is?"]
    assert looked[0] == "I think the cube is not in any box, but I did not see what Anne did."
    assert looked[1] == "The cube is in box 2." and looked[-1] == "The cube is in box 3."
    told = own_answers("robot_recovers_by_being_told.tom")["Where does Pepper think the cube is?"]
    assert told == [  # told is not seen: still hedged, and an untrusted claim changes nothing
        "I think the cube is in box 1, but I did not see what Anne did.",
        *["I think the cube is in box 2, but I did not see what Anne did."] * 2,
    ]


def test_behind_a_screen_it_knows_what_was_out_of_reach_and_recovers_by_looking():
    screened = own_answers("robot_behind_a_screen.tom")
    assert screened["Where does Pepper think the ball is?"] == ["The ball is in the basket."]  # the kitchen's
    assert screened["Where does Pepper think the cube is?"] == [
        "I think the cube is in the box, but I did not see what Anne did.",
        "I think the cube is not in any container, but I did not see what Anne did.",  # the box seen empty
        "The cube is in the crate.",
    ]


def test_knowing_whether_another_knows_is_hedged_as_the_robot_believes_it():
    session = robot("Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.\nSally leaves.")
    session.feed("Anne moves the cube to box 2.")
    asked = "Does Anne know that Sally does not know where the cube is?"
    assert (reply(session, asked).say, reply(session, asked).answer.knows) == ("Yes.", True)
    for line in ("Pepper looks away.", "Anne moves the cube to box 3.", "Pepper looks back."):
        session.feed(line)
    assert reply(session, asked).say == "I think so, but I did not see what Anne did."
