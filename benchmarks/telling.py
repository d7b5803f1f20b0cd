"""How fast the general engine (tomcli/logic/engines/general/edge_conditioned.py) follows watching
and telling, against the code of an earlier commit in the same run.

    .venv/bin/python benchmarks/telling.py [--against COMMIT]

Each story runs in a process of its own (so its peak memory, ru_maxrss, is its own), once
on this tree and once on COMMIT's (default: the last commit before the engines' speed work,
extracted with `git archive` into a temporary directory; nothing in git changes).  Stories:

- `bystanders N×k`: N agents in one room, one false belief, then k private tellings, each
  followed by someone stepping out and back (the issue's worst case);
- `watching 30×100`: 30 agents move the marble and leave one by one, every third watching
  the next through the window, then 100 private tellings among them out of sight (in writing);
- `after 30×3000`: 30 agents, six private tellings with bystanders (past the default bound),
  then 3,000 moves, exits and entries;
- `marble 5×k`: five agents leave one by one, then write to each other where the marble is
  (every tenth telling an announcement), under Hi-ToM's trust rule;
- `tom eval hitom` on the shared Hi-ToM file and `tom eval tomi` on the shared ToMi validation
  split (wall time of the whole command, best of three runs, with its default `--jobs`: one
  process per core).

Each story, once told, is asked where every agent thinks the marble is (and, for the bystander
stories, where each thinks its hearer thinks it is).  Prints, per story and tree, the worlds of
the last plausibility model built, CPU seconds and peak MB of the telling and the questions, and
where an update would pass `--max-worlds` (the default bound) the line from which the engine
answers by regression (before this session's engine: the line refused, the story then kept
without it and the rest), or "> T s".
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
AGAINST = "main"  # the commit to compare with; any revision git knows
HITOM = ROOT.parent / "shared" / "data" / "hitom" / "Hi-ToM_data.json"
TOMI = ROOT.parent / "shared" / "data" / "tomi" / "fb_all_val.txt"
TIMEOUT = 120  # seconds per story and tree
EVAL_RUNS = 3  # runs of each `tom eval`, the best wall time kept


def bystanders(agents: int, tellings: int) -> list[str]:
    names = [f"A{i}" for i in range(agents)]
    lines = [
        ", ".join(names[:-1]) + f" and {names[-1]} are in the room.",
        "A0 puts the marble in box 1.",
        "A1 leaves the room.",
        "A0 moves the marble to box 2.",
        "A1 enters the room.",
    ]
    for t in range(tellings):
        lines.append(f"A{t % agents} tells A{(t + 3) % agents} that the marble is in box {t % 3 + 1}.")
        stepping = names[(t + 5) % agents]
        lines += [f"{stepping} leaves the room.", f"{stepping} enters the room."]
    return lines


def apart() -> str:
    """How the tree being measured writes a telling out of sight: `writes to` (a telling face to face
    needs the teller and the hearer together), or `tells` on a tree older than that rule."""
    from tomcli.errors import TomError
    from tomcli.language.parser import parse_line

    try:
        parse_line("Ann writes to Bob that the marble is in box 1.")
    except TomError:
        return "tells"
    return "writes to"


def watching(agents: int, tellings: int) -> list[str]:
    names = [f"A{i}" for i in range(agents)]
    lines = [
        "Agents trust those who left after them.",
        ", ".join(names[:-1]) + f" and {names[-1]} are in the room.",
        "A0 puts the marble in box 1.",
    ]
    for i, name in enumerate(names):
        lines += [f"{name} moves the marble to box {i % 3 + 1}.", f"{name} leaves the room."]
        if i % 3 == 1 and i + 1 < agents:
            lines.append(f"{name} watches {names[i + 1]} through the window.")
    telling = apart()
    for t in range(tellings):
        speaker, listener = names[t % agents], names[(t * 7 + 1) % agents]
        lines.append(f"{speaker} {telling} {listener} that the marble is in box {t % 3 + 1}.")
    return lines


def long_after(agents: int, events: int) -> list[str]:
    """Six private tellings with bystanders (past the default bound), then `events` moves, exits
    and entries: what a story costs once the engine answers by regression."""
    names = [f"A{i}" for i in range(agents)]
    lines = [", ".join(names[:-1]) + f" and {names[-1]} are in the room.", "A0 puts the marble in box 1."]
    lines += [f"A{t} tells A{t + 3} that the marble is in box {t % 3 + 1}." for t in range(6)]
    for k in range(events):
        if k % 10 == 0:
            lines.append(f"{names[k % agents]} leaves the room.")
        elif k % 10 == 5:
            lines.append(f"{names[(k - 5) % agents]} enters the room.")
        else:
            mover = names[(k * 7) % agents] if (k * 7) % agents % 10 else names[1]  # one who is in
            lines.append(f"{mover} moves the marble to box {k % 3 + 1}.")
    return lines


def marble(agents: int, tellings: int) -> list[str]:
    names = ("Ann", "Bob", "Cat", "Dan", "Eve")[:agents]
    lines = [
        "Agents trust those who left after them.",
        f"{', '.join(names[:-1])} and {names[-1]} are in the room.",
    ]
    lines.append("Ann puts the marble in box 1.")
    for number, agent in enumerate(names):
        lines += [f"{agent} moves the marble to box {number % 3 + 1}.", f"{agent} leaves the room."]
    telling = apart()
    for t in range(tellings):
        speaker, listener = names[t % agents], names[(t + 1) % agents]
        lines.append(f"{speaker} {telling} {listener} that the marble is in box {t % 3 + 1}.")
        if t % 10 == 9:
            lines.append(f"{speaker} announces that the marble is in box {(t + 1) % 3 + 1}.")
    return lines


STORIES: dict[str, Callable[[], list[str]]] = {
    "bystanders 5×3": lambda: bystanders(5, 3),
    "bystanders 7×4": lambda: bystanders(7, 4),
    "bystanders 9×4": lambda: bystanders(9, 4),
    "bystanders 10×20": lambda: bystanders(10, 20),
    "watching 30×100": lambda: watching(30, 100),
    "after 30×3000": lambda: long_after(30, 3000),
    "marble 5×10": lambda: marble(5, 10),
    "marble 5×50": lambda: marble(5, 50),
    "marble 5×200": lambda: marble(5, 200),
}


def questions(name: str) -> list[str]:
    """What each story is asked once told: where every agent thinks the marble is, and for the
    bystander stories also where each thinks the agent three places on (its hearer) thinks it is."""
    agents = int(name.split()[1].split("×")[0])
    names = (
        [f"A{i}" for i in range(agents)]
        if not name.startswith("marble")
        else ["Ann", "Bob", "Cat", "Dan", "Eve"]
    )
    asked = [f"Where does {agent} think the marble is?" for agent in names[:agents]]
    if name.startswith("bystanders"):
        asked += [
            f"Where does {agent} think that {names[(i + 3) % agents]} thinks the marble is?"
            for i, agent in enumerate(names)
        ]
    return asked


def tell_story(name: str) -> dict[str, object]:
    """In the child process: tell the story on the tree first on sys.path, then ask its questions."""
    from tomcli.errors import TomError
    from tomcli.story.session import Session

    start = time.process_time()
    session = Session("<benchmark>")
    outcome = ""
    lines = STORIES[name]()
    told = 0
    try:
        for line in lines:
            session.feed(line)
            told += 1
            if not outcome and getattr(session.story.engine, "past_bound", None) is not None:
                outcome = f"regression from line {told}/{len(lines)}"
    except TomError as error:
        outcome = f"refused: line {told + 1}/{len(lines)}" if "too large" in str(error) else str(error)
    asked = questions(name)
    for question in asked:
        session.feed(question)
    model = getattr(session.story.engine, "model", None)
    return {
        "worlds": len(model) if model is not None else 1,
        "seconds": time.process_time() - start,
        "mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024,
        "outcome": f"{len(asked)} questions; {outcome}" if outcome else f"{len(asked)} questions",
    }


def run_story(tree: Path, name: str) -> str:
    command = [sys.executable, str(Path(__file__).resolve()), "--tree", str(tree), "--story", name]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT, check=True)
    except subprocess.TimeoutExpired:
        return f"{'':>7}  > {TIMEOUT} s"
    row = json.loads(done.stdout)
    return f"{row['worlds']:>7}  {row['seconds']:7.2f} s  {row['mb']:6} MB  {row['outcome']}".rstrip()


def run_eval(tree: Path, format_name: str, path: Path) -> str:
    """The closing line of `tom eval`, and the best wall time of `EVAL_RUNS` runs (other work on
    a shared machine only ever adds to a wall time)."""
    command = [sys.executable, "-m", "tomcli", "eval", format_name, str(path)]
    walls = []
    for _ in range(EVAL_RUNS):
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True, cwd=tree, timeout=TIMEOUT)
        walls.append(time.perf_counter() - start)
    return f"{done.stdout.strip().splitlines()[-1]}, {min(walls):.2f} s wall"


def extracted(commit: str, into: Path) -> Path:
    archive = subprocess.run(["git", "archive", commit], cwd=ROOT, capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    return into


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    parser = argparse.ArgumentParser()
    parser.add_argument("--against", default=AGAINST)
    parser.add_argument("--tree", type=Path)
    parser.add_argument("--story")
    add_markdown_option(parser)
    arguments = parser.parse_args()
    if arguments.story:  # the child process
        sys.path.insert(0, str(arguments.tree))
        print(json.dumps(tell_story(arguments.story)))
        return
    with markdown_output(arguments.markdown):
        report(arguments)


def report(arguments: argparse.Namespace) -> None:
    with tempfile.TemporaryDirectory() as temporary:
        old = extracted(arguments.against, Path(temporary))
        print(f"{'':<18} {'this tree: worlds, CPU, peak':<66} {arguments.against}: worlds, CPU, peak")
        for name in STORIES:
            print(f"{name:<18} {run_story(ROOT, name):<66} {run_story(old, name)}", flush=True)
        for format_name, path in (("hitom", HITOM), ("tomi", TOMI)):
            if path.exists():
                here, before = (run_eval(tree, format_name, path) for tree in (ROOT, old))
                print(f"{f'tom eval {format_name}':<18} {here:<66} {before}")


if __name__ == "__main__":
    main()
