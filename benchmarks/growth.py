"""How the cost of hostile stories grows with their size: each case at a size and at twice it,
on this tree and on the code of another commit, in one run.

    .venv/bin/python benchmarks/growth.py [--against COMMIT]

Each case runs in a process of its own, on this tree and on COMMIT's (default: main, extracted
with `git archive` into a temporary directory; nothing in git changes), once per size. It
prints the CPU seconds of telling the story and asking its question at each size, and their
ratio: about 2 for a cost linear in the size, 4 for quadratic, 8 for cubic ("> T s" for a run
stopped at the time limit, or the refusal when the question is refused).

- `window N`: N agents, every third watching the next through the window, then 100 moves;
- `knows where N`: N agents in the room, then "Who knows where the cube is?";
- `believes N`: N agents in the room, then "Who believes the cube is in box 1?";
- `two conjuncts N`: N objects each in its box, then `In(x, box 9) & ~B_B In(x, box 9)`;
- `chain N`: N boxes each put in the next, then the innermost moved out and in again;
- `disjunction N`: N objects, then `In(x0, y0) | In(x1, y1) | In(x2, y2) | In(x3, y3)`;
- `regression k`: 3 agents, one hearer told k times about k objects with a bystander, then a
  third-order question (past --max-worlds, asked by regression).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
AGAINST = "main"
TIMEOUT = 60  # seconds per run


def named(count: int, prefix: str = "P") -> list[str]:
    return [f"{prefix}{k}" for k in range(count)]


def in_the_room(names: list[str]) -> str:
    return ", ".join(names[:-1]) + f" and {names[-1]} are in the room."


def window(agents: int) -> list[str]:
    names = named(agents)
    lines = [in_the_room(names), "P0 puts the cube in box 0."]
    for k in range(0, agents - 1, 3):
        lines += [f"{names[k]} leaves the room.", f"{names[k]} watches {names[k + 1]} through the window."]
    movers = [name for k, name in enumerate(names) if k % 3]
    lines += [f"{movers[k % len(movers)]} moves the cube to box {k % 5}." for k in range(100)]
    return [*lines, "Where does P0 think the cube is?"]


def knows_where(agents: int) -> list[str]:
    return [in_the_room(named(agents)), "P1 puts the cube in box 1.", "Who knows where the cube is?"]


def believes(agents: int) -> list[str]:
    return [in_the_room(named(agents)), "P1 puts the cube in box 1.", "Who believes the cube is in box 1?"]


def two_conjuncts(objects: int) -> list[str]:
    lines = ["A and B are in the room.", *(f"A puts obj {k} in box {k % 10}." for k in range(objects))]
    return [*lines, "In(x, box 9) & ~B_B In(x, box 9)?"]


def chain(levels: int) -> list[str]:
    lines = ["A is in the room.", *(f"A puts the box {k} in the box {k + 1}." for k in range(levels))]
    return [
        *lines,
        "A takes the box 0 out of the box 1.",
        "A puts the box 0 in the box 1.",
        "Where is the box 0?",
    ]


def disjunction(objects: int) -> list[str]:
    lines = ["A is in the room.", *(f"A puts obj {k} in box {k}." for k in range(objects))]
    return [*lines, "In(x0, y0) | In(x1, y1) | In(x2, y2) | In(x3, y3)?"]


def regression(tellings: int) -> list[str]:
    lines = ["A0, A1 and A2 are in the room.", "A0 puts the marble in box 1.", "A1 leaves the room."]
    lines += ["A0 moves the marble to box 2.", "A1 enters the room."]
    lines += [f"A0 tells A1 that the ball {t} is in box {t % 3 + 1}." for t in range(tellings)]
    return [*lines, "Where does A2 think that A1 thinks that A0 thinks the ball 1 is?"]


CASES: dict[str, tuple[Callable[[int], list[str]], int]] = {  # each case and its smaller size
    "window": (window, 45),
    "knows where": (knows_where, 5_000),
    "believes": (believes, 5_000),
    "two conjuncts": (two_conjuncts, 4_000),
    "chain": (chain, 5_000),
    "disjunction": (disjunction, 10),
    "regression": (regression, 4),
}


def tell(name: str, size: int) -> dict[str, object]:
    """In the child process: tell the case's lines on the tree first on sys.path."""
    from tomcli.errors import TomError
    from tomcli.story.session import Session

    session = Session("<benchmark>")
    refused = ""
    start = time.process_time()
    for number, line in enumerate(CASES[name][0](size), start=1):
        try:
            session.feed(line, number)
        except TomError as error:
            refused = refused or f"line {number}: {error.message}"
    return {"seconds": time.process_time() - start, "refused": refused}


def run(tree: Path, name: str, size: int) -> dict[str, object] | None:
    """One case at one size on one tree, in a process of its own (None: stopped at `TIMEOUT`)."""
    command = [sys.executable, __file__, "--tree", str(tree), "--case", name, "--size", str(size)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT, check=True)
    except subprocess.TimeoutExpired:
        return None
    return json.loads(done.stdout)


def row(tree: Path, name: str) -> str:
    """The case at its size and at twice it: seconds, ratio, and the first refusal if any."""
    small = CASES[name][1]
    runs = [run(tree, name, size) for size in (small, 2 * small)]
    said = [f"> {TIMEOUT} s" if r is None else f"{r['seconds']:.2f} s" for r in runs]
    ratio = "" if None in runs else f"x{runs[1]['seconds'] / max(runs[0]['seconds'], 1e-3):.1f}"  # type: ignore[index, operator]
    refused = next((str(r["refused"]) for r in runs if r is not None and r["refused"]), "")
    return f"{said[0]:>9} {said[1]:>9} {ratio:>6}  {refused[:60]}"


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script
    from telling import extracted

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", default=AGAINST)
    parser.add_argument("--tree", type=Path, help=argparse.SUPPRESS)  # the child process: its tree,
    parser.add_argument("--case", help=argparse.SUPPRESS)  # case
    parser.add_argument("--size", type=int, help=argparse.SUPPRESS)  # and size
    add_markdown_option(parser)
    arguments = parser.parse_args()
    if arguments.case:
        sys.path.insert(0, str(arguments.tree))
        print(json.dumps(tell(arguments.case, arguments.size)))
        return
    with markdown_output(arguments.markdown), tempfile.TemporaryDirectory() as temporary:
        old = extracted(arguments.against, Path(temporary))
        print(
            f"{'case':<14} {'sizes':>13}  {'this tree: n, 2n, ratio':<80} {arguments.against}: n, 2n, ratio"
        )
        for name, (_, small) in CASES.items():
            sizes = f"{small:,}, {2 * small:,}"
            print(f"{name:<14} {sizes:>13}  {row(ROOT, name):<80} {row(old, name)}", flush=True)


if __name__ == "__main__":
    main()
