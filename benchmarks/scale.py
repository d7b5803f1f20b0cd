"""Scale benchmark: ViewEngine against the literal Definition 3, offices not tabletops.

    .venv/bin/python benchmarks/scale.py            # the full table (about 25 minutes)
    .venv/bin/python benchmarks/scale.py --quick    # small sizes only
    .venv/bin/python benchmarks/scale.py --tom-run  # only `tom run` end to end and its start-up

Random stories (fixed seed): agents entering and leaving, objects put, moved and removed
among five containers; then random questions of depth 1-5 (`Where does i1 believe that
… ik believes the c is?` as the query `B_i1 … B_ik In(c, x)`, and closed `B_i1 … B_ik In(c, b)`).
Each size runs in a fresh process so that its peak memory (ru_maxrss) is its own.  The
literal implementation of tests/support/literal_del.py runs the same story side by side, within
a time budget; where both finish, every answer is compared.  A question's latency is the
best of three timings.
Then `tom run` end to end on a 100,000-sentence story, and its start-up on ten lines.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

AGENT_COUNTS = (2, 3, 8, 12, 24, 100, 1000)
EVENT_COUNTS = (10**2, 10**3, 10**4, 10**5, 10**6)
OBJECTS = tuple(f"cube {k}" for k in range(1, 7))
CONTAINERS = tuple(f"box {k}" for k in range(1, 6))
QUESTIONS = 200
SEED = 6
PAPER_RATE = 50  # Hz: the robot's update rate in Section 6.1


# ---------------------------------------------------------------- the random office


def office_events(agents: int, events: int, seed: int = SEED) -> Iterator[tuple[str, ...]]:
    """`(kind, agent, object, container)` events of a valid story: only present agents act."""
    rng = random.Random(seed * 1_000_003 + agents)
    names = [f"P{k}" for k in range(agents)]
    inside: list[str] = []
    outside = list(names)
    where: dict[str, str] = {}
    for _ in range(events):
        roll = rng.random()
        if not inside or (roll < 0.4 and outside and (rng.random() < 0.5 or len(inside) < 2)):
            agent = outside.pop(rng.randrange(len(outside)))
            inside.append(agent)
            yield ("enter", agent, "", "")
            continue
        if roll < 0.4:
            agent = inside.pop(rng.randrange(len(inside)))
            outside.append(agent)
            yield ("leave", agent, "", "")
            continue
        actor, obj, box = rng.choice(inside), rng.choice(OBJECTS), rng.choice(CONTAINERS)
        if obj not in where:
            where[obj] = box
            yield ("put", actor, obj, box)
        elif roll < 0.85:
            where[obj] = box
            yield ("move", actor, obj, box)
        else:
            del where[obj]
            yield ("remove", actor, obj, "")


def office_questions(agents: int, seed: int = SEED) -> list[tuple[tuple[str, ...], str, str]]:
    """`(believers, object, container or "")`: depth 1-5, a where-query when no container."""
    rng = random.Random(seed + 7 * agents)
    names = [f"P{k}" for k in range(agents)]
    return [
        (
            tuple(rng.choice(names) for _ in range(rng.randint(1, 5))),
            rng.choice(OBJECTS),
            rng.choice(("", *CONTAINERS)),
        )
        for _ in range(QUESTIONS)
    ]


def question_formula(believers: tuple[str, ...], obj: str, container: str):
    from tomcli.logic.formulas import Atom, Var, believes_chain

    return believes_chain(list(believers), Atom("In", (obj, container or Var("x"))))


# ---------------------------------------------------------------- one row, in a child process


def run_fast(agents: int, events: int, _budget: float) -> dict:
    from tomcli.logic.actions import Action, Assignment, PresenceChange
    from tomcli.logic.engines.view import ViewEngine
    from tomcli.logic.formulas import Atom
    from tomcli.logic.queries import answer

    engine = ViewEngine([], [])
    present: set[str] = set()
    puts = {(o, c): frozenset({Assignment(Atom("In", (o, c)), True)}) for o in OBJECTS for c in CONTAINERS}
    removals = {o: frozenset(Assignment(Atom("In", (o, c)), False) for c in CONTAINERS) for o in OBJECTS}
    applying = 0.0
    stream = office_events(agents, events)
    while True:
        chunk = []
        for kind, agent, obj, box in stream:
            if kind in ("enter", "leave"):
                (present.add if kind == "enter" else present.discard)(agent)
                engine.add_agent(agent)
                chunk.append(PresenceChange(agent, frozenset(present)))
            elif kind == "put":
                chunk.append(Action(agent, puts[obj, box]))
            elif kind == "remove":
                chunk.append(Action(agent, removals[obj]))
            else:
                chunk += [Action(agent, removals[obj]), Action(agent, puts[obj, box])]
            if len(chunk) >= 20_000:
                break
        if not chunk:
            break
        started = time.perf_counter()
        for action in chunk:
            engine.apply(action)
        applying += time.perf_counter() - started
    for name in (f"P{k}" for k in range(agents)):
        engine.add_agent(name)
    gc.collect()  # the actions applied are garbage now; do not let their collection time a query
    constants = [*OBJECTS, *CONTAINERS]
    latencies, answers = [], []
    for believers, obj, box in office_questions(agents):
        formula = question_formula(believers, obj, box)
        seconds, found = timed(answer, engine.holds, formula, constants, engine.agents, engine.constants_at)
        latencies.append(seconds)
        answers.append(sorted(found))
    return _row(events, applying, latencies, answers)


def run_literal(agents: int, events: int, budget: float) -> dict:
    from tests.support.literal_del import LiteralStory

    resource.setrlimit(resource.RLIMIT_AS, (8 << 30, 8 << 30))
    story = LiteralStory(tuple(f"P{k}" for k in range(agents)), CONTAINERS)
    story.begin()
    applying = 0.0
    for done, (kind, agent, obj, box) in enumerate(office_events(agents, events), start=1):
        started = time.perf_counter()
        if kind in ("enter", "leave"):
            getattr(story, kind)(agent)
        elif kind == "remove":
            story.remove(agent, obj)
        else:
            getattr(story, kind)(agent, obj, box)
        applying += time.perf_counter() - started
        if applying > budget:
            return {"finished": False, "done": done, "seconds": applying}
    state = story.current()
    domain = sorted({*OBJECTS, *CONTAINERS, *story.agents})
    latencies, answers = [], []
    for believers, obj, box in office_questions(agents):
        formula = question_formula(believers, obj, box)
        seconds, found = timed(state.query, formula, domain)
        latencies.append(seconds)
        answers.append(sorted(found))
    row = _row(events, applying, latencies, answers)
    row["worlds"] = len(state.worlds)
    return row


def timed(function, *args):
    """The best of three timings of one call, and its result: a question's own cost,
    without the 4 ms time slices another process may take on a busy machine."""
    best = float("inf")
    for _ in range(3):
        started = time.perf_counter()
        result = function(*args)
        best = min(best, time.perf_counter() - started)
    return best, result


def _row(events: int, applying: float, latencies: list[float], answers: list) -> dict:
    return {
        "finished": True,
        "events_per_s": events / applying if applying else float("inf"),
        "seconds": applying,
        "mean_query_ms": 1000 * statistics.fmean(latencies),
        "worst_query_ms": 1000 * max(latencies),
        "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "answers": answers,
    }


def child(kind: str, agents: int, events: int, budget: float, timeout: float) -> dict:
    command = [sys.executable, __file__, "--row", kind, str(agents), str(events), "--budget", str(budget)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        return {"finished": False, "done": None}
    if done.returncode != 0:
        return {"finished": False, "done": None, "error": done.stderr.strip().splitlines()[-1:]}
    return json.loads(done.stdout)


# ---------------------------------------------------------------- tom run


def story_text(sentences: int, agents: int = 100) -> str:
    """A story of `sentences` events, with a belief question every 1,000 lines."""
    lines = []
    questions = office_questions(agents)
    named: set[str] = set()  # agents and objects mentioned so far
    for number, (kind, agent, obj, box) in enumerate(office_events(agents, sentences), start=1):
        named.update((agent, obj) if obj else (agent,))
        lines.append(
            {
                "enter": f"{agent} enters the room.",
                "leave": f"{agent} leaves the room.",
                "put": f"{agent} puts the {obj} in {box}.",
                "move": f"{agent} moves the {obj} to {box}.",
                "remove": f"{agent} picks up the {obj}.",
            }[kind]
        )
        if number % 1000 == 0:
            believers, obj, _ = questions[(number // 1000) % len(questions)]
            known = [b for b in believers if b in named]
            if known and obj in named:
                first, *rest = known
                chain = "".join(f" that {b} believes" for b in rest)
                lines.append(f"Where does {first} believe{chain} the {obj} is?")
    return "\n".join(lines) + "\n"


def time_tom_run(path: str, runs: int) -> list[float]:
    return time_command([str(Path(sys.executable).with_name("tom")), "run", path], runs)


def time_command(command: list[str], runs: int) -> list[float]:
    """Wall times of a command, with `PYTHONDONTWRITEBYTECODE=1` (as in CI and containers, where
    an editable install compiles its modules at every start)."""
    environment = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    walls = []
    for _ in range(runs):
        started = time.perf_counter()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL, env=environment)
        walls.append(time.perf_counter() - started)
    return walls


# ---------------------------------------------------------------- the table


def figure(value: float) -> str:
    return f"{value:,.0f}" if value >= 100 else f"{value:.3g}"


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="sizes up to 10^4 events and 100 agents")
    parser.add_argument("--budget", type=float, default=60.0, help="seconds the literal one may take")
    parser.add_argument("--runs", type=int, default=3, help="runs of fast rows and `tom run` (medians)")
    parser.add_argument("--tom-run", action="store_true", help="only the `tom run` figures (a minute)")
    parser.add_argument("--row", nargs=3, metavar=("KIND", "AGENTS", "EVENTS"), help=argparse.SUPPRESS)
    add_markdown_option(parser)
    args = parser.parse_args()
    if args.row:
        kind, agents, events = args.row[0], int(args.row[1]), int(args.row[2])
        print(json.dumps((run_fast if kind == "fast" else run_literal)(agents, events, args.budget)))
        return
    with markdown_output(args.markdown):
        report(args)


def report(args: argparse.Namespace) -> None:
    from snippet import machine  # beside this script

    if args.tom_run:
        print(f"machine: {machine()}")
        _tom_run_rows(args.runs)
        return
    agent_counts = [n for n in AGENT_COUNTS if n <= 100] if args.quick else AGENT_COUNTS
    event_counts = [e for e in EVENT_COUNTS if e <= 10**4] if args.quick else EVENT_COUNTS
    print(f"machine: {machine()}")
    print(f"literal Definition 3: {args.budget:.0f} s budget per row; {QUESTIONS} questions a row, depth 1-5")
    print()
    header = (
        f"{'agents':>6} {'events':>9} | {'events/s':>10} {'mean ms':>8} {'worst ms':>8} "
        f"{'peak MB':>7} | "
        f"{'literal ev/s':>12} {'mean ms':>8} {'worst ms':>8} {'peak MB':>7} {'worlds':>6} | "
        f"{'speed-up':>8} {'answers':>7}"
    )
    print(header)
    print("-" * len(header))
    office = None
    for agents in agent_counts:
        literal_gave_up = False
        for events in event_counts:
            runs = [child("fast", agents, events, args.budget, timeout=3600) for _ in range(args.runs)]
            fast = _median_row(runs)
            if (agents, events) == (100, 10**6):
                office = fast
            if literal_gave_up:
                literal = {"finished": False, "done": None}
            else:
                literal = child("literal", agents, events, args.budget, timeout=args.budget * 3 + 60)
                literal_gave_up = not literal["finished"]
            print(_table_line(agents, events, fast, literal), flush=True)
    print()
    if office is not None:
        print(
            f"100 agents, 1,000,000 events: {figure(office['events_per_s'])} events/s, "
            f"{office['events_per_s'] / PAPER_RATE:,.0f} times the paper's {PAPER_RATE} Hz"
        )
    _tom_run_rows(args.runs)


def _median_row(rows: list[dict]) -> dict:
    """Each figure's median over the runs (the answers are the same in every run)."""
    median = dict(rows[0])
    for key in ("events_per_s", "seconds", "mean_query_ms", "worst_query_ms", "peak_mb"):
        median[key] = statistics.median(row[key] for row in rows)
    return median


def _table_line(agents: int, events: int, fast: dict, literal: dict) -> str:
    line = (
        f"{agents:>6} {events:>9,} | {figure(fast['events_per_s']):>10} {fast['mean_query_ms']:>8.3f} "
        f"{fast['worst_query_ms']:>8.3f} {fast['peak_mb']:>7.0f} | "
    )
    if not literal["finished"]:
        done = literal.get("done")
        note = f"gave up after {done:,} events" if done else "not run (a smaller size gave up)"
        return line + f"{note:<47} |"
    speedup = fast["events_per_s"] / literal["events_per_s"]
    agree = "same" if fast["answers"] == literal["answers"] else "DIFFER"
    return line + (
        f"{figure(literal['events_per_s']):>12} {literal['mean_query_ms']:>8.3f} "
        f"{literal['worst_query_ms']:>8.3f} {literal['peak_mb']:>7.0f} {literal['worlds']:>6} | "
        f"{speedup:>7,.0f}x {agree:>7}"
    )


def _tom_run_rows(runs: int) -> None:
    with tempfile.TemporaryDirectory() as folder:
        long_story = Path(folder) / "office.tom"
        text = story_text(100_000)
        long_story.write_text(text, encoding="utf-8")
        sentences = text.count("\n")
        walls = time_tom_run(str(long_story), runs)
        wall = statistics.median(walls)
        print(
            f"tom run, {sentences:,} lines (100 agents): median {wall:.2f} s over {runs} runs "
            f"= {sentences / wall:,.0f} sentences/s (start-up included)"
        )
        short_story = Path(folder) / "ten.tom"
        short_story.write_text(story_text(10, agents=2), encoding="utf-8")
        walls = time_tom_run(str(short_story), max(runs, 10))
        bare = time_command([sys.executable, "-c", "pass"], max(runs, 10))
        print(
            f"tom run, 10 lines: start-up median {statistics.median(walls):.3f} s, "
            f"best {min(walls):.3f} s over {len(walls)} runs; "
            f"{statistics.median(walls) - statistics.median(bare):.3f} s above bare `python -c pass` (median)"
        )


if __name__ == "__main__":
    main()
