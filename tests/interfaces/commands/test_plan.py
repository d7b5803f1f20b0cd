"""`tom plan` end to end: the plan as story sentences that `tom run` replays, JSON, errors."""

from __future__ import annotations

import json

import pytest

from tests.planning.test_maepl import keys, line
from tests.planning.test_policies import buttons
from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS, SHARED
from tomcli.planning.maepl import ANNOUNCED

SALLY_ANNE = str(SCENARIOS / "sally_anne.tom")
GOAL = "A knows where the red cube is."


def test_the_plan_is_printed_as_sentences_then_its_cost_and_reasons_as_comments():
    result = tom("plan", SALLY_ANNE, "--goal", GOAL)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.decode().splitlines()
    # A is out of the room when the story ends: she is asked back, then told.
    assert lines[:3] == [
        "Robot enters the room.",
        "A enters the room.",
        "Robot tells A that the red cube is in box 2.",
    ]
    assert lines[3].startswith("# cost: 2 people disturbed, 2 utterances, 13 words, 3 steps")
    assert lines[4].startswith("# why: Robot enters the room")
    assert "A's belief that the red cube is in box 1" in lines[6]


def test_the_printed_plan_appended_to_the_story_is_checked_by_tom_check(tmp_path):
    printed = tom("plan", SALLY_ANNE, "--goal", GOAL).stdout.decode()
    story = tmp_path / "planned.tom"
    story.write_text(
        (SCENARIOS / "sally_anne.tom").read_text() + printed + "Does A know where the red cube is? => yes\n"
    )
    checked = tom("check", str(story))
    assert checked.returncode == 0, checked.stdout.decode()


def test_json_is_one_record_of_the_issue_s_shape():
    result = tom("plan", SALLY_ANNE, "--goal", GOAL, "--json", "--cost", "words")
    record = json.loads(result.stdout)
    assert {"file", "solved", "length", "cost", "plan", "seconds"} <= set(record)
    assert record["solved"] is True and record["length"] == len(record["plan"]) == 3
    assert record["plan"][-1]["say"] == "Robot announces that the red cube is in box 2."
    assert record["cost"]["words"] == 3 + 9 and record["replayed"] is True


def test_no_plan_exits_1_with_the_nearest_goal():
    result = tom(
        "plan",
        SALLY_ANNE,
        "--goal",
        "A knows where the red cube is and B does not know where the red cube is",
    )
    assert result.returncode == 1
    out = result.stdout.decode()
    assert out.startswith("# No plan of at most 3 steps makes 'B does not know where the red cube is' true")
    assert "#   Robot tells A that the red cube is in box 2." in out


def test_a_bad_goal_is_an_error_placed_in_the_goal_without_a_traceback():
    result = tom("plan", SALLY_ANNE, "--goal", "A knows where the ball is")
    assert result.returncode == 1 and result.stdout == b""
    err = result.stderr.decode()
    assert (
        err.startswith("--goal:") and "no object or container called 'ball'" in err and "Traceback" not in err
    )


def test_an_unknown_cost_or_a_name_that_is_no_agent_s_is_a_usage_error():
    result = tom("plan", SALLY_ANNE, "--goal", GOAL, "--cost", "minutes")
    assert result.returncode == 2 and "people, utterances, words, steps" in result.stderr.decode()
    result = tom("plan", SALLY_ANNE, "--goal", GOAL, "--as", "robot")
    assert result.returncode == 2 and "capitalised" in result.stderr.decode()


def test_acting_as_an_agent_of_the_story_plans_what_she_says():
    result = tom("plan", SALLY_ANNE, "--goal", GOAL, "--as", "B", "--max-steps", "2")
    assert result.stdout.decode().splitlines()[:2] == [
        "A enters the room.",
        "B announces that the red cube is in box 2.",
    ]


# ---------------------------------------------------------------------- mA* domains

COIN = SHARED / "data" / "planning" / "ma_star" / "CoinBox" / "Coin_in_the_Box__pl_3.txt"


@pytest.mark.skipif(not COIN.is_file(), reason="the mA* benchmarks are not in ../shared/data/planning")
def test_without_a_goal_a_domain_file_is_solved_one_json_record_a_file():
    result = tom("plan", "--json", str(COIN), str(COIN))
    assert result.returncode == 0, result.stderr
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert len(records) == 2
    for record in records:
        assert {"file", "solved", "length", "cost", "plan", "seconds"} <= set(record)
        assert record["solved"] and record["replayed"] and record["length"] == record["cost"] == 3


def test_a_domain_that_cannot_be_read_is_an_error_at_its_line(tmp_path):
    domain = tmp_path / "bad.txt"
    domain.write_text("fluent p;\nagent a;\nexecutable jump;\n")
    result = tom("plan", str(domain))
    assert result.returncode == 1
    assert f"{domain}:3: error: no action called 'jump'" in result.stderr.decode()


def test_a_maepl_file_is_solved_and_its_record_printed(tmp_path):
    domain = tmp_path / "line.maepl"
    domain.write_text(line(4))
    result = tom("plan", "--json", str(domain))
    assert result.returncode == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["file"] == str(domain) and record["solved"] and record["replayed"]
    assert (record["length"], record["cost"]) == (3, 300)
    assert record["plan"] == ["throw(c0,c1,s,a)", "throw(c1,c2,s,b)", "throw(c2,c3,s,a)"]
    assert "announcements" not in record  # said only where a file enables them


def test_a_maepl_file_that_needs_a_branching_policy_is_printed_as_a_tree(tmp_path):
    domain = tmp_path / "buttons.maepl"
    domain.write_text(buttons())
    result = tom("plan", str(domain))
    assert result.returncode == 0, result.stderr
    lines = result.stdout.decode().splitlines()
    assert "a policy that branches, at most 2 actions, worst-case cost 200" in lines[0]
    assert "replayed on every branch" in lines[0]
    assert lines[1] == "  [1] flip(a)" and {lines[3].strip(), lines[5].strip()} == {
        "press_heads(a)",
        "press_tails(a)",
    }
    record = json.loads(tom("plan", "--json", str(domain)).stdout)
    assert record["branches"] and record["plan"][0]["do"] == "flip(a)" and record["length"] == 2


def test_a_maepl_file_without_a_policy_exits_1_and_says_why(tmp_path):
    domain = tmp_path / "buttons.maepl"
    domain.write_text(buttons("b"))
    result = tom("plan", str(domain))
    assert result.returncode == 1 and "no policy works from every perspective" in result.stdout.decode()


def test_a_maepl_file_with_announcements_says_how_it_reads_them(tmp_path):
    domain = tmp_path / "keys.maepl"
    domain.write_text(keys())
    result = tom("plan", str(domain))
    assert result.returncode == 0, result.stderr
    first, solved, plan = result.stdout.decode().splitlines()
    assert first == f"{domain}: {ANNOUNCED}"
    assert "1 actions, cost 100" in solved and plan.strip() == "announce(a,key(x0))"
    record = json.loads(tom("plan", "--json", str(domain)).stdout)
    assert record["announcements"] == ANNOUNCED and record["plan"] == ["announce(a,key(x0))"]


def test_a_maepl_file_that_cannot_be_read_is_an_error_at_its_line_and_column(tmp_path):
    domain = tmp_path / "bad.maepl"
    domain.write_text("_domain D {\n  _types = [agent\n")
    result = tom("plan", str(domain))
    assert result.returncode == 1
    assert f"{domain}:2:13: error: unexpected end of file" in result.stderr.decode()
    assert "Traceback" not in result.stderr.decode()


def test_a_story_without_a_goal_is_a_usage_error():
    result = tom("plan", SALLY_ANNE)
    assert result.returncode == 2 and "--goal" in result.stderr.decode()


def test_with_agents_a_person_in_the_story_tells_what_they_saw(tmp_path):
    story = tmp_path / "sally.tom"
    story.write_text(
        "Anne and Sally are in the room.\nAnne puts the marble in the basket.\nAnne leaves the room.\n"
        "Sally moves the marble to the box.\nAnne enters the room.\n"
    )
    result = tom("plan", str(story), "--goal", "Anne knows where the marble is", "--agents")
    assert result.returncode == 0, result.stderr
    assert result.stdout.decode().splitlines()[0] == "Sally announces that the marble is in the box."
