"""The paper's two tasks: the helpful announcements of Section 6.3 are the planner's one-step plans."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS, tell
from tomcli.planning.helpful import planned_pick_up, planned_reach
from tomcli.story.announcements import announce_pick_up, announce_reach
from tomcli.story.queries import whereabouts
from tomcli.story.session import Session

# The paper's two tasks, told to the end, then everyone back in the room to be spoken to.
TASKS = {
    "sally_anne.tom": ("A enters the room.",),
    "second_order.tom": ("A enters the room.", "B enters the room."),
}


def told(scenario: str) -> Session:
    """The scenario's sentences (its questions left out), then everyone back in the room."""
    text = (SCENARIOS / scenario).read_text().splitlines()
    sentences = [line for line in text if "=>" not in line and "?" not in line]
    return tell("\n".join([*sentences, *TASKS[scenario]]))


@pytest.mark.parametrize("scenario", sorted(TASKS))
def test_a_reach_is_answered_by_the_plan_of_one_telling(scenario):
    session = told(scenario)
    story = session.story
    for agent in sorted(story.world.present):
        for container in sorted(story.world.containers):
            today = {
                (a.value[0], whereabouts(story, a.value[0])[0])
                for a in announce_reach(story, agent, container)
            }
            assert set(planned_reach(session, agent, container)) == today, (agent, container)


@pytest.mark.parametrize("scenario", sorted(TASKS))
def test_a_pick_up_is_answered_by_the_plan_of_one_telling(scenario):
    session = told(scenario)
    story = session.story
    for agent in sorted(story.world.present):
        for obj in sorted(story.world.objects):
            today = {(obj, a.value[0]) for a in announce_pick_up(story, agent, obj)}
            assert set(planned_pick_up(session, agent, obj)) == today, (agent, obj)


def test_someone_with_a_false_belief_is_spoken_to_and_someone_without_is_not():
    session = told("sally_anne.tom")
    assert planned_reach(session, "A", "box 1") == (("red cube", "box 2"),)
    assert planned_reach(session, "B", "box 1") == ()
    assert planned_pick_up(session, "B", "red cube") == ()
