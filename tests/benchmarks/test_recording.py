"""The recording generator: plausible, noisy, reproducible, and hard enough for the triggers."""

from __future__ import annotations

import itertools
import json

import pytest

from benchmarks import recording
from tests.support.storytelling import SCENARIOS
from tomcli.perception.pipeline import Tracker


def frames_of(scene: recording.Scene) -> list[dict]:
    return [r for r in map(json.loads, scene.lines) if "entities" in r and "event" not in r]


def replay(scene: recording.Scene) -> tuple[Tracker, list[str]]:
    warnings: list[str] = []
    tracker = Tracker("rec", lambda reply: None, lambda n: warnings.append(n.message), frames=True)
    for number, line in enumerate(scene.lines, start=1):
        tracker.feed(number, line)
    tracker.finish()
    return tracker, warnings


def test_a_seed_gives_the_same_recording_and_another_seed_another():
    assert recording.sally_anne(7).lines == recording.sally_anne(7).lines
    assert recording.sally_anne(7).lines != recording.sally_anne(8).lines


def test_the_committed_recordings_are_what_the_script_writes(tmp_path, capsys):
    recording.main([str(tmp_path)])
    for name in recording.RECORDINGS:
        written = (tmp_path / f"{name}.frames.jsonl").read_text()
        assert written == (SCENARIOS / f"{name}.frames.jsonl").read_text(), f"regenerate {name}"
    assert "50 Hz" in capsys.readouterr().out


def test_positions_are_noisy_and_detections_drop_out():
    frames = frames_of(recording.sally_anne(1))
    box = [f["entities"]["box 1"] for f in frames if "box 1" in f["entities"]]
    assert len(box) < len(frames)  # the box's marker was missed now and then
    assert len({tuple(p) for p in box}) > len(box) / 2  # jitter: hardly two frames agree
    assert all(abs(p[0] + 0.30) < 0.03 for p in box)  # but it stays where the box is
    steps = [round(b["t"] - a["t"], 3) for a, b in itertools.pairwise(frames)]
    assert min(s for s in steps if s > 0) == 0.02 and 0.04 in steps  # 50 Hz, with whole frames lost
    assert sum(s < 0 for s in steps) == 1  # and one frame delivered late


def test_the_flicker_is_longer_than_a_dropped_frame():
    frames = frames_of(recording.sally_anne(1))
    missing = [f["t"] for f in frames if 5.0 < f["t"] < 11.0 and "anne" not in f["entities"]]
    longest = run = 0
    for a, b in itertools.pairwise(missing):
        run = run + 1 if round(b - a, 3) <= 0.04 else 0
        longest = max(longest, run)
    assert longest * 0.02 >= 0.25


@pytest.mark.parametrize("seed", range(3, 9))
@pytest.mark.parametrize("task", sorted(recording.RECORDINGS))
def test_every_seed_of_the_noisy_tasks_gives_the_papers_answers(task, seed):
    tracker, warnings = replay(recording.RECORDINGS[task](seed))
    assert tracker.bridge.checks and all(c.passed for c in tracker.bridge.checks), tracker.bridge.checks
    assert len(warnings) == 2, warnings  # the flicker and the late frame; dropped frames are silent
