"""What containers really hold: putting back, and the Smarties task's common prior belief.

- `Anne puts the marble back.` is a put (Section 5.1's `put(i, c, b)`) into the container the
  story last took the marble out of (`World.taken_from`), refused where it never said one.
- `Everyone thinks there are smarties in the tube.` (Perner, Leekam & Wimmer 1987) is, before the
  first event, the fact `In(smarties, tube)` as common knowledge in s0.  A later fact about the
  same container that names something else (`The tube really holds pencils.`) is then what the
  tube held all along: `{+In(pencils, tube), −In(smarties, tube)}` observed by no one
  (Definition 3 with an empty observer set), so every agent keeps the prior belief until a
  sensing action shows the inside (`Sally looks inside the tube.`).
"""

from __future__ import annotations

from tomcli.errors import pointing_at
from tomcli.language import ast
from tomcli.logic.actions import Assignment, Witnessed
from tomcli.logic.formulas import in_atom
from tomcli.story import checks, english
from tomcli.story.handlers import Event, Explained, Naming, StoryContext, handles


def _put_back_event(s: ast.PutBack, obj: str, container: str, _text: str, name: Naming) -> Event:
    done = f"put {obj} back in {container}"
    return name(s.agent), done, done


@handles(ast.PutBack, explained=Explained(event=_put_back_event, actor=lambda s: s.agent.text))
def put_back(story: StoryContext, s: ast.PutBack) -> None:
    """A put into the container the object was last taken out of."""
    world = story.world
    obj = world.things.get(s.obj.text)
    source = world.taken_from.get(obj) if obj is not None else None
    if source is None:
        raise pointing_at(
            f"the story has not said where {english.the(s.obj.text)} was taken from, so not where 'back' is",
            s.obj,
            expected="an object taken out of a container earlier in the story",
            hint=f"say where: '{s.agent.text} puts the {s.obj.text} in the box.'",
        )
    story.tell_part(ast.Put(s.agent, s.obj, ast.Name(source, s.obj.span), s.span))


def _prior_event(s: ast.Prior, _obj: str, _container: str, _text: str, _name: Naming) -> Event:
    obj, container = english.the(s.obj.text), english.the(s.container.text)
    where = f"everyone thought {obj} {english.be(s.obj.text, past=True)} in {container}"
    return None, f"that {where}", where


@handles(ast.Prior, explained=Explained(event=_prior_event, placed=lambda s: (s.obj, s.container)))
def prior(story: StoryContext, s: ast.Prior) -> None:
    """Before the first event: the fact as common knowledge, the container marked as believed to hold it."""
    checks.setup(story.started, s.obj, "what everyone thinks at the start")
    story.tell_part(ast.Fact(s.obj, s.container, s.span))
    world = story.world
    world.believe(world.resolve_thing(s.container), world.resolve_thing(s.obj))


def real_contents(story: StoryContext, s: ast.Fact) -> bool:
    """`The tube really holds pencils.` after everyone came to think it holds smarties: the change
    no one saw, made and true; False (nothing done) for any other fact."""
    world = story.world
    key = world.things.get(s.container.text)
    believed = world.believed.get(key, frozenset()) if key is not None else frozenset()
    if not believed or world.things.get(s.obj.text) in believed:
        return False
    checks.not_a_room(world, s.obj)
    checks.acyclic(world, s.obj, s.container)
    obj, container = story.obj(s.obj), story.container(s.container)
    assignments = {Assignment(in_atom(obj, container), True)}
    assignments |= {Assignment(in_atom(obj, x), False) for x in world.containers if x != container}
    assignments |= {Assignment(in_atom(other, container), False) for other in believed}
    world.believe(container, None)
    story.act(Witnessed(frozenset(assignments), frozenset()))
    return True
