"""`tom listen`: whisper-style text, Vosk JSON and JSON Lines on standard input, run in the test
process (`tests.support.cli`) but for two runs of the real command end to end."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.support.cli import Ran, tom
from tests.support.speech import recording_espeak, said_lines
from tests.support.storytelling import SCENARIOS, TWO_STORIES

WHISPER = """\
 Um, Sally and Anne are in the room.
 Sally puts the red cube in to box one.
 Sally leaves the room.
 Anne moves the red cube to box two.
 Robot, where does Sally think the red cube is?
 where is the blue ball
 where is the red cube
"""


def listen(*args: str, stdin: str, env: dict[str, str | None] | None = None) -> Ran:
    return tom("listen", *args, stdin=stdin.encode(), env=env)


def listen_process(stdin: bytes) -> subprocess.CompletedProcess:
    """The real command, its own process reading the bytes from a pipe."""
    return subprocess.run(
        [sys.executable, "-m", "tomcli", "listen"], input=stdin, capture_output=True, timeout=60
    )


def test_whisper_text_is_answered_and_noise_gets_an_apology():
    result = listen_process(WHISPER.encode())
    assert result.returncode == 0
    out = result.stdout.decode().splitlines()
    assert out == [
        "Where does Sally think the red cube is?",
        "  Sally believes the red cube is in box 1.",
        "where is the blue ball",
        "  Sorry, I did not understand that.",
        "where is the red cube",
        "  The red cube is in box 2.",
    ]
    assert "<stdin>:6:14: error: no object or container called 'blue ball'" in result.stderr.decode()


def test_vosk_json_with_a_story_loaded_first(tmp_path):
    story = tmp_path / "start.tom"
    story.write_text(
        "A and B are in the room.\nA puts the red cube in box 1.\nA leaves.\n"
        "Where is the red cube? => box 1\n"
    )
    vosk = (
        '{\n  "partial" : "b moves"\n}\n{\n  "text" : "b moves the red cube to box two"\n}\n'
        '{\n  "text" : "where does a believe the red cube is"\n}\n'
    )
    result = listen("--input", "vosk", "--story", str(story), "--say", "jsonl", stdin=vosk)
    assert result.returncode == 0, result.stderr
    (record,) = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert record["answer"] == ["box 1"] and record["formula"] == "B_A In(red cube, x)"
    assert record["line"] == 7


def test_a_bad_story_file_stops_before_listening(tmp_path):
    story = tmp_path / "bad.tom"
    story.write_text("A enters.\nA puts the cube in box 1.\nA puts the cube in box 2.\n")
    result = listen("--story", str(story), stdin="where is the cube\n")
    assert result.returncode == 1 and result.stdout == b""
    assert f"{story}:3:" in result.stderr.decode()


def test_jsonl_with_a_speaker_and_apologies_in_the_record():
    lines = [
        {"text": "sally and anne are in the room"},
        {"text": "sally puts the red cube in box one"},
        {"partial": "sally"},
        {"text": "sally leaves the room"},
        {"text": "anne moves the red cube to box two"},
        {"text": "sally enters the room"},
        {"text": "i have come to pick up the red cube"},
        {"text": "anne flies away"},
    ]
    stdin = "".join(json.dumps(line) + "\n" for line in lines)
    result = listen("--input", "jsonl", "--speaker", "Sally", "--say", "jsonl", stdin=stdin)
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert [r["say"] for r in records] == ["The red cube is in box 2.", "Sorry, I did not understand that."]
    assert records[0]["kind"] == "announcement"
    assert records[1]["kind"] == "not understood" and records[1]["question"] == "anne flies away"


def test_undecodable_bytes_are_not_understood_and_the_stream_goes_on():
    result = listen_process(b"a enters\n\xff\xfe where\nwhere is a\n")
    assert result.returncode == 0
    assert result.stdout.decode().count("Sorry, I did not understand that.") == 2
    assert "Traceback" not in result.stderr.decode()


def test_several_sentences_on_a_line_keep_their_agents():
    result = listen(
        stdin="Sally and Anne are in the room. Anne leaves.\nSally puts the cube in box 1. Anne enters.\n"
        "Where does Anne believe the cube is?\n"
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.decode().splitlines() == [
        "Where does Anne believe the cube is?",
        "  Anne believes the cube is not in any box.",
    ]


def test_unknown_input_format_is_a_usage_error():
    result = listen("--input", "mp3", stdin="")
    assert result.returncode == 2 and b"unknown input format 'mp3'" in result.stderr


def test_a_sentence_understood_but_impossible_gets_the_reason():
    result = listen("--say", "jsonl", stdin="sally enters\nanne leaves\nanne flies away\n")
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert [(r["line"], r["kind"], r["say"]) for r in records] == [
        (2, "refused", "Sorry, Anne is not in the room, so cannot leave it."),
        (3, "not understood", "Sorry, I did not understand that."),
    ]


def test_a_stray_brace_in_vosk_loses_nothing_after_it():
    vosk = '{\n{\n  "text" : "a enters"\n}\n{\n  "text" : "does a see a"\n}\n'
    result = listen("--input", "vosk", stdin=vosk)
    assert result.returncode == 0 and result.stdout.decode() == "Does A see A\n  Yes.\n"
    assert "line 1: not Vosk JSON" in result.stderr.decode()


def test_hostile_lines_never_stop_the_listener():
    deep = "[" * 1000 + "]" * 1000 + "\n"
    for form in ("text", "jsonl", "vosk"):
        text = "a enters\n" if form == "text" else '{"text": "a enters"}\n'
        ask = "does a see a\n" if form == "text" else '{"text": "does a see a"}\n'
        huge = "x" * 70_000 + "\n"
        result = listen("--input", form, stdin=deep + huge + text + ask)
        assert b"Traceback" not in result.stderr, form
        assert result.returncode == 0 and result.stdout.decode().endswith("Does A see A\n  Yes.\n"), form
        assert "line 2: longer than 65536 bytes; skipped" in result.stderr.decode(), form


def test_why_is_spoken_short_and_printed_whole(tmp_path):
    command, said = recording_espeak(tmp_path)
    heard = WHISPER.split(" Robot,")[0] + (
        " where does sally think the red cube is\n why\n"
        " why does sally believe the red cube is in box two\n"
        " sally enters the room\n sally reaches for box one\n why\n"
    )
    result = listen("--say", "console,espeak", stdin=heard, env={"TOM_ESPEAK": command})
    assert result.returncode == 0, result.stderr.decode()
    missed = "did not see Anne move the red cube to box 2"
    assert said_lines(said) == [
        "Sally believes the red cube is in box 1.",
        f"Sally {missed}: Sally had left the room.",
        f"No. Sally believes the red cube is in box 1. Sally {missed}: Sally had left the room.",
        "If you are looking for the red cube, it is now in box 2.",
        f"You {missed}: you had left the room.",
    ]
    out = result.stdout.decode()
    assert f"  Sally put the red cube in box 1 (line 2). Sally {missed} (line 4)" in out
    assert f"  You put the red cube in box 1 (line 2). You {missed} (line 4): you had left" in out


@pytest.mark.parametrize("scenario", sorted(SCENARIOS.glob("*.tom")), ids=lambda path: path.stem)
def test_every_scenario_heard_as_text_gets_the_answers_tom_run_gives(scenario):
    """A story file read aloud line by line is a story as written: nothing to repair."""
    ran = tom("run", str(scenario))
    heard = tom("listen", stdin=scenario.read_bytes())
    assert ran.stdout and heard.stdout.decode() == ran.stdout.decode()


def test_a_story_file_of_several_stories_goes_on_with_the_last(tmp_path):
    story = tmp_path / "two.tom"
    story.write_text(TWO_STORIES)
    heard = tom("listen", "--story", str(story), stdin=b"where is the cube\n")
    assert heard.returncode == 0 and heard.stdout.decode() == "where is the cube\n  The cube is in the box.\n"


HEARD = """\
Anne and Sally are in the room.
Anne puts the marble in the basket.
Anne leaves the room.
Anne will be back.
Sally moves the marble to the box.
Anne enters the room.
Where does Anne believe the marble is?
Anne: I have come to pick up the marble.
"""


def test_a_standing_goal_has_the_robot_speak_when_it_helps_and_the_announcements_stay():
    plain = listen(stdin=HEARD)
    result = listen("--goal", "Everyone knows where the marble is.", stdin=HEARD)
    assert result.returncode == 0, result.stderr
    out = result.stdout.decode()
    # It waits for Anne, who is expected back, rather than call her; then tells her, once.
    assert out.startswith("Anne enters the room.\n  Anne, the marble is in the box.\n")
    assert out.count("Anne, the marble is in the box.") == 1
    assert (
        out.removeprefix("Anne enters the room.\n  Anne, the marble is in the box.\n")
        == plain.stdout.decode()
    )


def test_a_standing_goal_is_read_before_listening_and_its_records_are_plans():
    bad = listen("--goal", "Anne knows where", stdin=HEARD)
    assert bad.returncode == 1 and bad.stdout == b"" and b"--goal:1:" in bad.stderr
    result = listen(
        "--goal", "Everyone who wants something finds it.", "--json", stdin=HEARD + "Anne wants the ball.\n"
    )
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert [r.get("kind") for r in records] == [None, "announcement"]  # the announcement met the goal
    assert "the goal cannot be planned for yet" not in result.stderr.decode()
