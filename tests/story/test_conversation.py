"""What a story remembers for watching, telling and trust: stays in rooms, watches, the policy."""

from __future__ import annotations

from tests.support.storytelling import tell
from tomcli.language.ast import TrustPolicy
from tomcli.story.conversation import Conversation

LEAVING = """
Agents trust those who left after them.
Ann and Bob are in the kitchen.
Ann puts the cube in box 1.
Ann leaves the kitchen.
Bob leaves the kitchen.
"""


def conversation(text: str) -> Conversation:
    return tell(text).story.conversation


def test_stays_are_when_each_agent_entered_and_left_each_room():
    stays = conversation(LEAVING).stays
    (ann,), (bob,) = stays["Ann", "kitchen"], stays["Bob", "kitchen"]
    assert ann[0] <= bob[0] and ann[1] < bob[1]
    assert conversation(LEAVING).last_left("Ann") == "kitchen"
    assert (
        conversation("Ann and Bob are in the kitchen.\nAnn puts the cube in box 1.").last_left("Ann") is None
    )


def test_hitom_trust_believes_a_speaker_who_left_later():
    talk = conversation(LEAVING)
    assert talk.policy is TrustPolicy.hitom
    assert talk.trusts("Ann", "Bob", "kitchen") and not talk.trusts("Bob", "Ann", "kitchen")
    assert talk.trusts("Cat", "Ann", "kitchen")  # never there: believes anyone
    assert talk.knows_trust("Ann", "Ann", "Bob", "kitchen")  # the listener itself


def test_the_policy_decides_for_everyone_or_no_one():
    talk = Conversation()
    assert talk.trusts("Ann", "Bob", "kitchen")
    talk.set_policy(TrustPolicy.nobody)
    assert not talk.trusts("Ann", "Bob", "kitchen") and talk.knows_trust("Cat", "Ann", "Bob", "kitchen")


def test_every_change_counts_a_revision():
    talk = Conversation()
    talk.start_watch("Ann", "Bob", secret=True)
    assert talk.watches == {"Ann": {"Bob": True}} and talk.revision == 1
    assert talk.stop_watch("Ann", "Bob") is True and talk.revision == 2
    talk.set_policy(TrustPolicy.everyone)
    assert talk.revision == 3
