"""Stories as other generators and hands write them (benchmarks' phrasings): witnesses named by the sentence,
narrated presence, one word as a room and a container, names as written, trailing `now`."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.examples import examples
from tests.support.literal_del import LiteralStory
from tests.support.storytelling import answer, tell
from tomcli.errors import TomError
from tomcli.logic.actions import Witnessed
from tomcli.logic.formulas import Atom, Believes
from tomcli.story.names import name_key

ROOMS = """
Jackson entered the pantry.
Lily entered the pantry.
The sweatshirt is in the bin.
"""


# ---------------------------------------------------------------------- witnesses


@pytest.mark.parametrize(
    "clause, bea_sees",
    [
        ("and Amir witnessed the action", False),
        ("and Amir witnessed it", False),
        (", but Amir did not witness the action", True),
        ("but Amir did not notice", True),
        ("and Amir did not notice", True),
        ("and Amir and Bea witnessed the move", True),
    ],
)
def test_a_witnessed_action_is_seen_by_those_named(clause, bea_sees):
    session = tell(
        "Diego, Amir and Bea are in the room.\nThe scarf is in the basket.\n"
        f"Diego moved the scarf to the bin {clause}."
    )
    amir_sees = "did not" not in clause
    assert answer(session, "Where does Amir believe the scarf is?") == (
        ("bin",) if amir_sees else ("basket",)
    )
    assert answer(session, "Where does Bea believe the scarf is?") == (("bin",) if bea_sees else ("basket",))
    assert answer(session, "Where does Diego believe the scarf is?") == ("bin",)
    assert all(isinstance(a, Witnessed) for a in session.story.actions)
    assert session.story.engine_name == "view"  # observability per action: the fast engine supports it


def test_witnesses_know_who_else_witnessed():
    session = tell(
        "A, B and C are in the room.\nThe ball is in the box.\nA puts the cube in the box and B witnessed it."
    )
    assert answer(session, "Where does B believe A believes the cube is?") == ("box",)
    assert answer(session, "Where does A believe C believes the cube is?") == ()
    assert answer(session, "Where does B believe C believes the cube is?") == ()


def test_noticing_a_fact_is_seen_by_exactly_those_named():
    session = tell(
        "Diego, Amir and Bea are in the room.\nDiego puts the hat in the box.\n"
        "Both Diego and Amir noticed that the scarf is in the basket."
    )
    assert answer(session, "Where does Amir believe the scarf is?") == ("basket",)
    assert answer(session, "Where does Bea believe the scarf is?") == ()
    assert answer(session, "Where does Amir believe Diego believes the scarf is?") == ("basket",)


def test_a_witness_must_be_an_agent_of_the_story():
    session = tell("A and B are in the room.\nThe ball is in the box.")
    with pytest.raises(TomError, match="no agent called 'Zed'"):
        session.feed("A moves the ball to the basket and Zed witnessed it.")
    assert answer(session, "Where is the ball?") == ("box",)


def test_getting_distracted_is_looking_away():
    session = tell("A and B are in the room.\nB got distracted.\nA puts the ball in the box.\nB looked back.")
    assert answer(session, "Where does B believe the ball is?") == ()
    assert answer(session, "Does A believe B sees A?") is True


AGENTS = ("A", "B", "C")
CONTAINERS = ("basket", "box", "bin")
CLAUSES = ("", " and {w} witnessed the action", " but {w} did not witness it", " and {w} did not notice")


def _group(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


@given(
    st.lists(
        st.tuples(st.integers(0, 3), st.integers(0, 2), st.integers(0, 2), st.integers(1, 7)), max_size=7
    )
)
def test_witness_constructs_agree_with_the_literal_definition_3(steps):
    """Random stories of moves in each witness clause and of noticed facts, against the literal
    Definition 3 of tests/support/literal_del.py with the observers each construct gives."""
    lines = ["A, B and C are in the room.", "The ball is in the basket."]
    literal = LiteralStory(AGENTS, CONTAINERS, present=set(AGENTS), facts={("In", "ball", "basket")})
    literal.begin()
    where = "basket"
    for clause, actor_index, target_index, mask in steps:
        actor, target = AGENTS[actor_index], CONTAINERS[target_index]
        named = [a for i, a in enumerate(AGENTS) if mask >> i & 1]
        if clause == 3 and target_index == 0:  # where the ball is, noticed by those named
            lines.append(
                f"{'Both ' if len(named) > 1 else ''}{_group(named)} noticed that the ball is in the {where}."
            )
            literal.act(actor, {(True, ("In", "ball", where)), *_out(where)}, frozenset(named))
            continue
        if clause == 0:
            observers = None
        elif clause == 1:
            observers = frozenset({actor, *named})
        else:
            observers = (literal.current().observers(actor, frozenset()) | {actor}) - set(named)
        lines.append(f"{actor} moved the ball to the {target}{CLAUSES[clause].format(w=_group(named))}.")
        literal.act(actor, _out(None), observers)
        literal.act(actor, {(True, ("In", "ball", target))}, observers)
        where = target
    session = tell("\n".join(lines))
    state = literal.current()
    for a in AGENTS:
        for b in AGENTS:
            for c in CONTAINERS:
                inner = Atom("In", ("ball", c))
                for formula in (Believes(a, inner), Believes(a, Believes(b, inner))):
                    assert session.story.holds(formula) == state.satisfies(formula), (lines, formula)


def _out(kept: str | None) -> set:
    return {(False, ("In", "ball", x)) for x in CONTAINERS if x != kept}


# ---------------------------------------------------------------------- rooms, names, presence


def test_narrated_presence_mid_story_is_entering():
    session = tell(
        ROOMS
        + "Alexander entered the hall.\nAlexander is in the pantry.\nLily is in the pantry.\n"
        + "Jackson moved the sweatshirt to the box."
    )
    assert answer(session, "Where does Alexander think the sweatshirt is?") == ("box",)
    told = tell(
        ROOMS
        + "Alexander entered the hall.\nAlexander entered the pantry.\n"
        + "Jackson moved the sweatshirt to the box."
    )
    assert session.story.actions == told.story.actions  # exactly `Alexander entered the pantry.`


def test_one_word_is_a_room_and_a_container():
    session = tell(ROOMS + "Jackson moved the sweatshirt to the pantry.\nThe pantry is in the pantry.")
    assert answer(session, "Where is the sweatshirt really?") == ("pantry",)
    assert answer(session, "Where does Lily think the sweatshirt is?") == ("pantry",)
    assert "pantry" in session.story.world.room_names and "pantry" in session.story.world.containers


def test_a_fact_about_an_object_takes_the_container_sense_of_a_room_s_name():
    session = tell(ROOMS + "Jackson moved the sweatshirt to the pantry.\nThe pantry is in the pantry.")
    session.feed("The apple is in the pantry.")  # narrated: the container, not the room
    assert answer(session, "Where is the apple really?") == ("pantry",)
    assert answer(session, "Where does Jackson think the apple is?") == ("pantry",)


def test_entering_a_container_s_name_is_entering_a_room_of_that_name():
    session = tell(
        ROOMS + "Lily exited the pantry.\nLily entered the bin."
    )  # the sentence decides: a room or a container
    assert session.story.world.room_of("Lily") == "bin" and "bin" in session.story.world.containers


@pytest.mark.parametrize(
    "put, asked",
    [
        ("the t - shirt", "the t-shirt"),
        ("the t-shirt", "the T - Shirt"),
        ("the TV box", "the tv_box"),
        ("the green_basket now", "the Green Basket"),
    ],
)
def test_names_as_written_are_one_name_and_answers_keep_the_story_spelling(put, asked):
    session = tell(f"Zoë entered the TV room.\nMary-Ann entered the TV_room.\nZoë puts {put} in the box.")
    written = put.removeprefix("the ").removesuffix(" now")
    (reply,) = session.feed(f"Where is {asked}?")
    assert reply.answer.value == ("box",) and written in reply.answer.say
    assert list(session.story.world.room_names) == ["TV room"]


@pytest.mark.parametrize("name", ["Zoë", "Mary-Ann", "O'Neil", "Łukasz", "Ana-María"])
def test_people_s_names_are_agent_names(name):
    session = tell(f"{name} enters.\n{name} puts the ball in the box.")
    assert answer(session, f"Where does {name} believe the ball is?") == ("box",)


def test_an_error_column_after_non_ascii_letters_is_right():
    session = tell("Zoë enters.")
    with pytest.raises(TomError) as raised:
        session.feed("Zoë puts the ball in the box Anne.")
    assert raised.value.column == len("Zoë puts the ball in the box ") + 1


def test_trailing_now_is_not_part_of_a_name():
    session = tell(
        "A enters.\nA puts the radish in the box.\n"
        "A publicly claimed that the radish is in the green_basket now."
    )
    assert answer(session, "Where is the radish now?") == ("box",)
    assert (
        "green_basket" in session.story.world.things and "green_basket now" not in session.story.world.things
    )


# ---------------------------------------------------------------------- every construct in every spelling

ROOM_SPELLINGS = {
    "TV room": ("the TV room", "the TV_room", "the tv room"),
    "pantry": ("the pantry", "the Pantry"),
}
THING_SPELLINGS = {
    "t-shirt": ("the t-shirt", "the t - shirt", "the T-Shirt"),
    "green_basket": ("the green_basket", "the green basket", "the Green Basket"),
    "pantry": ("the pantry", "the Pantry"),
    "box": ("the box", "the Box"),
}
CONTAINER_ROOM = {"green_basket": "TV room", "pantry": "pantry", "box": "pantry"}
PEOPLE = ("Zoë", "Mary-Ann", "O'Neil")
SEEN = (" and {w} witnessed the action", " and {w} witnessed it")
UNSEEN = (", but {w} did not witness the action", " but {w} did not notice", " and {w} did not notice")
AWAY, BACK = ("got distracted", "looked away", "turned away"), ("looked back", "turns back")


def _spelled(story: list[tuple[str, tuple]], choice: int) -> str:
    """The story with every name and phrase in spelling number `choice` (0: the first of each)."""
    lines = []
    for template, options in story:
        lines.append(template.format(*(option[choice % len(option)] for option in options)))
    return "\n".join(lines)


@settings(max_examples=examples(0.4))
@given(
    st.lists(st.tuples(st.integers(0, 6), st.integers(0, 2), st.integers(0, 5)), max_size=10),
    st.integers(1, 5),
)
def test_every_spelling_of_every_construct_is_read_and_means_the_same(steps, choice):
    """Random ToMi-style stories in named rooms, with narrated presence, a room and a container of one
    name, names written several ways, trailing `now`, witnesses and distraction: none is refused, and
    each spelling gives the beliefs the first spelling gives."""
    room_of = {"Zoë": "pantry", "Mary-Ann": "TV room"}
    where = "box"
    away: set[str] = set()
    story: list[tuple[str, tuple]] = [
        ("Zoë entered {}.", (ROOM_SPELLINGS["pantry"],)),
        ("Mary-Ann entered {}.", (ROOM_SPELLINGS["TV room"],)),
        ("{} is in {}.", (THING_SPELLINGS["pantry"], ROOM_SPELLINGS["pantry"])),
        ("{} is in {}.", (THING_SPELLINGS["box"], ROOM_SPELLINGS["pantry"])),
        ("{} is in {}.", (THING_SPELLINGS["green_basket"], ROOM_SPELLINGS["TV room"])),
        ("{} is in {}{}.", (THING_SPELLINGS["t-shirt"], THING_SPELLINGS["box"], ("", " now"))),
    ]
    for kind, who, which in steps:
        agent = PEOPLE[who]
        room = room_of.get(agent)
        if kind == 0:  # entering another room, or narrated presence
            target = "TV room" if room == "pantry" else "pantry"
            verb = ("{} entered {}.", "{} came into {}.", "{} is in {}.")[which % 3]
            story.append((verb.replace("{}", agent, 1), (ROOM_SPELLINGS[target],)))
            room_of[agent] = target
            away.discard(agent)
        elif room is None:
            continue
        elif kind == 1 and CONTAINER_ROOM[where] == room:  # a move within the room, its witnesses named
            target = next(
                c for c in ("box", "pantry", "green_basket") if CONTAINER_ROOM[c] == room and c != where
            )
            clauses = ("", *SEEN, *UNSEEN)
            others = [p for p in room_of if p != agent]
            witness = others[which % len(others)] if others else None
            clause = clauses[which % len(clauses)] if witness else ""
            story.append(
                (
                    f"{agent} moved {{}} to {{}}{clause.format(w=witness)}.",
                    (THING_SPELLINGS["t-shirt"], THING_SPELLINGS[target]),
                )
            )
            where = target
        elif kind == 2:
            story.append((f"{agent} {{}}.", (BACK if agent in away else AWAY,)))
            away ^= {agent}
        elif kind == 3:
            noticing = [*[p for p in room_of if p != agent][:1], agent]
            both = "Both " if len(noticing) > 1 else ""
            story.append(
                (
                    f"{both}{' and '.join(noticing)} noticed that {{}} is in {{}}{{}}.",
                    (THING_SPELLINGS["t-shirt"], THING_SPELLINGS[where], ("", " now")),
                )
            )
        elif kind == 4:
            story.append((f"{agent} exited {{}}.", (ROOM_SPELLINGS[room],)))
            del room_of[agent]
            away.discard(agent)
    first, other = tell(_spelled(story, 0)), tell(_spelled(story, choice))
    assert [name_key(n) for n in answer(other, "Where is the t-shirt really?")] == [name_key(where)]
    known = list(first.story.world.agents)
    for a in known:
        for b in known:
            for c in CONTAINER_ROOM:
                beliefs = []
                for told in (first, other):
                    world = told.story.world
                    inner = Atom("In", (world.things.get("t-shirt"), world.things.get(c) or c))
                    i, j = world.agents.get(a), world.agents.get(b)
                    beliefs.append(
                        [
                            told.story.holds(Believes(i, inner)),
                            told.story.holds(Believes(i, Believes(j, inner))),
                        ]
                    )
                assert beliefs[0] == beliefs[1], (story, a, b, c)
