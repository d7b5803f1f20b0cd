"""The story layer's shortcuts (the front door to it): each gives exactly what the plain way gives.

- the `World.moves` gate of `follow_watches` and `Conversation.moved`: rooms are followed only
  after someone arrived or departed, compared with following them after every action;
- `placements`: reality after an action, one run of removals at a time, compared with the
  assignments applied one by one;
- `NameTable`'s memory of spellings, compared with looking every spelling up by its key;
- `Session.accepted` as kept in two lists.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tomcli.errors import TomError
from tomcli.logic.actions import Action, Assignment, PresenceChange, Witnessed
from tomcli.logic.formulas import Sees, in_atom
from tomcli.story.conversation import Conversation
from tomcli.story.names import NameTable, name_key
from tomcli.story.session import Session
from tomcli.story.world import World

AGENTS = ["Anne", "Sally", "Bob", "Cy"]
THINGS = ["cube", "ball", "box", "bin", "jar"]
ROOMS = ["room", "hall", "kitchen"]
TEMPLATES = [
    "{a} enters the {r}.",
    "{a} leaves the {r}.",
    "{a} enters.",
    "{a} leaves.",
    "{a} and {a} are in the {r}.",
    "{a} is in the {r}.",
    "The {t} is in the {t}.",
    "The {t} is in the {r}.",
    "{a} puts the {t} in the {t}.",
    "{a} moves the {t} to the {t}.",
    "{a} moves the {t} from the {t} to the {t}.",
    "{a} picks up the {t}.",
    "{a} takes the {t} out of the {t}.",
    "{a} looked in the {t}.",
    "{a} looks away.",
    "{a} looks back.",
    "{a} secretly watches {a}.",
    "{a} watches {a} through the window.",
    "{a} stops watching.",
    "{a} tells {a} that the {t} is in the {t}.",
    "{a} announces that the {t} is in the {t}.",
    "Agents trust those who left after them.",
    "Agents trust nobody.",
    "The containers are open.",
    "Where does {a} believe the {t} is?",
    "Does {a} believe that {a} believes the {t} is in the {t}?",
    "Who is in the {r}?",
    "Where is {a}?",
]


@st.composite
def lines(draw: st.DrawFn) -> list[str]:
    """Lines of every kind in any order: many are refused, as a story writer's slips are."""
    chosen = []
    for _ in range(draw(st.integers(1, 14))):
        text = draw(st.sampled_from(TEMPLATES))
        while "{" in text:
            slot = text[text.index("{") + 1]
            pool = {"a": AGENTS, "t": THINGS, "r": ROOMS}[slot]
            text = text.replace("{" + slot + "}", draw(st.sampled_from(pool)), 1)
        chosen.append(text)
    return chosen


def moved_after_every_action(self: Conversation, world: World, action, events: int) -> None:
    """`Conversation.moved` without its gate, as it was: the actor looked at after every action.
    It never sets `in_step`, so the gate of `follow_watches` never holds either."""
    if not self.rooms:
        for agent in list(world.agents):
            self._note_room(agent, world.room_of(agent), events)
        return
    actor = action.actor if isinstance(action, (Action, PresenceChange)) else None
    if actor is not None and self.rooms.get(actor) != world.room_of(actor) and actor in world.agents:
        self._note_room(actor, world.room_of(actor), events)


def told(story: list[str]) -> list[object]:
    """What each line gives: the replies (as JSON) or the refusal, and what the conversation holds."""
    session = Session()
    outcomes: list[object] = []
    for number, text in enumerate(story, start=1):
        try:
            outcome: object = [reply.to_json() for reply in session.feed(text, number)]
        except TomError as error:
            outcome = error.render()
        talk = session.story.conversation
        outcomes.append((outcome, talk.policy, talk.watches, talk.rooms, talk.stays, session.story.events))
    return outcomes


@given(lines())
def test_rooms_followed_only_after_someone_moved_as_after_every_action(story):
    fast = told(story)
    with pytest.MonkeyPatch.context() as patched:
        patched.setattr(Conversation, "moved", moved_after_every_action)
        plain = told(story)
    assert fast == plain


# ---------------------------------------------------------------------- reality after an action

atoms = st.builds(in_atom, st.sampled_from(["cube", "ball"]), st.sampled_from(["box", "bin", "jar"]))


def order_free(assigned: frozenset[Assignment]) -> bool:
    """An action as the story makes them (a put, a removal, sight): no object both put and taken out,
    nor put in two containers — where X's order would decide, two equal sets could disagree."""
    put = [a.atom.args[0] for a in assigned if a.positive and not isinstance(a.atom, Sees)]
    taken = {a.atom.args[0] for a in assigned if not a.positive and not isinstance(a.atom, Sees)}
    return len(put) == len(set(put)) and not taken & set(put)


assignments = st.frozensets(
    st.one_of(
        st.builds(Assignment, atoms, st.booleans()),
        st.builds(Assignment, st.builds(Sees, st.just("Anne"), st.just("Bob")), st.booleans()),
    ),
    max_size=8,
).filter(order_free)
locations = st.dictionaries(st.sampled_from(["cube", "ball"]), st.sampled_from(["box", "bin", "jar"]))


def one_by_one(location: dict[str, str], first: dict[str, str], assignments: frozenset[Assignment]) -> None:
    """Each `In` assignment of X in X's order, as `World.happened` applied them before `placements`."""
    for assignment in assignments:
        if isinstance(assignment.atom, Sees):
            continue
        obj, container = assignment.atom.args
        if assignment.positive:
            location[obj] = container
            first.setdefault(obj, container)
        elif location.get(obj) == container:
            del location[obj]


@settings(max_examples=examples(3))
@given(st.lists(assignments, max_size=6), locations, st.booleans())
def test_reality_after_actions_is_their_assignments_applied_one_by_one(actions, start, witnessed):
    world = World(location=dict(start), first_location=dict(start))
    location, first = dict(start), dict(start)
    for assigned in actions:
        world.happened(Witnessed(assigned, frozenset()) if witnessed else Action("Anne", assigned))
        one_by_one(location, first, assigned)
        assert world.location == location and world.first_location == first


# ---------------------------------------------------------------------- names by any spelling

spellings = st.sampled_from(
    ["ball", "Ball", "the ball", "red ball", "red_ball", "the Red Ball", "t-shirt", "t - shirt"]
)


@settings(max_examples=examples(2))
@given(st.lists(st.tuples(st.booleans(), spellings), max_size=12))
def test_a_name_is_found_by_any_spelling_before_and_after_names_are_added(steps):
    table, names = NameTable(), dict[str, str]()
    for adding, text in steps:
        if adding:
            assert table.add(text) == names.setdefault(name_key(text), text)
        assert table.get(text) == names.get(name_key(text))
        assert (text in table) == (name_key(text) in names)
    assert list(table) == list(names.values()) and len(table) == len(names)


# ---------------------------------------------------------------------- lines told


def test_accepted_lines_are_kept_with_their_numbers_and_taken_back_whole():
    session = Session()
    session.feed("Anne enters the room.", 3)
    session.feed("", 4)
    session.feed("Anne puts the cube in the box. Where is the cube?", 5)
    assert session.accepted == [
        (3, "Anne enters the room."),
        (5, "Anne puts the cube in the box. Where is the cube?"),
    ]
    session.rollback(1)
    assert session.accepted == [(3, "Anne enters the room.")] and session.mark() == 1
    session.feed("Anne leaves.")
    assert session.accepted[-1] == (2, "Anne leaves.")
