"""Section 6.3's helpful announcements as the planner's one-step case.

The paper's robot, seeing i reach for box b, says where each object i wrongly believes to be in
b really is; hearing "I have come to pick up c", it says where c is unless i believes so already.
As plans: the goal is that i will look for each such object where it is, and the robot may only
tell i (after coming in, if it is not in the room): the plan of one telling a goal needs is the
announcement, and a goal already true is the robot's silence.  `tomcli.story.announcements`
keeps answering the triggers by its two queries; this module is how a test shows the two agree.
"""

from __future__ import annotations

from tomcli.language import ast
from tomcli.planning.search import ROBOT, plan
from tomcli.story.queries import reach_query, solutions, whereabouts
from tomcli.story.session import Session

SAYING = ("come in", "tell")  # the paper's robot speaks to the one who asked, or reached


def helpful_claims(session: Session, agent: str, objects: tuple[str, ...]) -> tuple[tuple[str, str], ...]:
    """(object, container) the robot says to `agent`, planned: one telling per object, none if she
    will look for it where it is already."""
    story = session.story
    said: list[tuple[str, str]] = []
    for obj in objects:
        places = whereabouts(story, obj)
        if not places:
            continue  # in no container: there is nowhere to send her (the paper's query finds none)
        wanted = ast.Wanted(ast.Whether((ast.Name(agent),), ast.InProp(ast.Name(obj), ast.Name(places[0]))))
        found = plan(session, ast.Goal((wanted,)), robot=ROBOT, kinds=SAYING, max_steps=2)
        said += [(s.claim.obj, s.claim.container) for p in found.steps if (s := p.step).claim is not None]
    return tuple(said)


def planned_reach(session: Session, agent: str, container: str) -> tuple[tuple[str, str], ...]:
    """What the robot says to `agent` reaching for `container`, planned for each object she
    wrongly believes is in it (Section 6.3's ψ(x))."""
    return helpful_claims(session, agent, solutions(session.story, reach_query(agent, container)))


def planned_pick_up(session: Session, agent: str, obj: str) -> tuple[tuple[str, str], ...]:
    """What the robot says to `agent` come to pick up `obj`, planned."""
    return helpful_claims(session, agent, (obj,))
