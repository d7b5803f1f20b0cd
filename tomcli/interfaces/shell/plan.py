"""`:plan GOAL`: what the robot should say, to whom, to make GOAL true (`tom plan`, in the shell).

The plan is shown, not told (the story stays as it was): type its sentences to make them part
of the story.  Its cost and each step's reason follow it, as `tom plan` prints them.
"""

from __future__ import annotations

from tomcli.errors import TomError
from tomcli.interfaces.shell.commands import command
from tomcli.interfaces.shell.state import ShellState
from tomcli.planning.search import ROBOT, plan


@command("plan", "GOAL", "the cheapest things the robot can say to make GOAL true (the story unchanged)")
def plan_goal(shell: ShellState, argument: str) -> None:
    if not argument:
        raise TomError(
            "':plan' needs a goal", hint="':plan Anne knows where the marble is.'", expected="a goal"
        )
    found = plan(shell.session, argument, robot=ROBOT)
    for line in found.render().splitlines():
        shell.console.print(line, highlight=False, markup=False)
