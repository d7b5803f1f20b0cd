"""The events on the path a belief chain follows through the general engine's worlds: who missed
which action, as Definition 3 gives it, for `Why?`."""

from __future__ import annotations

from tests.support.storytelling import tell
from tomcli.logic.engines.general.event_paths import Steps, event_path
from tomcli.logic.formulas import in_atom

SALLY_ANNE = """
Sally and Anne are in the room.
Sally puts the marble in the basket.
Sally leaves.
Anne moves the marble to the box.
"""


def path_of(believers: tuple[str, ...], atom):
    story = tell(SALLY_ANNE, engine="general").story
    steps = Steps(story.actions, story.world.agents, story.initial_facts)
    return steps, event_path(story.engine.plausibility_model(), 0, believers, atom, steps)


def test_the_steps_name_each_action_s_actor_and_what_it_assigns():
    steps, _ = path_of(("Sally",), in_atom("marble", "basket"))
    assert [steps.actor(step) for step in range(len(steps.actions))] == ["Sally", "Sally", "Anne", "Anne"]
    assert steps.assigns(0, in_atom("marble", "basket")) and not steps.assigns(0, in_atom("marble", "box"))


def test_sally_is_the_first_to_miss_anne_s_move():
    steps, path = path_of(("Sally",), in_atom("marble", "basket"))
    assert path.believers == ("Sally",) and len(path.taken) == 2  # the actual world and Sally's
    moves = [step for step in range(len(steps.actions)) if steps.actor(step) == "Anne"]
    assert moves and all(step in path.taken[0] for step in moves)  # it happened
    assert all(path.first_to_miss(step) == 1 and not path.observes(step, 1) for step in moves)
    assert path.observes(0, 1)  # Sally saw her own put


def test_anne_misses_nothing_she_did():
    steps, path = path_of(("Anne",), in_atom("marble", "box"))
    assert all(path.observes(step, 1) for step in range(len(steps.actions)) if step in path.taken[0])
