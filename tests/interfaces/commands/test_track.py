"""`tom track`: recordings checked, answers to sinks, warnings counted, never a traceback; in the
test process but for the streams piped to the real command."""

from __future__ import annotations

import json
import os
import random
import resource
import select
import subprocess
import sys
import tempfile

from tests.support.cli import Ran
from tests.support.cli import tom as run_tom
from tests.support.storytelling import SCENARIOS

TRACK = [sys.executable, "-m", "tomcli", "track"]


def tom(*args: str, stdin: bytes | None = None) -> Ran:
    """`tom track ARGS`, in this process; `stdin` in a file, since the tracker polls its standard
    input's file descriptor for a live stream (a pipe: `piped`)."""
    if stdin is None:
        return run_tom("track", *args)
    with tempfile.TemporaryFile() as file:
        file.write(stdin)
        file.seek(0)
        return run_tom("track", *args, stdin=file)


def piped(*args: str, stdin: bytes) -> subprocess.CompletedProcess:
    """`tom track ARGS` as a process of its own, `stdin` written to it through a pipe."""
    return subprocess.run([*TRACK, *args], input=stdin, capture_output=True, timeout=120)


def test_the_event_recordings_pass_their_checks():
    result = tom(str(SCENARIOS / "sally_anne.events.jsonl"), "--check")
    out, err = result.stdout.decode(), result.stderr.decode()
    assert result.returncode == 0, out + err
    assert out.endswith("12 passed, 0 failed\n")
    assert "Where does Sally believe the red cube is?\n  Sally believes the red cube is in box 1.\n" in out
    assert "Sally reaches for box 1\n  If you are looking for the red cube, it is now in box 2.\n" in out
    assert err.count(": warning: ") == 8
    assert err.rstrip().endswith("sally_anne.events.jsonl: 23 events, 8 warnings")
    second = tom(str(SCENARIOS / "second_order.events.jsonl"), "--check", "--quiet")
    assert second.returncode == 0 and second.stdout.decode().endswith("10 passed, 0 failed\n")
    assert second.stderr.decode().count("\n") == 1 and b"5 warnings" in second.stderr


def test_frames_go_through_the_triggers_to_a_jsonl_sink():
    result = tom("--frames", str(SCENARIOS / "second_order.frames.jsonl"), "--say", "jsonl")
    assert result.returncode == 0, result.stderr
    logged = [json.loads(line) for line in result.stdout.decode().splitlines()]
    records = [r for r in logged if r.get("kind") != "silent"]
    assert all(r["passed"] for r in records) and len(records) == 7
    by_question = {r["question"]: r for r in records}
    assert by_question["Where does A believe that B believes the red cube is?"]["answer"] == ["box 1"]
    assert by_question["B_A B_B In(red cube, x)"]["formula"] == "B_A B_B In(red cube, x)"
    assert b"frames, 36 events, 2 warnings" in result.stderr


def test_announcements_not_made_are_logged_as_silent_with_the_reason():
    """As `tom run --json` does: a JSON Lines log shows each decision to stay quiet, the console not."""
    stream = str(SCENARIOS / "sally_anne.events.jsonl")
    logged = [json.loads(line) for line in tom(stream, "--say", "jsonl").stdout.decode().splitlines()]
    silent = [r for r in logged if r.get("kind") == "silent"]
    assert [(r["question"], r["reason"], r["say"], r["answer"]) for r in silent] == [
        ("Anne reaches for box 2", "Anne holds no false belief about what is in box 2.", "", [])
    ]
    assert silent[0]["line"] == 27 and silent[0]["formula"] == "¬In(x, box 2) ∧ B_Anne In(x, box 2)"
    assert b"Anne reaches for box 2" not in tom(stream).stdout


def test_standard_input_is_the_default_stream():
    events = (SCENARIOS / "sally_anne.events.jsonl").read_bytes()
    assert tom(stdin=events).stdout == tom("-", stdin=events).stdout != b""
    frames = (SCENARIOS / "sally_anne.frames.jsonl").read_bytes()
    assert b"6 passed, 0 failed" in tom("--frames", "-", "--check", stdin=frames).stdout


def test_a_failed_expectation_fails_the_check():
    stream = (
        b'{"t": 0, "event": "appear", "entity": "sally"}\n'
        b'{"t": 1, "event": "ask", "text": "Does Sally see Sally?", "expect": false}\n'
    )
    result = tom("--check", stdin=stream)
    assert result.returncode == 1
    assert (
        'FAIL <stdin>:2: ask("Does Sally see Sally?") at t=1.00\n  expected: no\n  got:      Yes.'
        in result.stdout.decode()
    )
    assert result.stdout.decode().endswith("0 passed, 1 failed\n")


def test_a_stream_of_garbage_never_stops_the_tracker():
    rng = random.Random(5)
    good = (SCENARIOS / "sally_anne.events.jsonl").read_bytes().splitlines()
    noise = [
        bytes(rng.randrange(256) for _ in range(rng.randrange(1, 40))).replace(b"\n", b"") for _ in range(40)
    ]
    deep = b'{"t": 3, "event": "ask", "text": "' + b"Does A believe " * 3000 + b'"}'
    noise += [
        b'{"t": 1e999, "event": "put"}',
        deep,
        b'{"t": 3, "event": "entities", "agents": [1]}',
        b"[]",
        b"null",
        b'{"event": {"x": 1}}',
    ]
    lines = good + noise
    rng.shuffle(lines)
    result = tom("--check", stdin=b"\n".join(lines))
    err = result.stderr.decode()
    assert b"Traceback" not in result.stderr + result.stdout
    assert "warnings" in err.splitlines()[-1] and err.count(": warning: ") > 40


def test_usage_and_file_errors():
    missing = tom("no/such.jsonl")
    assert missing.returncode == 1 and b"cannot open 'no/such.jsonl': no such file" in missing.stderr
    both = tom("a.jsonl", "--frames", "b.jsonl")
    assert both.returncode == 2 and b"give either an event stream or --frames" in both.stderr
    box = tom("--frames", "-", "--opening", "wide", stdin=b"")
    assert box.returncode == 2 and b"three sizes in metres" in box.stderr
    for result in (missing, both, box):
        assert b"Traceback" not in result.stderr


def test_the_geometry_options_reach_the_triggers():
    """With a bounding sphere too small for any hand, nobody picks anything up: no answers pass."""
    result = tom("--frames", str(SCENARIOS / "sally_anne.frames.jsonl"), "--radius", "0.001", "--check")
    assert result.returncode == 1
    assert b"skipped" not in result.stderr  # nothing went wrong: the cube was simply never touched


def test_a_live_stream_is_answered_while_it_is_still_open():
    with subprocess.Popen(
        [sys.executable, "-m", "tomcli", "track"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    ) as live:
        assert live.stdin is not None and live.stdout is not None
        live.stdin.write(
            b'{"t": 5, "event": "appear", "entity": "sally"}\n'
            b'{"t": 5.1, "event": "ask", "text": "Does Sally see Sally?"}\n'
        )
        live.stdin.flush()
        # Answered before the stream ends: with standard input still open (a hang guard, no timing).
        assert select.select([live.stdout], [], [], 60)[0], "no answer while the stream was open"
        assert live.stdout.readline() == b"Does Sally see Sally?\n"
        assert live.stdout.readline() == b"  Yes.\n"
        live.stdin.close()
        assert live.wait(timeout=30) == 0


def test_a_frames_file_read_without_frames_is_read_as_frames_with_a_notice():
    """A frames file given without --frames was detected, and then refused."""
    frames = SCENARIOS / "sally_anne.frames.jsonl"
    result = tom(str(frames), "--check")
    err = result.stderr.decode()
    assert result.returncode == 0 and b"6 passed, 0 failed" in result.stdout
    assert f"notice: {frames}:2: the stream holds frames of 3-D positions" in err
    assert f"as 'tom track {frames} --frames' does" in err and "783 frames, 23 events" in err
    assert result.stdout == tom("--frames", str(frames), "--check").stdout
    through_a_pipe = piped("--check", stdin=frames.read_bytes())
    assert through_a_pipe.returncode == 0 and "'tom track - --frames'" in through_a_pipe.stderr.decode()


def test_frames_is_a_flag_before_or_after_the_file():
    frames = str(SCENARIOS / "sally_anne.frames.jsonl")
    after, before = tom(frames, "--frames", "--check"), tom("--frames", frames, "--check")
    assert after.returncode == 0 and after.stdout == before.stdout
    assert after.stdout.decode().endswith("6 passed, 0 failed\n")
    assert tom("a.jsonl", "b.jsonl").stderr.count(b"give one stream") == 1


def answers(result: Ran | subprocess.CompletedProcess) -> list[dict]:
    """The JSON records without where they came from (a file and line of each stream)."""
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    return [{k: v for k, v in record.items() if k not in ("file", "line")} for record in records]


def test_events_out_replays_as_the_same_answers(tmp_path):
    events = tmp_path / "derived.jsonl"
    frames = str(SCENARIOS / "second_order.frames.jsonl")
    from_frames = tom(frames, "--frames", "--events-out", str(events), "--say", "jsonl")
    assert from_frames.returncode == 0, from_frames.stderr
    assert b"frames, 36 events, 2 warnings" in from_frames.stderr
    lines = events.read_text(encoding="utf-8").splitlines()
    assert len(lines) == 36 and json.loads(lines[0])["event"] == "entities"
    replayed = tom(str(events), "--say", "jsonl")
    assert replayed.returncode == 0 and answers(replayed) == answers(from_frames) != []
    assert replayed.stderr.decode().endswith(": 36 events, 0 warnings\n")
    assert tom(str(events), "--check").stdout.decode().endswith("7 passed, 0 failed\n")


def test_events_out_never_overwrites_the_stream(tmp_path):
    stream = tmp_path / "events.jsonl"
    stream.write_bytes((SCENARIOS / "sally_anne.events.jsonl").read_bytes())
    result = tom(str(stream), "--events-out", str(stream))
    assert result.returncode == 2 and b"is also an input" in result.stderr
    assert stream.read_bytes() == (SCENARIOS / "sally_anne.events.jsonl").read_bytes()


def test_not_a_number_is_refused_for_every_size_and_time():
    for option in ("--window", "--radius", "--debounce", "--reach", "--lost-after"):
        for value in ("nan", "inf"):
            result = tom("--frames", "-", option, value)  # refused before any input: in this process
            assert result.returncode == 2 and b"not a number of seconds or metres" in result.stderr, option
    opening = tom("--frames", "-", "--opening", "0.2,nan,0.2")
    assert opening.returncode == 2 and b"three sizes in metres" in opening.stderr


def test_hostile_lines_are_warnings_and_the_stream_goes_on():
    deep = b"[" * 1000 + b"]" * 1000 + b"\n"
    huge = b'{"t": 1, "event": "ask", "text": "' + b"x" * 70_000 + b'"}\n'
    events = (
        b'{"t": 1, "event": "appear", "entity": "sally"}\n'
        b'{"t": 1e308, "event": "appear", "entity": "anne"}\n'
        b'{"t": 2, "event": "ask", "text": "Does Sally see Sally?", "note": "\xe2\x80\xa8", "expect": true}\n'
    )
    for args in ((), ("--frames",)):
        result = piped(*args, "--check", stdin=deep + huge + events)
        err = result.stderr.decode()
        assert b"Traceback" not in result.stderr and result.returncode == 0, err
        assert result.stdout.decode().endswith("1 passed, 0 failed\n")
        assert "<stdin>:1:1: warning: not JSON: nested too deeply" in err
        assert "<stdin>:2:65537: warning: the line is longer than 65536 bytes" in err
        assert "<stdin>:4:2: warning: 't' must be a number of seconds" in err


def test_events_out_that_cannot_be_written_is_a_clear_error(tmp_path):
    stream = str(SCENARIOS / "sally_anne.events.jsonl")
    nowhere = tom(stream, "--events-out", str(tmp_path / "no" / "such.jsonl"))
    assert nowhere.returncode == 2 and b"cannot write --events-out" in nowhere.stderr
    full = tom(stream, "--events-out", "/dev/full", "--quiet")
    assert full.returncode == 1 and full.stderr.count(b"No space left on device") == 1
    assert b"Traceback" not in nowhere.stderr + full.stderr


def test_events_out_is_untouched_when_the_stream_cannot_be_read(tmp_path):
    recording = tmp_path / "rec.jsonl"
    recording.write_text('{"t": 0, "event": "appear", "entity": "sally"}\n')
    result = tom(str(tmp_path / "missing.jsonl"), "--events-out", str(recording))
    assert result.returncode == 1
    assert recording.read_text() == '{"t": 0, "event": "appear", "entity": "sally"}\n'
    assert os.listdir(tmp_path) == ["rec.jsonl"]  # no temporary file left behind


def test_events_out_is_replaced_whole_once_the_stream_ends(tmp_path):
    recording = tmp_path / "rec.jsonl"
    recording.write_text("old\n")
    result = tom(str(SCENARIOS / "sally_anne.events.jsonl"), "--events-out", str(recording), "--quiet")
    assert result.returncode == 0
    lines = recording.read_text().splitlines()
    assert lines and all(json.loads(line)["event"] for line in lines)
    assert os.listdir(tmp_path) == ["rec.jsonl"]


def test_a_full_disk_keeps_the_old_recording_whole(tmp_path):
    """A file size limit (as a nearly full disk would) stops the recording part-way: the old
    file is kept as it was, never a fragment ending in half a line."""
    recording = tmp_path / "rec.jsonl"
    recording.write_text("old\n")

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (200, 200))

    result = subprocess.run(
        [*TRACK, str(SCENARIOS / "sally_anne.events.jsonl"), "--events-out", str(recording), "--quiet"],
        capture_output=True,
        timeout=120,
        preexec_fn=small_files,
    )
    assert result.returncode == 1 and b"cannot write --events-out" in result.stderr
    assert b"Traceback" not in result.stderr
    assert recording.read_text() == "old\n" and os.listdir(tmp_path) == ["rec.jsonl"]


# Section 6.3 as a standing goal: whoever says she has come for something, or reaches for a box,
# should look for what she wants where it is.
GOAL_OF_SECTION_6_3 = "Everyone who wants something finds it."


def test_on_the_paper_s_two_tasks_the_goal_of_section_6_3_says_just_what_the_announcements_say():
    """The announcements meet the goal as they are made: the robot, planning after every event,
    finds nothing more to say, and every record, announcement and check is as it was."""
    for recording in ("sally_anne.events", "second_order.events", "sally_anne.frames", "second_order.frames"):
        read_as = ("--frames",) if recording.endswith("frames") else ()
        path = str(SCENARIOS / f"{recording}.jsonl")
        today = tom(path, *read_as, "--check", "--json")
        planned = tom(path, *read_as, "--check", "--json", "--goal", GOAL_OF_SECTION_6_3)
        assert planned.returncode == today.returncode == 0, planned.stderr
        assert planned.stdout == today.stdout and b'"say"' in today.stdout


def test_a_standing_goal_has_the_robot_speak_as_events_arrive_and_never_twice():
    stream = str(SCENARIOS / "sally_anne.events.jsonl")
    today = answers(tom(stream, "--json"))
    planned = answers(tom(stream, "--json", "--goal", "Everyone knows where the red cube is."))
    said = [(r["question"], r["say"], r["answer"][-1]) for r in planned if r.get("kind") == "plan"]
    assert said == [
        ("pickup(anne, red cube) at t=7.00", "Sally, please come back.", "Sally enters the room."),
        (
            "appear(sally) at t=9.00",
            "Sally, the red cube is in box 2.",
            "Robot tells Sally that the red cube is in box 2.",
        ),
    ]
    assert [r for r in planned if r.get("kind") != "plan"] == today  # the rest as it was


def test_a_goal_that_does_not_read_stops_before_the_stream():
    result = tom(str(SCENARIOS / "sally_anne.events.jsonl"), "--goal", "Everyone knows where the")
    assert result.returncode == 1 and result.stdout == b""
    assert b"--goal:1:25: error: the sentence stops too early" in result.stderr
    assert b"Traceback" not in result.stderr
    # The planner says where things really are, which the robot's own mind may not know.
    mind = tom(str(SCENARIOS / "sally_anne.events.jsonl"), "--as", "Pepper", "--goal", GOAL_OF_SECTION_6_3)
    assert mind.returncode == 2 and b"not both" in mind.stderr and mind.stdout == b""


def test_a_goal_naming_what_the_stream_has_not_brought_in_yet_is_one_notice_and_not_a_warning():
    result = tom(str(SCENARIOS / "sally_anne.events.jsonl"), "--goal", "Sally knows where the ball is.")
    err = result.stderr.decode()
    assert result.returncode == 0
    assert err.count("the goal cannot be planned for yet: no object or container called 'ball'") == 1
    assert err.rstrip().endswith("23 events, 8 warnings")
