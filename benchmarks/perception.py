"""How fast frames go through the whole perception pipeline, against the paper's 50 Hz.

Each frame is parsed (JSON), checked against every trigger, and the events it produces are
cleaned and told to the story, whose belief engine updates; questions are answered as
they come.  The paper's robot did all of this "in real-time (50 Hz)": one frame per 20 ms.

    .venv/bin/python benchmarks/perception.py
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks import recording  # noqa: E402  (the recording generator lives beside this benchmark)
from tomcli.language.parser import parse_line  # noqa: E402
from tomcli.perception.pipeline import Tracker  # noqa: E402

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


def kind_corrections(things: int = 1000) -> list[str]:
    """Hostile input: undeclared entities appear (taken for persons), then each is put into a box."""
    events = [{"event": "appear", "entity": "sally"}]
    events += [{"event": "appear", "entity": f"thing {k}"} for k in range(things)]
    events += [
        {"event": "put", "agent": "sally", "object": f"thing {k}", "container": "box 1"}
        for k in range(things)
    ]
    events.append({"event": "ask", "text": "Where does Sally believe thing 7 is?"})
    events.append({"event": "disappear", "entity": "sally"})
    return [json.dumps({"t": round(0.01 * k, 2), **event}) for k, event in enumerate(events)]


def hour_of_people(people: int = 100, seed: int = 16, seconds: int = 3600) -> list[str]:
    """One event a second for an hour: a hundred people come and go and move five cubes among
    three boxes, with a question every ten events."""
    rng = random.Random(seed)
    names = [f"p{k}" for k in range(people)]
    cubes, boxes = [f"cube {k}" for k in range(5)], ["box 1", "box 2", "box 3"]
    records: list[dict] = [{"event": "entities", "agents": names, "objects": cubes, "containers": boxes}]
    inside: list[str] = []
    held: dict[str, str] = {}
    for second in range(seconds):
        choice = rng.random()
        outside = [p for p in names if p not in inside]
        if second % 10 == 9:
            a, b = rng.choice(names).upper(), rng.choice(names).upper()
            record = {"event": "ask", "text": rng.choice(QUESTIONS).format(a=a, b=b, c=rng.choice(cubes))}
        elif outside and (not inside or choice < 0.3):
            inside.append(rng.choice(outside))
            record = {"event": "appear", "entity": inside[-1]}
        elif choice < 0.55 and len(inside) > 1:
            person = rng.choice([p for p in inside if p not in held.values()] or inside)
            inside.remove(person)
            record = {"event": "disappear", "entity": person}
        elif held and choice < 0.8:
            cube = rng.choice(sorted(held))
            record = {"event": "put", "agent": held.pop(cube), "object": cube, "container": rng.choice(boxes)}
        else:
            free = [c for c in cubes if c not in held]
            if not free:
                continue
            cube = rng.choice(free)
            held[cube] = rng.choice(inside)
            record = {"event": "pickup", "agent": held[cube], "object": cube}
        records.append(record)
    return [json.dumps({"t": float(k), **record}) for k, record in enumerate(records)]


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
    worst = max(per_line) * 1000
    p99 = statistics.quantiles(per_line, n=100)[98] * 1000
    asked = sum('"ask"' in line for line in lines)
    if frames:
        rate = f"{frames / total:>8.0f} frames/s = {frames / total / 50:>5.0f}x real time at 50 Hz"
    else:  # a stream of events: each line is one
        rate = f"{total:>8.2f} s in all"
    print(
        f"{name:<28} {frames:>6} frames  {tracker.bridge.events:>5} events  {asked:>4} "
        f"questions  {rate}  mean {total / len(lines) * 1000:.3f} ms, p99 {p99:.3f} ms, "
        f"worst {worst:.2f} ms (budget {BUDGET_MS:.0f} ms)"
    )


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_markdown_option(parser)
    parser.add_argument("--quick", action="store_true", help="each stream a tenth as long (the docs tests)")
    arguments = parser.parse_args()
    with markdown_output(arguments.markdown):
        print_table(0.1 if arguments.quick else 1.0)


def print_table(scale: float = 1.0) -> None:
    """The table; with `scale` below 1 every stream is that much shorter, its rows named alike."""
    parse_line("Where is the red cube?")  # the grammar loads once, when the robot starts
    print("frames through triggers + cleaner + story + belief engine (JSON parsing included)")
    for path in sorted(SCENARIOS.glob("*.frames.jsonl")):
        lines = path.read_text().splitlines()
        measure(path.name, lines)
        copies = range(1, round(10 * scale))
        measure(f"{path.name} x10", lines + [_shifted(line, k) for k in copies for line in lines])
    for minutes in (2, 10):
        measure(f"busy session, {minutes} min", busy_session(minutes * scale).lines)
    print("event streams: the cost per event stays bounded")
    measure("1,000 kinds corrected", kind_corrections(round(1000 * scale)))
    measure("an hour of 100 people", hour_of_people(seconds=round(3600 * scale)))


def _shifted(line: str, copy: int) -> str:
    """The same recording again, later: a longer stream with the same scene over and over."""
    record = json.loads(line)
    if record.get("event") == "entities":
        return line
    record["t"] = round(record.get("t", 0) + copy * 60.0, 3)
    return json.dumps(record)


if __name__ == "__main__":
    main()
