"""How fast frames go through the whole perception pipeline, against the paper's 50 Hz.

Each frame is parsed (JSON), checked against every trigger, and the events it produces are
cleaned and told to the story, whose belief engine updates; questions are answered as
they come.  The paper's robot did all of this "in real-time (50 Hz)": one frame per 20 ms.

    .venv/bin/python benchmarks/perception.py
"""

from __future__ import annotations

import json
import random
import statistics
import time
from pathlib import Path

from tomcli.language.parser import parse_line
from tomcli.perception import recording
from tomcli.perception.pipeline import Tracker

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"
BUDGET_MS = 1000 / 50
QUESTIONS = [
    "Where does {a} believe that {b} believes the {c} is?",
    "Where will {a} look for the {c}?",
    "Who believes that {b} believes the {c} is in box 1?",
    "What does {a} believe is in box 2?",
]


def busy_session(minutes: float, seed: int = 11) -> recording.Scene:
    """People come and go and move two cubes about, and are asked about each other, for `minutes`."""
    rng = random.Random(seed)
    people = ["a", "b", "c", "d"]
    scene = recording.Scene(seed, cubes={"red cube": recording.TABLE_CUBE, "blue cube": (0.0, 0.20, 0.78)})
    scene.declare(people)
    inside: list[str] = []
    while scene.t < minutes * 60:
        outside = [p for p in people if p not in inside]
        choice = rng.random()
        if not inside or (outside and choice < 0.25):
            person = rng.choice(outside)
            scene.enter(person)
            inside.append(person)
        elif len(inside) > 1 and choice < 0.45:
            person = rng.choice(inside)
            scene.leave(person)
            inside.remove(person)
        else:
            scene.move(rng.choice(inside), rng.choice(sorted(scene.cubes)), rng.choice(["box 1", "box 2"]))
        a, b = rng.choice(people).upper(), rng.choice(people).upper()
        scene.ask(rng.choice(QUESTIONS).format(a=a, b=b, c=rng.choice(sorted(scene.cubes))))
    return scene


def measure(name: str, lines: list[str]) -> None:
    tracker = Tracker(name, lambda reply: None, lambda notice: None, frames=True)
    per_line: list[float] = []
    start = time.perf_counter()
    for number, text in enumerate(lines, start=1):
        before = time.perf_counter()
        tracker.feed(number, text)
        per_line.append(time.perf_counter() - before)
    tracker.finish()
    total = time.perf_counter() - start
    frames = tracker.triggers.frames
    rate = frames / total
    worst = max(per_line) * 1000
    p99 = statistics.quantiles(per_line, n=100)[98] * 1000
    asked = sum('"ask"' in line for line in lines)
    print(
        f"{name:<28} {frames:>6} frames  {tracker.bridge.events:>5} events  {asked:>4} "
        f"questions  {rate:>8.0f} frames/s = {rate / 50:>5.0f}x real time at 50 Hz  "
        f"mean {total / len(lines) * 1000:.3f} ms, p99 {p99:.3f} ms, worst {worst:.2f} ms "
        f"(budget {BUDGET_MS:.0f} ms)"
    )


def main() -> None:
    parse_line("Where is the red cube?")  # the grammar loads once, when the robot starts
    print("frames through triggers + cleaner + story + belief engine (JSON parsing included)")
    for path in sorted(SCENARIOS.glob("*.frames.jsonl")):
        lines = path.read_text().splitlines()
        measure(path.name, lines)
        measure(f"{path.name} x10", lines + [_shifted(line, k) for k in range(1, 10) for line in lines])
    for minutes in (2, 10):
        measure(f"busy session, {minutes} min", busy_session(minutes).lines)


def _shifted(line: str, copy: int) -> str:
    """The same recording again, later: a longer stream with the same scene over and over."""
    record = json.loads(line)
    if record.get("event") == "entities":
        return line
    record["t"] = round(record.get("t", 0) + copy * 60.0, 3)
    return json.dumps(record)


if __name__ == "__main__":
    main()
