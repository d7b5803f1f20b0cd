"""Questions about what people want and feel: `What will Anne do?`, `Does Anne like the apple?`.

A desire (`Anne wants the marble.`) predicts an action from a belief: Anne will go where she
believes the marble is, the answer to `Where will Anne look for the marble?`, and `Why?` explains
it by that question's grounds.  A liking is no belief: the story's record of it answers.
"""

from __future__ import annotations

from typing import cast

from tomcli.language import ast
from tomcli.logic.formulas import Atom, Var
from tomcli.story.english import the
from tomcli.story.explain.explanation import Grounds
from tomcli.story.names import name_key
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.forms import where
from tomcli.story.questions.registry import answers, explains, rests_on
from tomcli.story.story import Story

WANTS, LIKES = "Wants", "Likes"  # the predicates these answers' formulas name (no engine holds them)


def wanted_looks(story: Story, agent: ast.Name) -> list[ast.Where]:
    """`Where will Anne look for c?` for each object c she wants, in the order the story told."""
    wanted = story.world.desires.get(story.world.resolve_agent(agent), ())
    return [ast.Where((agent,), ast.Name(obj, agent.span), looks=True) for obj in wanted]


@answers(ast.WhatWillDo)
def what_will_do(story: Story, q: ast.WhatWillDo) -> Answer:
    """Look for each thing she wants where she believes it is; nothing said if she wants nothing."""
    agent = story.world.resolve_agent(q.agent)
    looks = wanted_looks(story, q.agent)
    if not looks:
        return Answer(Atom(WANTS, (agent, Var("x"))), (), f"The story does not say what {agent} wants.")
    parts = tuple(where(story, look) for look in looks)
    said = " ".join(
        f"{agent} wants {the(look.obj.text)}: {part.say}" for look, part in zip(looks, parts, strict=True)
    )
    places = tuple(sorted({place for part in parts for place in cast(tuple[str, ...], part.value)}))
    return Answer(parts[-1].formula, places, said, parts)


@explains(ast.WhatWillDo, "what someone will do to get what they want")
def _what_will_do_rests_on(story: Story, q: ast.WhatWillDo, answer: Answer) -> tuple[Grounds, ...]:
    """Where she believes each thing she wants is."""
    return tuple(
        ground
        for look, part in zip(wanted_looks(story, q.agent), answer.parts, strict=False)
        for ground in rests_on(story, look, part)
    )


@answers(ast.Likes, off_the_model="a liking is no belief: the story's record of it answers, not a model")
def likes(story: Story, q: ast.Likes) -> Answer:
    """What the story said of her feeling for the thing; no answer of it is a no."""
    agent = story.world.resolve_agent(q.agent)
    feels = story.world.attitudes.get((name_key(agent), name_key(q.thing.text)))
    verb = "hates" if q.dislike else "likes"
    thing = the(q.thing.text)
    formula = Atom(LIKES, (agent, q.thing.text))
    if feels is None:
        return Answer(formula, False, f"The story does not say that {agent} {verb} {thing}.")
    value = feels != q.dislike
    said = f"{agent} {'likes' if feels else 'hates'} {thing}."
    return Answer(formula, value, f"{'Yes' if value else 'No'}: {said}")
