"""Helpful announcements (Section 6.3): speak up only when an agent holds a false belief.

"I have come to pick up c" runs `φ(x) := In(c, x) ∧ ¬B_i In(c, x)`; if `φ(x)^s` is empty,
i knows where c is and the robot stays quiet, otherwise it says "c is in In(c, x)^s".
Agent i reaching for box b runs `ψ(x) := ¬In(x, b) ∧ B_i In(x, b)` and, for each c in
`ψ(x)^s`, says "If you are looking for c, it is now in In(c, x)^s".  Both are ordinary
model queries (Definition 4), built and run by `tomcli.story.queries`.  When the robot
stays quiet, `silence` says why, so that a log can show the decision.
"""

from __future__ import annotations

from dataclasses import dataclass

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.logic.formulas import Formula
from tomcli.story import checks, english
from tomcli.story.english import the
from tomcli.story.queries import pick_up_query, reach_query, solutions, whereabouts
from tomcli.story.questions.answer import Answer
from tomcli.story.story import Story

SILENT = "silent"  # the kind of a reply for an announcement not made: only a log records it


@dataclass(frozen=True)
class Silence:
    """An announcement the robot chose not to make: the query that found nothing, and why."""

    formula: Formula
    reason: str  # "Sally knows where the red cube is."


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
    name = _speaker(item, speaker)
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


def silence(story: Story, item: ast.Announcing, speaker: str | None = None) -> Silence:
    """Why `announce` said nothing to `item` (which it has checked): nobody holds the false belief."""
    if isinstance(item, ast.Reach):
        agent = story.world.resolve_agent(item.agent)
        return reach_silence(agent, story.world.resolve_thing(item.container))
    name = _speaker(item, speaker)
    assert name is not None, "announce refuses an intent that names no speaker"
    agent, obj = story.world.resolve_agent(name), story.world.resolve_thing(item.obj)
    return Silence(pick_up_query(agent, obj), english.knows_where(agent, obj))


def reach_silence(agent: str, container: str) -> Silence:
    """Why nothing is said to `agent` reaching for `container`: she holds no false belief about it."""
    return Silence(reach_query(agent, container), english.no_false_belief_in(agent, container))


def _speaker(item: ast.Intent, speaker: str | None) -> ast.Name | None:
    """Who says an intent: the name it gives, else the session's speaker."""
    return item.speaker or (ast.Name(speaker) if speaker else None)
