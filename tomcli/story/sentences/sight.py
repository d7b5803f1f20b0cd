"""What an agent cannot see: `Pepper cannot see the basket.` / `Pepper can see the basket again.`

Definition 3 makes everyone who sees the actor an observer of the action.  An agent that cannot
see a container (a camera whose field of view leaves it out, a box behind a screen) sees the
actor act, but not what goes into that container or comes out of it: an action that changes
what the container holds is then a `Witnessed` action, observed by those who see the actor
(and the actor), less whoever cannot see a container it changes.  Actions that change no
container out of an agent's sight are as before, so a story without these sentences is the
paper's.
"""

from __future__ import annotations

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.logic.actions import Action, Witnessed
from tomcli.logic.formulas import IN, Atom, Sees
from tomcli.story import checks, english
from tomcli.story.handlers import Explained, StoryContext, handles


def _outing(s: ast.Unseen) -> tuple[ast.Name, str | None]:
    """What an explanation says of an agent that stopped seeing a container (nothing of one that
    sees it again: that takes no one out of sight)."""
    return s.agent, None if s.seen else _sight(s)[1]


def _sight(s: ast.Unseen) -> tuple[ast.Name, str]:
    """The agent whose sight the sentence changes, and how."""
    container = english.the(s.container.text)
    return s.agent, f"could see {container} again" if s.seen else f"could not see {container}"


@handles(ast.Unseen, explained=Explained(outing=_outing, sight=_sight))
def unseen(story: StoryContext, s: ast.Unseen) -> None:
    # An agent the story has not brought in would be invented here, believing whatever is so.
    container = english.the(s.container.text)
    checks.present(story.world, s.agent, f"see {container} again" if s.seen else f"stop seeing {container}")
    known = story.world.things.get(s.container.text)
    if known is not None and known in story.world.objects:
        raise pointing_at(
            f"the {known} is an object, not a container",
            s.container,
            hint=f"'cannot see' takes a container: e.g. '{s.agent.text} cannot see the box.'",
        )
    agent, container = story.agent(s.agent), story.container(s.container)
    story.conversation.set_unseen(agent, container, not s.seen)


def seen_only(story: StoryContext, action: Action) -> Action | Witnessed:
    """The action as observed when some agents cannot see a container it changes (as reality
    has it: a removal changes only the container the object is in)."""
    changed = {
        a.atom.args[1]
        for a in action.assignments
        if isinstance(a.atom, Atom) and a.atom.predicate == IN and story.holds(a.atom) != a.positive
    }
    blind = {
        agent
        for agent, containers in story.conversation.unseen.items()
        if agent != action.actor and not containers.isdisjoint(changed)
    }
    if not blind:
        return action
    seeing = frozenset(k for k in story.world.agents if story.holds(Sees(k, action.actor)))
    return Witnessed(action.assignments, (seeing | {action.actor}) - blind)
