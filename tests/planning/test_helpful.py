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


def reaches(session: Session) -> list[tuple[set, tuple]]:
    """For every agent and container, what today's announcement says to a reach, and the plan."""
    story = session.story
    return [
        (
            {
                (a.value[0], whereabouts(story, a.value[0])[0])
                for a in announce_reach(story, agent, container)
            },
            planned_reach(session, agent, container),
        )
        for agent in sorted(story.world.present)
        for container in sorted(story.world.containers)
    ]


def pick_ups(session: Session) -> list[tuple[set, tuple]]:
    """For every agent and object, what today's announcement says to a pick-up, and the plan."""
    story = session.story
    return [
        (
            {(obj, a.value[0]) for a in announce_pick_up(story, agent, obj)},
            planned_pick_up(session, agent, obj),
        )
        for agent in sorted(story.world.present)
        for obj in sorted(story.world.objects)
    ]


@pytest.mark.parametrize("trigger", [reaches, pick_ups])
@pytest.mark.parametrize("scenario", sorted(TASKS))
def test_each_trigger_is_answered_by_the_plan_of_one_telling(scenario, trigger):
    pairs = trigger(told(scenario))
    assert pairs and all(set(planned) == today for today, planned in pairs)
    # In Sally–Anne A is wrong about the cube, and spoken to; at the end of the second-order task
    # everyone's own belief is true, so every trigger is met by the robot's silence.
    assert any(today for today, _ in pairs) == (scenario == "sally_anne.tom")


def test_someone_with_a_false_belief_is_spoken_to_and_someone_without_is_not():
    session = told("sally_anne.tom")
    assert planned_reach(session, "A", "box 1") == (("red cube", "box 2"),)
    assert planned_reach(session, "B", "box 1") == ()
    assert planned_pick_up(session, "B", "red cube") == ()
