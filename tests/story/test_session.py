"""A refused sentence changes nothing and costs only its checks; marks and rollbacks; one history."""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, one, tell
from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.logic import engines
from tomcli.story.session import Limits, Session
from tomcli.story.story import Story, Told

STORY = """Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves the room.
Anne secretly watches Sally.
Anne writes to Bob that the marble is in the box.
"""
ROOMS = """Theo entered the sun_room.
Mia entered the sun_room.
The plum is in the blue_crate.
Mia exited the sun_room.
Mia entered the front_yard.
Theo moved the plum to the green_tub.
"""


def snapshot(story: Story) -> tuple:
    """Everything a story holds, as values that compare."""
    world, rooms, talk = story.world, story.world.rooms, story.conversation
    return (
        list(world.agents),
        list(world.things),
        world.objects,
        world.containers,
        world.present,
        world.location,
        world.first_location,
        world.initial_present,
        world.open_containers,
        (rooms.named, rooms.known, rooms.agent_room, rooms.container_room, rooms.guessed, rooms.entered),
        (talk.policy, talk.watches, talk.rooms, talk.stays),
        story.statements,
        story.actions,
        story.engine_name,
        story.started,
        story.events,
        story.initial_facts,
    )


def copied(value):
    """A deep enough copy of a snapshot (its sets and dicts)."""
    if isinstance(value, tuple):
        return tuple(copied(v) for v in value)
    if isinstance(value, dict):
        return {k: copied(v) for k, v in value.items()}
    if isinstance(value, list | set):
        return type(value)(copied(v) for v in value)
    return value


@pytest.fixture
def created(monkeypatch) -> list[str]:
    """The engines the story layer creates from now on: each is a start from s0 and a replay."""
    made: list[str] = []
    real = engines.create

    def counting(name, agents, facts, together=()):
        made.append(name)
        return real(name, agents, facts, together)

    monkeypatch.setattr("tomcli.story.story.create", counting)
    return made


@pytest.mark.parametrize(
    ("story", "line", "message"),
    [
        (STORY, "Sally moves the marble to the box.", "not in the room"),
        (STORY, "Anne enters the room.", "already in the room"),
        (STORY, "Sally leaves.", "cannot leave"),
        (STORY, "Sally leaves the attic.", "one unnamed room"),
        (STORY, "Anne puts the marble in the box.", "already in the basket"),
        (STORY, "Anne takes the marble out of the box.", "it is in the basket"),
        (STORY, "Bob is in the room.", "before the first event"),
        (STORY, "The marble is in the box.", "not the box"),
        (STORY, "Anne puts the box in the box.", "inside itself"),
        (STORY, "Anne secretly watches Anne.", "cannot watch themself"),
        (STORY, "Sally stops watching.", "not watching anyone"),
        (STORY, "Anne tells Anne that the marble is in the box.", "cannot tell themself"),
        (STORY, "Where does Carol believe the marble is?", "no agent called"),
        (ROOMS, "Ruby moved the plum to the red_jar.", "Ruby is not in any room"),
        (ROOMS, "Mia moved the plum to the blue_crate.", "the green_tub is in the sun_room, and Mia"),
        (ROOMS, "The plum is in the front_yard.", "an object, not a container"),
        (ROOMS, "The green_tub is in the front_yard.", "containers do not move"),
        (ROOMS, "Mia entered the room.", "say which one"),
    ],
)
def test_a_refused_sentence_changes_nothing_and_replays_nothing(story, line, message, created):
    session = tell(story)
    before, engine = copied(snapshot(session.story)), session.story.engine
    created.clear()
    with pytest.raises(TomError, match=message):
        session.feed(line, 99)
    assert created == [], "a refusal before any change must not rebuild the story"
    assert session.story.engine is engine
    assert snapshot(session.story) == before


def test_a_refusal_after_a_change_restores_the_story_from_its_history(created):
    session = tell(STORY)
    before = copied(snapshot(session.story))
    created.clear()
    # Carl enters; then Anne, already in the room, cannot: Carl's entering is undone too.
    statement = ast.Together((ast.Enter(ast.Name("Carl"), None), ast.Enter(ast.Name("Anne"), None)))
    with pytest.raises(TomError, match="Anne is already in the room"):
        session.story.tell(statement)
    assert created, "the story was told again from its history"
    assert snapshot(session.story) == before
    assert "Carl" not in session.story.world.agents


def test_a_refused_item_takes_back_the_items_of_its_line_before_it(created):
    session = tell(STORY)
    before = copied(snapshot(session.story))
    created.clear()
    with pytest.raises(TomError):
        session.feed("Anne moves the marble to the box. Sally jumps.")
    assert created == []  # a parse error: nothing was told
    with pytest.raises(TomError):
        session.feed("Anne moves the marble to the box. Sally puts the marble in the box.")
    assert created  # the move was told, then taken back
    assert snapshot(session.story) == before and len(session.accepted) == 5


def test_the_history_is_each_sentence_with_the_actions_it_produced():
    session = tell(STORY)
    history = session.story.history
    assert [told.statement for told in history] == list(session.story.statements)
    assert [a for told in history for a in told.actions] == list(session.story.actions)
    assert history[0] == Told(one("Sally and Anne are in the room."), ())  # the setup: no action
    assert len(history[2].actions) == 1 and history[4].actions[-1].speaker == "Anne"


def test_story_marks_and_rollbacks():
    story = Story()
    for line in STORY.splitlines()[:3]:
        story.tell(one(line))
    mark, before = story.mark(), copied(snapshot(story))
    for line in STORY.splitlines()[3:]:
        story.tell(one(line))
    assert story.engine_name == "general"
    story.rollback(mark)
    assert snapshot(story) == before and story.engine_name == "view"
    story.rollback(story.mark())  # nothing to take back
    assert snapshot(story) == before


def test_a_rollback_to_the_present_costs_nothing(created):
    session = tell(STORY)
    created.clear()
    session.rollback(session.mark())
    session.story.rollback(session.story.mark())
    assert created == []


def test_session_marks_and_rollbacks_take_back_whole_lines():
    session = tell(STORY)
    mark = session.mark()
    session.feed("Sally enters. Anne moves the marble to the box.")
    session.feed("Where is the marble?")  # a question is not a line of the story
    assert session.mark() == mark + 1
    session.rollback(mark)
    assert session.accepted == [(n, line) for n, line in enumerate(STORY.splitlines(), start=1)]
    assert answer(session, "Where is the marble?") == ("basket",)
    session.rollback(session.mark() - 1)  # what the shell's :undo does
    assert session.story.conversation.watches == {"Anne": {"Sally": True}}
    assert len(session.story.statements) == 4


def test_a_session_starts_its_story_with_its_settings():
    session = Session("<test>", ("explicit", "general"), open_containers=True, trust=ast.TrustPolicy.nobody)
    story = session.story
    assert (story.engines, story.engine_name, story.world.open_containers) == (
        ("explicit", "general"),
        "explicit",
        True,
    )
    assert story.conversation.policy is ast.TrustPolicy.nobody


def test_the_trust_policy_survives_a_rereading(created):
    """Re-reading the story (a container's room shown late) keeps the session's trust policy."""
    session = Session("<test>", trust=ast.TrustPolicy.nobody)
    for line in ("Theo entered the kitchen.", "Mia entered the hall.", "The plum is in the box."):
        session.feed(line)
    assert session.story.world.rooms.guessed == {"box": "hall"}
    created.clear()
    session.feed("Theo moved the plum to the crate.")  # the box is in the kitchen, after all
    assert created and session.story.world.rooms.container_room == {"box": "kitchen", "crate": "kitchen"}
    assert session.story.conversation.policy is ast.TrustPolicy.nobody
    assert answer(session, "Does Mia believe the plum is in the box?") is False


def test_a_sentence_past_the_bound_on_worlds_is_refused_and_the_story_kept():
    """`--max-worlds` (a line's cost bound) on an engine that must build its model (the explicit one): the
    event that would pass it is an error for its line only, refused before the model is built.
    (The general engine goes on by regression instead: tests/logic/engines/general/test_regression.py.)"""
    session = Session(engines=("explicit",), limits=Limits(max_worlds=3))
    for line in ["A and B are in the room.", "A puts the marble in box 1.", "B leaves the room."]:
        session.feed(line)
    before = copied(snapshot(session.story))
    with pytest.raises(TomError, match=r"too large: 4 worlds, more than the 3 allowed"):
        session.feed("A moves the marble to box 2.")
    assert snapshot(session.story) == before
    assert answer(session, "Where is the marble?") == ("box 1",)


def test_running_out_of_memory_is_an_error_for_that_line(monkeypatch):
    session = tell(STORY)
    before = copied(snapshot(session.story))

    def exhausted(story, question):
        raise MemoryError

    monkeypatch.setattr("tomcli.story.session.ask", exhausted)
    with pytest.raises(TomError, match="needs more memory than there is"):
        session.feed("Sally enters the room. Where is the marble?")
    assert snapshot(session.story) == before


def test_a_line_past_the_timeout_is_refused_and_rolled_back(monkeypatch):
    """`--timeout` (a line's time bound): the alarm interrupts the line; what it told is taken back."""
    import time

    session = Session(limits=Limits(timeout=0.05))
    session.feed("Sally and Anne are in the room.")
    before = copied(snapshot(session.story))
    monkeypatch.setattr("tomcli.story.session.ask", lambda story, question: time.sleep(30))
    with pytest.raises(TomError, match=r"took longer than 0\.05 s"):
        session.feed("Sally puts the marble in the basket. Where is the marble?")
    assert snapshot(session.story) == before
    monkeypatch.undo()
    session.feed("Sally puts the marble in the basket.")  # the session goes on, with no alarm left
    assert answer(session, "Where is the marble?") == ("basket",)


def test_a_name_repeated_in_a_presence_list_is_refused_pointing_at_it():
    with pytest.raises(TomError, match="A is named twice") as refused:
        Session().feed("A, A and A are in the room.")
    assert refused.value.column == 4


def test_a_refusal_after_a_long_story_replays_nothing(created):
    """A refused line costs its checks, however long the story (benchmarks/limits.py)."""
    session = tell("A and B are in the room.\nA puts the cube in box 0.")
    for k in range(200):
        session.feed(f"A moves the cube to box {(k + 1) % 3}.")
    created.clear()
    with pytest.raises(TomError):
        session.feed("A puts the cube in box 7.")
    assert created == []


def test_an_engine_move_past_the_bound_on_worlds_goes_on_by_regression():
    """The view engine refuses a watch (`UnsupportedAction`); the general engine, replaying the
    story for it, passes `--max-worlds` at once: it takes the watch and answers by regression."""
    session = Session(limits=Limits(max_worlds=1))
    for line in ["A and B are in the room.", "A puts the marble in box 1.", "B leaves the room."]:
        session.feed(line)
    session.feed("B secretly watches A.")
    (warning,) = session.warnings
    assert "by regression" in warning.message
    assert session.story.engine_name == "general" and session.story.engine.past_bound is not None
    session.feed("A moves the marble to box 2.")
    assert answer(session, "Where does B think the marble is?") == ("box 2",)
    assert answer(session, "Where does A think that B thinks the marble is?") == ("box 1",)


@pytest.mark.parametrize(
    ("line", "echo"),
    [
        ("((In(marble, box)))?", "((In(marble, box)))?"),
        ("(In(marble, box))?", "(In(marble, box))?"),
        ("Sally leaves. (In(marble, box))?", "(In(marble, box))?"),
        ("In(marble, box)?", "In(marble, box)?"),
    ],
)
def test_a_formal_question_is_echoed_with_its_parentheses(line, echo):
    session = Session()
    session.feed("Sally enters. The marble is in the box.")
    (reply,) = session.feed(line)
    assert reply.question == echo


@pytest.mark.parametrize(
    ("line", "echo"),
    [
        ("Where is the marble now?", "Where is the marble now?"),
        ("Is the marble in the box still ?", "Is the marble in the box still?"),
        ("Where is the marble now? Is Sally in the room?", "Where is the marble now?"),
        ("Where is the marble => box", "Where is the marble"),
    ],
)
def test_a_question_is_echoed_whole_with_the_words_the_grammar_ignores(line, echo):
    """`now` and `still` say nothing the story tracks, yet the question echoed is the one asked."""
    session = Session()
    session.feed("Sally enters. The marble is in the box.")
    assert session.feed(line)[0].question == echo
