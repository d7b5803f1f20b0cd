"""What people want: `Anne wants the marble.`, `Anne is looking for the red cube.`, `Anne needs …`.

A desire changes no belief and is no event: it is what the questions `What will Anne do?` and
`Where will Anne go to get the marble?` and the planner's goals (`tomcli.planning`) read.  Anne
will go where she believes the object is: the prediction of `Where will Anne look for …?`.
"""

from __future__ import annotations

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.story import checks
from tomcli.story.english import the
from tomcli.story.handlers import Explained, StoryContext, handles


@handles(ast.Desire, explained=Explained(actor=lambda s: s.agent.text))
def desire(story: StoryContext, s: ast.Desire) -> None:
    world = story.world
    checks.introduced(world, s.agent, f"want {the(s.obj.text)}")
    known = world.things.get(s.obj.text)
    if known is not None and known in world.containers and known not in world.objects:
        raise pointing_at(
            f"{the(known)} is a container: one wants what is in it",
            s.obj,
            expected="an object",
            hint=f"name what {s.agent.text} wants: '{s.agent.text} wants the marble.'",
        )
    story.world.want(story.agent(s.agent), story.obj(s.obj))
