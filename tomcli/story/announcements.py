"""Helpful announcements (Section 6.3): speak up only when an agent holds a false belief.

"I have come to pick up c" runs `φ(x) := In(c, x) ∧ ¬B_i In(c, x)`; if `φ(x)^s` is empty,
i knows where c is and the robot stays quiet, otherwise it says "c is in In(c, x)^s".
Agent i reaching for box b runs `ψ(x) := ¬In(x, b) ∧ B_i In(x, b)` and, for each c in
`ψ(x)^s`, says "If you are looking for c, it is now in In(c, x)^s".  Both are ordinary
model queries (Definition 4), built and run by `tomcli.story.questions`.
"""

from __future__ import annotations

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.story import checks, english
from tomcli.story.english import the
from tomcli.story.questions import Answer, pick_up_query, reach_query, solutions, whereabouts
from tomcli.story.story import Story


def announce_pick_up(story: Story, agent: str, obj: str) -> list[Answer]:
    """What to say when `agent` has come to pick up `obj` (nothing if she knows where it is)."""
    formula = pick_up_query(agent, obj)
    misplaced = solutions(story, formula)
    if not misplaced:
        return []
    return [Answer(formula, misplaced, english.pick_up(obj, whereabouts(story, obj)))]


def announce_reach(story: Story, agent: str, container: str) -> list[Answer]:
    """One sentence for each object `agent` falsely believes to be in `container`."""
    formula = reach_query(agent, container)
    containers = story.world.containers
    return [
        Answer(formula, (obj,), english.reach(obj, whereabouts(story, obj), containers))
        for obj in solutions(story, formula)
    ]


def announce(story: Story, item: ast.Announcing, speaker: str | None = None) -> list[Answer]:
    """Check an intent or a reach against the story, then run its query.

    `speaker` stands in for an intent that names nobody (`:speaker Sally` in the shell).
    """
    if isinstance(item, ast.Reach):
        agent = story.world.resolve_agent(item.agent)
        container = story.world.resolve_thing(item.container)
        checks.present(story.world, item.agent, f"reach for {the(container)}")
        if container not in story.world.containers:
            raise pointing_at(
                f"the {container} is not a container",
                item.container,
                hint=f"to say {agent} wants it, write '{agent}: I have come to pick up the {container}.'",
            )
        return announce_reach(story, agent, container)
    name = item.speaker or (ast.Name(speaker) if speaker else None)
    if name is None:
        raise pointing_at(
            "who is speaking?",
            item,
            hint="name the speaker: 'Sally: I have come to pick up the red cube.' "
            "(in the shell, ':speaker Sally' names the speaker once for all)",
        )
    agent = story.world.resolve_agent(name)
    obj = story.world.resolve_thing(item.obj)
    if obj not in story.world.objects:
        raise pointing_at(
            f"the {obj} is a container, not an object one picks up",
            item.obj,
            hint=f"to ask what is in it, write 'What is in {the(obj)}?'",
        )
    return announce_pick_up(story, agent, obj)
