"""How `tom plan` does on the mA* benchmarks of EFP and deep: plan lengths and seconds per instance.

    .venv/bin/python benchmarks/planning.py [--data ../shared/data/planning] [--longest 7] [--seconds 120]
                                            [--folder CoinBox|Grapevine|SC|CC ...] [--instances GLOB]
                                            [--no-header] [--repeat N] [--kr2021]

Reads every instance of Coin in the Box, Grapevine, SC and CC (as their authors wrote them, under
`ma_star/` of the data folder; never copied into the project; `--folder` for some of them only)
whose name carries a known plan length (`…__pl_N`) of at most `--longest`, solves each in a
process of its own (so that one that runs past `--seconds` is stopped without stopping the rest),
and prints a Markdown table: the known length, the length found, whether the plan was replayed to
the goal from the initial state, the states kept, the seconds of the search and the processor
seconds of the whole `tom plan` process (on a shared machine the first counts the waits for a
core, the second does not; `--repeat N` solves each instance N times and prints the run with the
shortest search).  deep's own stored breadth-first figures (its README; hardware not
stated) are printed beside the instances they name.

With `--kr2021`, the KR 2021 planner's instances instead (`kr2021/`: Coin_Flip 1–50, MAPF 1–27 and
Block_Search, `.maepl`), each solved the same way: the worst-case length and cost of the policy
found, whether it branches, whether it was replayed on every branch, the OR nodes expanded, the
seconds and the processor seconds (the machine is shared: the second figure is the search's own),
beside that planner's own timings as the data's README stores them (its kr_2021 branch built -O3
on this machine).
"""

from __future__ import annotations

import argparse
import json
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOMAINS = ("CoinBox", "Grapevine", "SC", "CC")
# deep's stored breadth-first results: instance -> seconds (the planning data's README).
DEEP = {
    "Coin_in_the_Box__pl_7": 4.7,
    "Grapevine_3__pl_5": 3.3,
    "Grapevine_3__pl_7": 26.6,
    "Grapevine_5__pl_4": 120.0,
    "CC_3_3_3__pl_7": 46.0,
}

# The KR 2021 planner's stored timings (the planning data's README): instance -> seconds.
KR2021 = {"MAPF_10": 0.96, "MAPF_15": 12.3, "MAPF_19": 80.0, "MAPF_21": 104.0}
KR2021_COIN_FLIP = 6.5  # all 50 Coin_Flip instances, in all (the largest 0.58 s)


def instances(data: Path, longest: int, matching: str, folders: list[str] | None = None) -> list[Path]:
    """The instances of the four domains (or of `folders` among them) whose known plan is at most
    `longest` actions long (and whose name matches `matching`)."""
    found = []
    for domain in folders or DOMAINS:
        for path in sorted((data / "ma_star" / domain).rglob(f"{matching}__pl_*.txt")):
            known = re.search(r"__pl_(\d+)$", path.stem)
            if known and int(known[1]) <= longest:
                found.append(path)
    return found


def _cpu() -> float:
    """The processor seconds the finished child processes have used so far."""
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    return used.ru_utime + used.ru_stime


def solved(path: Path, seconds: float) -> dict | None:
    """`tom plan PATH --json`'s record (with `"cpu"`: the processor seconds its whole process took,
    reading and replaying included), or None if it ran past `seconds`."""
    began, cpu = time.perf_counter(), _cpu()
    try:
        done = subprocess.run(
            [sys.executable, "-m", "tomcli", "plan", "--json", str(path)],
            capture_output=True,
            text=True,
            timeout=seconds,
            cwd=ROOT,
        )
    except subprocess.TimeoutExpired:
        return None
    if not done.stdout.strip():
        return {"solved": False, "error": done.stderr.strip(), "seconds": time.perf_counter() - began}
    return {**json.loads(done.stdout), "cpu": _cpu() - cpu}


def fastest(path: Path, seconds: float, repeat: int) -> dict | None:
    """Of `repeat` runs of `solved`, the one whose search took the least time: on a shared machine
    the others count more waits for a core.  A run that is not solved is not repeated."""
    best = None
    for _ in range(repeat):
        record = solved(path, seconds)
        if record is None or not record.get("solved"):
            return record
        if best is None or record["seconds"] < best["seconds"]:
            best = record
    return best


def kr2021_instances(data: Path, matching: str) -> list[Path]:
    """Coin_Flip and MAPF, in the order of their numbers."""
    found = []
    for domain in ("Coin_Flip", "MAPF"):
        paths = (data / "kr2021" / domain).glob(f"{matching}.maepl")
        found += sorted(paths, key=lambda path: int(path.stem.rsplit("_", 1)[1]))
    return found + sorted((data / "kr2021" / "Block_Search").glob(f"{matching}.maepl"))


def kr2021_table(paths: list[Path], seconds: float, header: bool) -> None:
    """One row an instance, then the Coin_Flip instances' totals beside the planner's."""
    if header:
        columns = ["instance", "length", "cost", "branches", "replayed", "states", "seconds", "cpu s"]
        columns.append("KR 2021 planner (stored)")
        print(f"| {' | '.join(columns)} |")
        print(f"|{' --- |' * len(columns)}")
    coin_flip = [0.0, 0.0]
    for path in paths:
        record = solved(path, seconds)
        stored = f"{KR2021[path.stem]:g} s" if path.stem in KR2021 else ""
        if record is None:
            print(f"| {path.stem} | > {seconds:g} s | | | | | | | {stored} |", flush=True)
            continue
        if path.stem.startswith("Coin_Flip"):
            coin_flip[0] += record["seconds"]
            coin_flip[1] += record.get("cpu_seconds", 0.0)
        times = f"{record['seconds']:.2f} | {record.get('cpu_seconds', 0.0):.2f}"
        if not record.get("solved"):
            reason = (record.get("reason") or record.get("error", "")).split(":")[0]
            row = f"none: {reason} | | | | {record.get('explored', '')} | {times}"
        else:
            row = f"{record['length']} | {record['cost']} | {'yes' if record.get('branches') else 'no'}"
            row += f" | {'yes' if record['replayed'] else 'NO'} | {record['explored']} | {times}"
        print(f"| {path.stem} | {row} | {stored} |", flush=True)
    if coin_flip[0]:
        print(
            f"| Coin_Flip, all | | | | | | {coin_flip[0]:.2f} | {coin_flip[1]:.2f} | {KR2021_COIN_FLIP:g} s |"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data" / "planning")
    parser.add_argument("--longest", type=int, default=7, help="the longest known plan to try")
    parser.add_argument("--seconds", type=float, default=120.0, help="the time one instance may take")
    parser.add_argument("--instances", default="*", metavar="GLOB", help="only the instances named so")
    parser.add_argument(
        "--folder", action="append", choices=DOMAINS, help="only this mA* folder (again for more than one)"
    )
    parser.add_argument("--no-header", action="store_true", help="the rows only (to add to a table)")
    parser.add_argument(
        "--repeat", type=int, default=1, help="solve each mA* instance this many times, keep the fastest run"
    )
    parser.add_argument("--kr2021", action="store_true", help="the KR 2021 planner's .maepl instances")
    options = parser.parse_args()
    if options.kr2021:
        found = kr2021_instances(options.data, options.instances)
        if not found:
            sys.exit(f"no .maepl instances under {options.data / 'kr2021'}: the benchmark data is not there")
        kr2021_table(found, options.seconds, not options.no_header)
        return
    paths = instances(options.data, options.longest, options.instances, options.folder)
    if not paths:
        sys.exit(f"no mA* instances under {options.data / 'ma_star'}: the benchmark data is not there")
    if not options.no_header:
        print("| instance | known | found | replayed | states | seconds | processor s | deep (stored) |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for path in paths:
        known = path.stem.rsplit("__pl_", 1)[1]
        record = fastest(path, options.seconds, max(1, options.repeat))
        deep = f"{DEEP[path.stem]:g} s" if path.stem in DEEP else ""
        if record is None:
            print(f"| {path.stem} | {known} | > {options.seconds:g} s | | | | | {deep} |", flush=True)
        elif not record.get("solved"):
            print(
                f"| {path.stem} | {known} | none | | | {record.get('seconds', '')} | | {deep} |", flush=True
            )
        else:
            row = f"{record['length']} | {'yes' if record['replayed'] else 'NO'} | {record['explored']}"
            row += f" | {record['seconds']:.2f} | {record['cpu']:.2f}"
            print(f"| {path.stem} | {known} | {row} | {deep} |", flush=True)


if __name__ == "__main__":
    main()
