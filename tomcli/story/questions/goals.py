"""Questions about what people want and feel: `What will Anne do?`, `Does Anne like the apple?`.

A desire (`Anne wants the marble.`) predicts an action from a belief: Anne will go where she
believes the marble is, the answer to `Where will Anne look for the marble?`, and `Why?` explains
it by that question's grounds.  A liking is no belief: the story's record of it answers.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

from tomcli.language import ast
from tomcli.logic.formulas import Atom, Formula, Var
from tomcli.story.english import the
from tomcli.story.explain.explanation import Because, Clock, Explanation, Grounds, Placing, sentence_of
from tomcli.story.names import name_key
from tomcli.story.questions.answer import Answer
from tomcli.story.questions.forms import where
from tomcli.story.questions.registry import answers, explains, rests_on
from tomcli.story.sentences.events import ATTITUDES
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
    world = story.world
    # A liking may be all the story says of someone (`Ella loves the asparagus.` names nobody).
    felt = any(who == name_key(q.agent.text) for who, _thing in world.attitudes)
    agent = q.agent.text if felt and q.agent.text not in world.agents else world.resolve_agent(q.agent)
    feels = world.attitudes.get((name_key(agent), name_key(q.thing.text)))
    verb = "hates" if q.dislike else "likes"
    thing = the(q.thing.text)
    formula = Atom(LIKES, (agent, q.thing.text))
    if feels is None:
        return Answer(formula, False, f"The story does not say that {agent} {verb} {thing}.")
    value = feels != q.dislike
    said = f"{agent} {'likes' if feels else 'hates'} {thing}."
    return Answer(formula, value, f"{'Yes' if value else 'No'}: {said}")


@dataclass(frozen=True)
class Felt:
    """What a liking rests on: the last sentence that told how the agent feels about the thing."""

    formula: Formula
    agent: str
    thing: str

    def explained(self, story: Story, placing: Placing, times: Clock | None) -> Explanation:
        for index in reversed(range(story.mark())):
            statement = story.statement(index)
            if not (isinstance(statement, ast.Aside) and statement.kind in ATTITUDES):
                continue
            if statement.mentioned_agents[:1] and statement.mentioned_things[:1]:
                who, what = statement.mentioned_agents[0].text, statement.mentioned_things[0].text
                if (name_key(who), name_key(what)) == (name_key(self.agent), name_key(self.thing)):
                    line, sentence = sentence_of(statement, placing(index))
                    because = Because(line, sentence, True, "the story said so")
                    return Explanation(
                        self, (because,), f"The story said so: {sentence} (line {line}).", holds=True
                    )
        return Explanation(
            self, (), f"Nothing in the story says how {self.agent} feels about {the(self.thing)}."
        )


@explains(ast.Likes, "whether someone likes something")
def _likes_rests_on(story: Story, q: ast.Likes, answer: Answer) -> tuple[Grounds, ...]:
    """The sentence that told it: a liking is no belief, and has no events seen or missed."""
    return (Felt(answer.formula, q.agent.text, q.thing.text),)
