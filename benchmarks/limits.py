"""Cost under load and hostile input: each case, timed, in its own process
so that its peak memory (ru_maxrss) is its own.

    .venv/bin/python benchmarks/limits.py

(The perception streams of the issue are rows of benchmarks/perception.py.)
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def late_agents() -> list[str]:
    """one telling and a watch (the general engine takes over), then 40 agents come and go."""
    lines = [
        "Sally, Anne and Bob are in the room.",
        "Sally puts the marble in the basket.",
        "Bob leaves the room.",
        "Anne tells Sally that the marble is in the box.",
        "Bob watches Anne through the window.",
        "Anne moves the marble to the box.",
    ]
    for k in range(40):
        lines += [f"P{k} enters the room.", f"P{k} leaves the room."]
    return [*lines, "Where does Bob believe that Sally believes the marble is?"]


def private_tellings() -> list[str]:
    """ten agents, and private tellings until the model passes the bound (refused there)."""
    names = [f"A{k}" for k in range(10)]
    lines = [", ".join(names[:-1]) + f" and {names[-1]} are in the room.", "A0 puts the marble in box 0."]
    for k in range(20):
        lines.append(f"A{k % 10} tells A{(k + 3) % 10} that the marble is in box {k % 4}.")
    return lines


def crowd(people: int) -> list[str]:
    """one presence sentence naming `people` agents."""
    names = [f"P{k}" for k in range(people)]
    return [", ".join(names[:-1]) + f" and {names[-1]} are in the room.", "P1 puts the cube in box 1."]


def boxes_query() -> list[str]:
    """ten objects each in its own box, and a six-variable conjunction with one answer."""
    lines = ["A is in the room.", *(f"A puts obj {k} in box {k}." for k in range(10))]
    return [
        *lines,
        "In(obj 1, x) & In(obj 2, y) & In(obj 0, z) & In(obj 1, x2) & In(obj 2, x3) & In(obj 0, x4)?",
    ]


def complement_query() -> list[str]:
    """30 agents and 35 objects, and a conjunction of two complements (refused with its size)."""
    names = [f"A{k}" for k in range(30)]
    lines = [", ".join(names[:-1]) + f" and {names[-1]} are in the room."]
    lines += [f"A{k % 30} puts obj {k} in box {k}." for k in range(35)]
    return [*lines, "~In(x, y) & ~In(z, x2)?"]


def long_story_then_typo() -> list[str]:
    """10^5 lines, then a refused sentence."""
    moves = [f"A moves the cube to box {(k + 1) % 3}." for k in range(10**5)]
    return ["A and B are in the room.", "A puts the cube in box 0.", *moves, "A puts the cube in box 7."]


CASES = {
    "a telling, then 40 agents named": late_agents,
    "10 agents, 20 private tellings": private_tellings,
    "1,000 names in one sentence": lambda: crowd(1000),
    "5,000 names in one sentence": lambda: crowd(5000),
    "six-atom conjunction, 10 boxes": boxes_query,
    "two complements, 30 agents x 35 objects": complement_query,
    "10^5 lines, then a refused one": long_story_then_typo,
}


def run_case(name: str) -> dict:
    """Tell the case's lines to a session; the last line's cost is reported on its own."""
    from tomcli.errors import TomError
    from tomcli.story.session import Session

    lines = CASES[name]()
    session = Session("<bench>")
    refused = ""
    start = time.perf_counter()
    last = 0.0
    for number, text in enumerate(lines, start=1):
        before = time.perf_counter()
        try:
            session.feed(text, number)
        except TomError as error:
            refused = refused or f"line {number}: {error.message}"
        last = time.perf_counter() - before
    return {
        "seconds": time.perf_counter() - start,
        "last_ms": last * 1000,
        "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "refused": refused,
    }


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", help=argparse.SUPPRESS)  # the child process: one case
    add_markdown_option(parser)
    arguments = parser.parse_args()
    if arguments.case:
        print(json.dumps(run_case(arguments.case)))
        return
    with markdown_output(arguments.markdown):
        print_table()


def print_table() -> None:
    print(f"{'case':<44} {'total':>9} {'last line':>11} {'peak':>8}  refusal")
    for name in CASES:
        done = subprocess.run(
            [sys.executable, __file__, "--case", name], capture_output=True, text=True, check=True
        )
        row = json.loads(done.stdout)
        print(
            f"{name:<44} {row['seconds']:>8.2f}s {row['last_ms']:>9.1f}ms {row['peak_mb']:>6.0f}MB  "
            f"{row['refused'][:70]}"
        )


if __name__ == "__main__":
    main()
