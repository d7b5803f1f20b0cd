"""Sentences as other people write them: each paraphrase reads as the plain form it means.

Benchmark families are written by other generators and other hands (paraphrased ToMi, Sally–Anne
retellings, Hi-ToM variants); the grammar takes their common wordings of the same events and
questions, and keeps its names: a word is a keyword only where the grammar can take it.
"""

from __future__ import annotations

import pytest

from tests.support.storytelling import answer, one, tell
from tomcli.errors import TomError
from tomcli.language.parser import parse_line

SAME = [
    # entering
    ("Ella walked into the garage.", "Ella entered the garage."),
    ("Ella went into the garage.", "Ella entered the garage."),
    ("Ella goes into the garage.", "Ella entered the garage."),
    ("Ella stepped into the garage.", "Ella entered the garage."),
    ("Ella ran into the garage.", "Ella entered the garage."),
    ("Ella returned to the garage.", "Ella entered the garage."),
    ("Ella came back into the garage.", "Ella entered the garage."),
    ("Ella arrived in the garage.", "Ella entered the garage."),
    ("Ella arrives at the garage.", "Ella entered the garage."),
    ("Ella and Avery walked into the garage.", "Ella and Avery entered the garage."),
    ("Ella walked in.", "Ella entered."),
    ("Ella came in.", "Ella entered."),
    ("Ella comes back in.", "Ella entered again."),
    ("Ella re-entered the garage.", "Ella entered the garage."),
    ("Ella walked into the garage as well.", "Ella entered the garage."),
    ("Ella and Avery come back.", "Ella and Avery enter again."),
    ("Ella and Avery walk into the garage.", "Ella and Avery entered the garage."),
    ("Ella and Avery return to the garage.", "Ella and Avery entered the garage."),
    ("Ella and Avery entered the garage together.", "Ella and Avery entered the garage."),
    ("Ella reenters the garage.", "Ella entered the garage."),
    ("Ella made her way into the garage.", "Ella entered the garage."),
    ("Ella and Avery make their way back to the garage.", "Ella and Avery entered the garage."),
    # leaving
    ("Ella departed from the garage.", "Ella exited the garage."),
    ("Ella departed.", "Ella exited."),
    ("Ella walked out of the garage.", "Ella exited the garage."),
    ("Ella stepped out of the garage.", "Ella exited the garage."),
    ("Ella got out of the garage.", "Ella exited the garage."),
    ("Ella went out.", "Ella exited."),
    ("Ella went away.", "Ella exited."),
    ("Ella walked away from the garage.", "Ella exited the garage."),
    ("Ella made her way out of the garage.", "Ella exited the garage."),
    ("Sally comes back.", "Sally enters again."),
    ("Sally came back.", "Sally enters again."),
    ("Sally returns.", "Sally enters again."),
    ("Sally enters the room again.", "Sally enters the room."),
    ("Sally goes for a walk.", "Sally leaves."),
    ("Sally goes outside.", "Sally leaves."),
    ("Sally went outside for a walk.", "Sally leaves."),
    ("Sally goes out for a walk.", "Sally leaves."),
    ("Sally left the room for a walk.", "Sally leaves the room."),
    ("Then Sally leaves the room.", "Sally leaves the room."),
    ("After that, Anne moves the marble to the box.", "Anne moves the marble to the box."),
    ("Later, Sally comes back.", "Sally enters again."),
    ("Sally leaves. Then Anne enters.", "Sally leaves. Anne enters."),
    # attitudes and memory
    ("Where does Ella expect the pear to be?", "Where does Ella think the pear is?"),
    ("Where will Ella expect to find the pear?", "Where will Ella look for the pear?"),
    ("Where did the pear start?", "Where was the pear at the beginning?"),
    ("Where did the pear start out?", "Where was the pear at the beginning?"),
    ("Where is the pear at the end?", "Where is the pear?"),
    ("Which box will Sally open first?", "Which box will Sally look in?"),
    ("Which container does Anne think Sally will open?", "Which box does Anne think Sally will look in?"),
    ("Sally comes back, and she wants to play with her marble.", "Sally comes back and wants the marble."),
    ("Sally and Anne come back and they want the ball.", "Sally and Anne come back and want the ball."),
    ("Ella spent 2 minutes in the garage.", "Ella stayed in the garage for 2 minutes."),
    ("Ella is fond of the pear.", "Ella likes the pear."),
    ("Where is the pear located now?", "Where is the pear?"),
    ("Where did Ella carry the pear?", "Where did Ella put the pear?"),
    # objects
    ("Sally puts her marble in her basket.", "Sally puts the marble in the basket."),
    ("Anne puts the marble into her own box.", "Anne puts the marble into the box."),
    ("Anne watches Sally put the marble in the box.", "Anne saw Sally put the marble in the box."),
    ("Anne watched Sally move the marble to the box.", "Anne saw Sally move the marble to the box."),
    ("Sally wants to play with her marble.", "Sally wants the marble."),
    ("Sally needs to find the marble.", "Sally wants the marble."),
    ("Sally has a basket.", "Anne has a box."),  # a possession changes no belief
    ("Sally has a basket and Anne has a box.", "Anne has a box."),
    (
        "Sally puts her marble in her basket and then leaves the room.",
        "Sally puts the marble in the basket and leaves the room.",
    ),
    (
        "Sally puts her marble in her basket, then goes for a walk.",
        "Sally puts the marble in the basket and leaves.",
    ),
    (
        "Anne took the marble out of the basket and then put it in the box.",
        "Anne moves the marble from the basket to the box.",
    ),
    (
        "Anne takes the marble out of the basket and puts it into the box.",
        "Anne moves the marble from the basket to the box.",
    ),
    (
        "Anne took the marble from the basket and put it in the box.",
        "Anne moves the marble from the basket to the box.",
    ),
    ("Anne picked up the marble and put it in the box.", "Anne moves the marble to the box."),
    ("Avery relocated the spinach to the green_crate.", "Avery moved the spinach to the green_crate."),
    ("Avery transferred the spinach to the green_crate.", "Avery moved the spinach to the green_crate."),
    ("Avery carried the spinach into the green_crate.", "Avery moved the spinach to the green_crate."),
    ("Avery took the spinach to the green_crate.", "Avery moved the spinach to the green_crate."),
    ("Avery placed the spinach inside the green_crate.", "Avery put the spinach in the green_crate."),
    ("Avery hid the spinach in the green_crate.", "Avery hides the spinach in the green_crate."),
    ("Avery dropped the spinach into the green_crate.", "Avery drop the spinach in the green_crate."),
    ("Avery stored the spinach in the green_crate.", "Avery put the spinach in the green_crate."),
    ("Avery dropped the spinach into the green_crate.", "Avery put the spinach in the green_crate."),
    ("Avery grabbed the spinach.", "Avery picked up the spinach."),
    ("Avery took the spinach.", "Avery picked up the spinach."),
    ("The spinach is located in the green_crate.", "The spinach is in the green_crate."),
    ("The spinach was placed in the green_crate.", "The spinach is in the green_crate."),
    ("The spinach is kept inside the green_crate.", "The spinach is in the green_crate."),
    ("The spinach is now in the green_crate.", "The spinach is in the green_crate."),
    ("Ella is now in the garage.", "Ella is in the garage."),
    (
        "Isabella stayed in the living_room for 1 minute.",
        "Isabella made no movements and stayed in the living_room for 1 minute.",
    ),
    (
        "Isabella stayed in the living_room.",
        "Isabella made no movements and stayed in the living_room for 1 minute.",
    ),
    (
        "Isabella waited in the living_room.",
        "Isabella made no movements and stayed in the living_room for 1 minute.",
    ),
    (
        "Isabella remained in the living_room for 2 minutes.",
        "Isabella made no movements and stayed in the living_room for 1 minute.",
    ),
    ("Aiden adores the tangerine.", "Aiden loves the tangerine."),  # a liking changes no belief
    ("Aiden enjoys the tangerine.", "Aiden loves the tangerine."),
    ("Aiden despised the tangerine.", "Aiden hates the tangerine."),  # a disliking, read as such
    # telling
    (
        "Anne phoned Sally, and told her that the marble is in the box.",
        "Anne wrote to Sally that the marble is in the box.",
    ),
    (
        "Anne calls Sally and tells Sally that the marble is in the box.",
        "Anne writes to Sally that the marble is in the box.",
    ),
    (
        "Anne texted Sally that the marble is in the box.",
        "Anne wrote to Sally that the marble is in the box.",
    ),
    ("Anne informed Sally that the marble is in the box.", "Anne told Sally that the marble is in the box."),
    (
        "Anne whispered to Sally that the marble is in the box.",
        "Anne told Sally that the marble is in the box.",
    ),
    ("Anne lied to Sally that the marble is in the box.", "Anne told Sally that the marble is in the box."),
    ("Anne told everyone that the marble is in the box.", "Anne announced that the marble is in the box."),
    (
        "Anne publicly told everybody that the marble is in the box.",
        "Anne announced that the marble is in the box.",
    ),
    ("Anne said to Sally that the marble is in the box.", "Anne told Sally that the marble is in the box."),
    ("Anne said that the marble is in the box.", "Anne announced that the marble is in the box."),
    # facts
    ("There is a marble in the box.", "The marble is in the box."),
    ("There is an apple inside the box.", "The apple is in the box."),
    ("The box contains the marble.", "The marble is in the box."),
    ("The red box holds the blue ball.", "The blue ball is in the red box."),
    # while someone is away, at the end
    (
        "Anne moves the marble to the box while Sally is away.",
        "While Sally is away, Anne moves the marble to the box.",
    ),
    (
        "Then Anne moved the marble to the box while Sally was out.",
        "While Sally was out, Anne moved the marble to the box.",
    ),
    # questions
    ("Where was the spinach originally?", "Where was the spinach at the beginning?"),
    ("Where was the spinach initially?", "Where was the spinach at the beginning?"),
    ("Where was the spinach at first?", "Where was the spinach at the beginning?"),
    ("Where was the spinach first?", "Where was the spinach at the beginning?"),
    ("Where was the spinach in the beginning?", "Where was the spinach at the beginning?"),
    ("Where was the spinach to begin with?", "Where was the spinach at the beginning?"),
    ("Where is the spinach actually?", "Where is the spinach really?"),
    ("Where is the spinach currently?", "Where is the spinach really?"),
    ("Where is the spinach located?", "Where is the spinach really?"),
    ("Which container is the spinach in?", "Where is the spinach really?"),
    ("What container is the spinach inside?", "Where is the spinach really?"),
    ("In which container is the spinach?", "Where is the spinach really?"),
    ("Which container does Ella think the spinach is in?", "Where does Ella think the spinach is?"),
    ("In which container does Ella think the spinach is?", "Where does Ella think the spinach is?"),
    ("In which container will Ella look for the spinach?", "Where will Ella look for the spinach?"),
    ("Which container will Ella search first for the spinach?", "Where will Ella look for the spinach?"),
    ("Which container will Ella look in for the spinach?", "Where will Ella look for the spinach?"),
    ("Which container will Ella look in?", "Where will Ella look?"),
    (
        "Which container does Avery think Ella will search for the spinach in?",
        "Where does Avery think Ella will look for the spinach?",
    ),
    ("Where is the spinach according to Ella?", "Where does Ella think the spinach is?"),
    ("Who moved the spinach?", "Who put the spinach?"),
    ("Who moved the spinach to the crate?", "Who put the spinach in the crate?"),
    ("Which box is the spinach in?", "Where is the spinach?"),
    ("Where is the spinach, really?", "Where is the spinach?"),
    ("Does Ella know where the spinach really is?", "Does Ella know where the spinach is?"),
    ("Is Ella aware that the spinach is in the crate?", "Does Ella know that the spinach is in the crate?"),
    ("Where did Ella leave the spinach?", "Where did Ella put the spinach?"),
    ("Is the spinach in the crate according to Ella?", "Does Ella believe the spinach is in the crate?"),
    ("According to Ella, is the spinach in the crate?", "Does Ella believe the spinach is in the crate?"),
    (
        "In what container does Avery think Ella searches for the spinach?",
        "Where does Avery think Ella searches for the spinach?",
    ),
    ("Where does Ella think the spinach is located?", "Where does Ella think the spinach is?"),
    ("Where will Ella look for the spinach first?", "Where will Ella look for the spinach?"),
    ("Where will Ella first look for the spinach?", "Where will Ella look for the spinach?"),
    ("Where will Ella look first for the spinach?", "Where will Ella look for the spinach?"),
    ("Where is Ella going to look for the spinach?", "Where will Ella look for the spinach?"),
    ("Where will Ella look for the spinach when she comes back?", "Where will Ella look for the spinach?"),
    ("Where will Ella look for the spinach first once she returns?", "Where will Ella look for the spinach?"),
    (
        "Where does Avery think Ella will look for the spinach when she returns?",
        "Where does Avery think Ella will look for the spinach?",
    ),
    ("Where will Ella go to look for the spinach?", "Where will Ella look for the spinach?"),
    ("Where would Ella think the spinach is?", "Where does Ella think the spinach is?"),
    ("Where does Ella think the spinach is now?", "Where does Ella think the spinach is?"),
    (
        "Where does Ella think Avery will look for the spinach first?",
        "Where does Ella think Avery will look for the spinach?",
    ),
    (
        "Does Ella actually believe that the spinach is in the crate?",
        "Does Ella really believe that the spinach is in the crate?",
    ),
    ("Where does Ella assume the spinach is?", "Where does Ella think the spinach is?"),
    ("Where does Ella suppose the spinach is?", "Where does Ella think the spinach is?"),
    ("Where does Ella reckon the spinach is?", "Where does Ella think the spinach is?"),
    (
        "Where does Ella imagine that Avery thinks the spinach is?",
        "Where does Ella think Avery thinks the spinach is?",
    ),
    (
        "Does Ella assume that the spinach is in the crate?",
        "Does Ella believe that the spinach is in the crate?",
    ),
    ("Where might Ella look for the spinach?", "Where will Ella look for the spinach?"),
    ("Where may Ella look for the spinach?", "Where will Ella look for the spinach?"),
    ("Where will Ella try to find the spinach?", "Where will Ella look for the spinach?"),
    ("Where will Ella go to find the spinach?", "Where will Ella look for the spinach?"),
    ("Where would Ella try to look for the spinach?", "Where will Ella look for the spinach?"),
]


@pytest.mark.parametrize(("paraphrase", "plain"), SAME)
def test_a_paraphrase_reads_as_the_plain_form(paraphrase, plain):
    assert parse_line(paraphrase) == parse_line(plain)


def test_a_coming_and_another_s_wanting_is_the_other_s_desire():
    (together,) = parse_line("Sally comes back and Anne wants the marble.")
    assert [type(s).__name__ for s in together.statements] == ["Enter", "Desire"]
    assert together.statements[1].agent.text == "Anne"


def test_only_a_taking_out_may_be_followed_by_and_puts_it_in():
    with pytest.raises(TomError) as refused:
        parse_line("Anne moved the marble to the box and put it in the basket.")
    assert refused.value.column == 38 and "taking something out" in refused.value.message
    assert refused.value.hint


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("Where is the first_aid_kit?", "first_aid_kit"),  # a keyword only where the grammar takes it
        ("Where is the container?", "container"),
        ("Where is the kept box?", "kept box"),
        ("Where is the which box?", "which box"),
        ("Where is the later_box?", "later_box"),  # (`later box` is refused: a name holds no adverb)
        ("Where is the walk?", "walk"),
        ("Where is the assumed box?", "assumed box"),
        ("Where is the may pole?", "may pole"),
        ("Where is the find?", "find"),
        ("Where is the contains box?", "contains box"),
        ("Where is the said box?", "said box"),
    ],
)
def test_new_keywords_still_stand_in_names(text, name):
    assert one(text).question.obj.text == name


def test_a_paraphrased_sally_anne_story_gets_the_plain_stories_answers():
    paraphrased = tell(
        """
        Sally and Anne walked into the room.
        The marble is located in the basket.
        Sally stepped out of the room.
        Anne relocated the marble to the box.
        Sally came back into the room.
        """
    )
    plain = tell(
        """
        Sally and Anne entered the room.
        The marble is in the basket.
        Sally exited the room.
        Anne moved the marble to the box.
        Sally entered the room.
        """
    )
    for asked, plainly in [
        ("Where will Sally look for the marble first?", "Where will Sally look for the marble?"),
        ("Which container is the marble in?", "Where is the marble?"),
        ("Where was the marble originally?", "Where was the marble at the beginning?"),
        (
            "Where does Anne think Sally thinks the marble is located?",
            "Where does Anne think Sally thinks the marble is?",
        ),
    ]:
        assert answer(paraphrased, asked) == answer(plain, plainly)
    assert answer(paraphrased, "Where will Sally look for the marble first?") == ("basket",)
    assert answer(paraphrased, "Which container is the marble in?") == ("box",)


def test_the_sally_anne_test_as_baron_cohen_and_colleagues_told_it():
    """Baron-Cohen, Leslie & Frith (1985), as the children heard it."""
    session = tell(
        """
        Sally and Anne are in the room.
        Sally has a basket. Anne has a box.
        Sally puts her marble in her basket.
        Sally goes out for a walk.
        Anne takes the marble out of the basket and puts it into the box.
        Then Sally comes back.
        """
    )
    assert answer(session, "Where will Sally look for her marble?") == ("basket",)
    assert answer(session, "Where is the marble really?") == ("box",)
    assert answer(session, "Where was the marble in the beginning?") == ("basket",)


def test_an_action_and_a_going_in_one_sentence_tell_both_in_order():
    (together,) = parse_line("Sally puts her marble in her basket and goes out for a walk.")
    put, leave = together.statements
    assert (put, leave) == (one("Sally puts the marble in the basket."), one("Sally leaves."))
    assert one("Anne moved the marble to the box and left the room.").statements[1] == one(
        "Anne left the room."
    )


def test_an_action_and_a_going_explain_themselves_by_their_parts():
    session = tell(
        """
        Sally and Anne are in the room.
        Sally puts her marble in her basket and goes out for a walk.
        Anne takes the marble out of the basket and puts it into the box.
        Sally comes back.
        """
    )
    assert answer(session, "Where will Sally look for her marble?") == ("basket",)
    (why,) = session.feed("Why?")
    assert why.answer.say == (
        "Sally put the marble in the basket (line 2). Sally did not see Anne move the marble"
        " to the box (line 3): Sally had left the room (line 2)."
    )


def test_a_telling_may_have_several_listeners():
    told = one("Bob privately told Owen, Ella and Avery that the lettuce is in the drawer.")
    assert [name.text for name in told.listeners] == ["Owen", "Ella", "Avery"]
    assert one("Bob announced that the lettuce is in the drawer.").listeners == ()
    session = tell(
        """
        Ella, Owen, Avery and Bob are in the room.
        Avery puts the lettuce in the drawer.
        Avery leaves.
        Owen moves the lettuce to the tub.
        Owen leaves.
        Bob wrote to Owen and Avery that the lettuce is in the basket.
        """
    )
    assert answer(session, "Where does Avery think the lettuce is?") == ("basket",)
    assert answer(session, "Where does Owen think Avery thinks the lettuce is?") == ("basket",)
    assert answer(session, "Where does Ella think the lettuce is?") == ("tub",)  # she saw it said, not heard
    with pytest.raises(TomError, match="Bob cannot tell themself"):
        session.feed("Bob told Ella and Bob that the lettuce is in the tub.")
    with pytest.raises(TomError, match="Ella is named twice"):
        session.feed("Bob told Ella and Ella that the lettuce is in the tub.")


def test_while_someone_is_away_is_checked_after_the_sentence_it_opens():
    (together,) = parse_line("While Sally is away, Anne moves the marble to the box.")
    move, away = together.statements
    assert move == one("Anne moves the marble to the box.")
    assert (away.agent.text, away.actor.text) == ("Sally", "Anne")
    session = tell(
        """
        Sally and Anne are in the room.
        Sally puts the marble in the basket.
        Sally goes out for a walk.
        While Sally is out, Anne takes the marble out of the basket and puts it into the box.
        """
    )
    assert answer(session, "Where does Sally think the marble is?") == ("basket",)
    session.feed("Sally comes back.")
    with pytest.raises(TomError) as refused:
        session.feed("While Sally is away, Anne moves the marble to the basket.")
    assert (
        refused.value.column == 7 and "Sally is in the room with Anne, so not away" in refused.value.message
    )
    assert answer(session, "Where is the marble?") == ("box",)  # the refused line changed nothing


@pytest.mark.parametrize(
    ("text", "column"),
    [
        ("It leaves.", 1),  # (`It is in the box.` is about the object the sentence before names)
        ("Where does She think the marble is?", 12),  # in a question, no sentence before says whom
        ("Anne told Sally and Her that the marble is in the box.", 21),
    ],
)
def test_a_pronoun_is_no_new_agent(text, column):
    with pytest.raises(TomError) as refused:
        parse_line(text)
    assert refused.value.column == column
    assert "is a pronoun" in refused.value.message and "agent's name" in refused.value.hint
