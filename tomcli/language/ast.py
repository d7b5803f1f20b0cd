"""Typed, immutable syntax of the story language, as the parser's transformer builds it.

Every node keeps the columns it came from (`span`, excluded from equality), so that the
story layer can point at the exact word of a line when it refuses a sentence.
"""

from __future__ import annotations

from collections.abc import Iterator
from enum import StrEnum

from tomcli.language.node import Node
from tomcli.logic.formulas import Formula

Span = tuple[int, int]  # 1-based start column, end column (exclusive)
NOWHERE: Span = (0, 0)  # the span of a node made by hand, not read from a line


class Name(Node):
    """A name as written: an agent (`Sally`) or an object/container/room (`red cube`)."""

    text: str
    span: Span = NOWHERE

    def __str__(self) -> str:
        return self.text


# ---------------------------------------------------------------- story sentences


class Enter(Node):
    """`Sally enters [the kitchen]`; `back`: she comes back naming no room (`returns`, `comes
    back`, `enters again`), so a story with named rooms means the room she last left."""

    agent: Name
    room: Name | None
    span: Span = NOWHERE
    back: bool = False


class Leave(Node):
    """`Sally leaves [the room]`; `out`: she goes out of the story (`goes home`, `goes out to play`),
    from whichever room she is in."""

    agent: Name
    room: Name | None
    span: Span = NOWHERE
    out: bool = False


class At(StrEnum):
    """How a sentence says an object is at a place: `in the box`, `on the table`, `under the mat`,
    `behind the sofa`.  The logic has one relation, `In`; answers say the place as the story did."""

    inside = "in"
    on = "on"
    under = "under"
    behind = "behind"


class Put(Node):
    agent: Name
    obj: Name
    container: Name
    span: Span = NOWHERE
    at: At = At.inside


class Hide(Node):
    """`Sally hides the marble in the box.`: a put that no one but Sally observes."""

    agent: Name
    obj: Name
    container: Name
    span: Span = NOWHERE


class Remove(Node):
    """`removes … from …`, `takes … out of …`, or `picks up …` (no container named)."""

    agent: Name
    obj: Name
    container: Name | None
    span: Span = NOWHERE


class Move(Node):
    """A removal, then a put: two actions by the same agent (Section 6.2)."""

    agent: Name
    obj: Name
    source: Name | None
    target: Name
    span: Span = NOWHERE
    carried: bool = False  # `carried … into`: said of a container, or refused where a room is meant
    at: At = At.inside  # `moves the keys onto the shelf`: answers say `on the shelf`


class Fact(Node):
    """`The red cube is in box 1.`: common knowledge in the initial state; `room`: the sentence
    says the place is a room (`… the box in the kitchen`), so the object is a container there."""

    obj: Name
    container: Name
    span: Span = NOWHERE
    at: At = At.inside
    room: bool = False


class PutBack(Node):
    """`Anne puts the marble back.`: a put into the container the story last took it out of."""

    agent: Name
    obj: Name
    span: Span = NOWHERE


class GoTo(Node):
    """`Maxi goes to the playground.`: entering it where the story names its rooms; in a story of
    the one room, a place elsewhere, so leaving the room."""

    agent: Name
    place: Name
    span: Span = NOWHERE


class Prior(Node):
    """`Everyone thinks there are smarties in the tube.`: a belief all hold from the start, true
    until a later fact about the same container says what it really holds (the Smarties task)."""

    obj: Name
    container: Name
    span: Span = NOWHERE


class Presence(Node):
    """`A, B and C are in the room.`: present from the start, seeing each other."""

    agents: tuple[Name, ...]
    room: Name
    span: Span = NOWHERE


# ---------------------------------------------------------------- watching, telling, trust (beyond the paper)


class Watch(Node):
    """`Sally secretly watches Anne.` (nobody notices) / `Sally watches Anne through the window.`"""

    watcher: Name
    watched: Name
    secret: bool
    span: Span = NOWHERE


class StopWatching(Node):
    """`Sally stops watching [Anne].`"""

    watcher: Name
    watched: Name | None
    span: Span = NOWHERE


class Way(StrEnum):
    """How a telling reaches its hearers: where they are together (whoever else sees the teller sees
    that something is said), in secret (no one else sees anything), or apart (`phones`, `writes to`:
    they need not be together)."""

    together = "together"
    secretly = "secretly"
    apart = "apart"


class Tell(Node):
    """`Anne [privately|secretly] tells Sally [and Bob] that …`, `Anne phones Sally and tells her that
    …`; no listeners: `Anne announces that …`."""

    speaker: Name
    listeners: tuple[Name, ...]
    claim: Proposition
    span: Span = NOWHERE
    way: Way = Way.together


class TrustPolicy(StrEnum):
    """Whom a listener believes when told something; Hi-ToM's rule: a speaker who left the room later."""

    everyone = "everyone"
    nobody = "nobody"
    hitom = "hitom"


class Trust(Node):
    """`Agents trust everyone | nobody | those who left after them.` (Hi-ToM's rule)."""

    policy: TrustPolicy
    span: Span = NOWHERE


Conversation = Watch | StopWatching | Tell | Trust

# ---------------------------------------------------------------- rooms, looking, asides (benchmark stories)


class Together(Node):
    """Sentences said as one, told in order: the same for each of a group (`Liam, Jack and Hannah
    entered the pantry.`), an action and a going (`Sally puts the marble in her basket and goes
    out for a walk.`), or a sentence and its check (`While Sally is away, …`: the parts, then `Away`)."""

    statements: tuple[Statement, ...]
    span: Span = NOWHERE


class Gaze(Node):
    """`Sally looks away.` / `Sally looks back.`: she stops / starts seeing the others in her room."""

    agent: Name
    away: bool
    span: Span = NOWHERE


class Look(Node):
    """`Aria looked in the green_box.`: Aria sees what is in it; whoever sees Aria sees that.
    `empty`: `Pepper sees that box 1 is empty.`, which the story must have it be."""

    agent: Name
    container: Name
    span: Span = NOWHERE
    empty: bool = False


class Setting(Node):
    """`The containers are open.` / `closed`: whether entering a room shows what they hold."""

    name: Name
    open_containers: bool
    span: Span = NOWHERE


class Aside(Node):
    """A sentence that changes no belief: `Ella loves the asparagus`, `Phone rang.`; the agents and
    things it names are what `She`, `it` in the next sentence may mean."""

    kind: str
    span: Span = NOWHERE
    mentioned_agents: tuple[Name, ...] = ()
    mentioned_things: tuple[Name, ...] = ()


class Away(Node):
    """`While Sally is away, Anne …`: Sally does not see Anne (or, with no one acting, is in no room),
    checked after the sentence it opens."""

    agent: Name
    actor: Name | None
    span: Span = NOWHERE


class Saw(Node):
    """`Sally saw Anne put the marble in the basket.`: Sally sees Anne, checked after the action."""

    agent: Name
    actor: Name
    span: Span = NOWHERE


class Stay(Node):
    """`Jack made no movements and stayed in the porch for 1 minute.`: nothing happens."""

    agent: Name
    room: Name
    span: Span = NOWHERE


# ---------------------------------------------------------------- witnesses named by the sentence


class Referring(Node):
    """A sentence with a pronoun (`She goes out for a walk.`, `Anne puts it in the box.`): the session
    reads it with the one agent or object the sentence before names (`tomcli.story.pronouns`)."""

    statement: Statement
    span: Span = NOWHERE


def names_in(value: object) -> Iterator[Name]:
    """Every name a node holds, in order, however deep."""
    if isinstance(value, Name):
        yield value
    elif isinstance(value, Node):
        for field in value.fields:
            yield from names_in(getattr(value, field))
    elif isinstance(value, tuple):
        for part in value:
            yield from names_in(part)


class Observed(Node):
    """`Diego moved the scarf to the bin and Amir witnessed it` / `… but Amir did not notice`.

    `seen`: observed by the actor and those named; otherwise by whoever sees the actor but those named.
    """

    action: Put | Remove | Move
    witnesses: tuple[Name, ...]
    seen: bool
    span: Span = NOWHERE


class Noticed(Node):
    """`Both Diego and Amir noticed that the scarf is in the basket.`: a fact seen by exactly those named."""

    witnesses: tuple[Name, ...]
    fact: InProp
    span: Span = NOWHERE


Benchmark = (
    Together | Look | Setting | Aside | Away | Saw | Stay | Observed | Noticed | PutBack | Prior | GoTo
)


class Unseen(Node):
    """`Pepper cannot see the basket.` (`seen` false) / `Pepper can see the basket again.` (true):
    whether the agent observes what goes into the container or comes out of it."""

    agent: Name
    container: Name
    seen: bool
    span: Span = NOWHERE


class Desire(Node):
    """`Anne wants the marble.` / `is looking for` / `needs`: she will go where she believes it is."""

    agent: Name
    obj: Name
    span: Span = NOWHERE


class ExpectedBack(Node):
    """`Anne will be back.`: Anne, out of the room, is expected to come back of her own accord."""

    agent: Name
    span: Span = NOWHERE


class WaitFor(Node):
    """`Robot waits for Anne to come back.`: Anne, expected back, comes into the waiter's room."""

    agent: Name
    awaited: Name
    span: Span = NOWHERE


Statement = (
    Enter
    | Leave
    | Put
    | Hide
    | Remove
    | Move
    | Fact
    | Presence
    | Gaze
    | Conversation
    | Benchmark
    | Unseen
    | Desire
    | ExpectedBack
    | WaitFor
)


# ---------------------------------------------------------------- questions


class InProp(Node):
    obj: Name
    container: Name
    negated: bool = False
    span: Span = NOWHERE


class SeesProp(Node):
    observer: Name
    observed: Name
    span: Span = NOWHERE


Proposition = InProp | SeesProp


class Where(Node):
    """`Where is c?`, `Where does A believe [B thinks] c is?`, `Where will A look for c?`."""

    believers: tuple[Name, ...]
    obj: Name
    looks: bool = False


class WhereEach(Node):
    """`Where do A and B think c is?` / `Where will A and B look for c?`: `question` asked of each
    agent of the group in turn, as its first believer."""

    group: tuple[Name, ...]
    question: Where


class Whether(Node):
    """A yes/no question: `Does A believe … c is in b?`, `Is c in b?`, `Does A see B?`."""

    believers: tuple[Name, ...]
    proposition: Proposition


class WhatIn(Node):
    """`What does A believe is in b?` / `What is in b?`."""

    believers: tuple[Name, ...]
    container: Name


class Who(Node):
    """`Who believes [that] [B believes] c is in b?`: the first believer is the unknown."""

    believers: tuple[Name, ...]
    proposition: Proposition


class WhoKnows(Node):
    """`Who knows where c is?`: the agents whose belief about c is true and certain (`Knows`)."""

    obj: Name


class Formal(Node):
    """A formula of Definition 1 with variables, asked directly (Definition 4)."""

    formula: Formula


class Knows(Node):
    """`Does [B believe that] A know where [C thinks] c is?`: A's belief about c (about C's belief
    about c) is true and certain."""

    believers: tuple[Name, ...]
    agent: Name
    obj: Name
    inner: tuple[Name, ...] = ()


class KnowsThat(Node):
    """`Does [B believe that] A know that [C thinks] p?`: knowledge as true belief, `p ∧ B_A p`
    (with C, `B_C p ∧ B_A B_C p`)."""

    believers: tuple[Name, ...]
    agent: Name
    proposition: Proposition
    inner: tuple[Name, ...] = ()


class KnowsKnowing(Node):
    """`Does [B think that] A know that C [does not] know where c is?`, or with no A, `Does B think
    that C does not know where c is?`: C's knowing where c is (or not) as what A knows (true, and
    A believes it) or what the believers hold."""

    believers: tuple[Name, ...]
    agent: Name | None
    knower: Name
    obj: Name
    negated: bool


class InRoom(Node):
    """Presence: `Who is in the room?` (no agent), `Where is Sally?` (no room), `Is Sally in the room?`."""

    agent: Name | None
    room: Name | None


class WhereWas(Node):
    """`Where was the potato at the beginning?`: memory, from the story's history."""

    obj: Name


class WhereBefore(Node):
    """`Where was the pear before Mira moved it?`: memory, where it was just before her last put of it."""

    agent: Name
    obj: Name


class WherePut(Node):
    """`Where did Sally put the marble?` (or hide, place, drop): memory, the place of her last put of it."""

    agent: Name
    obj: Name


class WhoPut(Node):
    """`Who put the marble [in the basket]?`: memory, the agent of the story's last put of it (there)."""

    obj: Name
    container: Name | None


class WhoHas(Node):
    """`Who has the marble?`: memory, who last took it and has put it nowhere since, or who the story
    says has it (`Sally has a marble.`)."""

    obj: Name


class WhoSaw(Node):
    """`Who saw Sally put the marble in the basket?`: memory, who observed the story's last such action
    (Definition 3: the actor and whoever saw the actor then, as its witness sentence says)."""

    action: Put | Hide | Remove | Move


class LookingIn(Node):
    """`Which box will Sally look in?`: where she will look for the one object the story has."""

    believers: tuple[Name, ...]
    agent: Name


class Why(Node):
    """`Why does A believe [B thinks] p?`, `Why will A look for c in b?`, `Why is c in b?` (no believers);
    with no proposition, `Why?`: the answer before it."""

    believers: tuple[Name, ...]
    proposition: Proposition | None


class Likes(Node):
    """`Does Anne like the apple?` (`Does Anne hate …?`: `dislike`): an attitude the story told
    (`Anne hates the apple.`), which is no belief."""

    agent: Name
    thing: Name
    dislike: bool = False


class WhatWillDo(Node):
    """`What will Anne do?`: look for what she wants where she believes it is."""

    agent: Name


Question = (
    Where
    | WhereEach
    | Whether
    | WhatIn
    | Who
    | WhoKnows
    | Formal
    | Knows
    | KnowsThat
    | KnowsKnowing
    | InRoom
    | WhereWas
    | WhereBefore
    | WherePut
    | WhoPut
    | WhoHas
    | WhoSaw
    | LookingIn
    | Why
    | Likes
    | WhatWillDo
)


class Said(Node):
    """An expectation on the English itself: `=> "Sally saw … (line 2)."`."""

    text: str


Expected = bool | tuple[tuple[str, ...], ...] | Said


class Asked(Node):
    """A question as it stands on a line, with the answer the story expects, if any."""

    question: Question
    expected: Expected | None
    span: Span = NOWHERE


# ---------------------------------------------------------------- helpful announcements (Section 6.3)


class Intent(Node):
    """`Sally: I have come to pick up the red cube.`; no speaker: whoever the shell says speaks."""

    speaker: Name | None
    obj: Name
    span: Span = NOWHERE


class Reach(Node):
    """`Sally reaches for box 1.`: she means to take something she believes is in it."""

    agent: Name
    container: Name
    span: Span = NOWHERE


Announcing = Intent | Reach

Item = Statement | Asked | Announcing | Referring


# ---------------------------------------------------------------- goals (`tom plan --goal`)


class EveryoneKnows(Node):
    """`Everyone knows where the marble is.`: each agent of the story, the planning robot aside."""

    obj: Name


class DesiresMet(Node):
    """`Everyone who wants the marble will look for it where it is.`; with no object (`Everyone who
    wants something finds it.`), every desire of the story, whatever it names."""

    obj: Name | None


class Wanted(Node):
    """One clause of a goal: a yes/no question whose answer should be yes (no, if `negated`)."""

    question: Question | EveryoneKnows | DesiresMet
    negated: bool = False


class Goal(Node):
    """What a plan should make true: every clause at once."""

    clauses: tuple[Wanted, ...]
