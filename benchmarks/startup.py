"""Start-up of `tom run` on a ten-line story, above a bare `python -c pass` (issue 14: at most 0.15 s).

All run with `PYTHONDONTWRITEBYTECODE=1`, where Python keeps no bytecode of tomcli's own modules and
`tom` keeps it in its cache directory instead (`tomcli/bytecode.py`): `tom run` is timed with that
cache warm, cold (emptied before each run, as at the first run after a change) and turned off.  They
run alternately in the same run, with a cache directory of their own, and each is timed by the CPU
time of the child process: the machine is shared, so wall time says more about the neighbours than
about `tom`.  `--against DIR` also runs the `tomcli` package found in DIR (a copy of an older tree).

    .venv/bin/python benchmarks/startup.py [--runs 21] [--against /tmp/before]
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

STORY = """Sally and Anne are in the room.
The marble is in the basket.
Sally leaves.
Anne moves the marble to the box.
Sally enters.
Anne leaves.
Anne enters.
Sally leaves.
Sally enters.
Where does Sally believe the marble is? => basket
"""


def cpu_seconds(argv: list[str], env: dict[str, str], folder: str) -> float:
    """The user and system time the command took, run in `folder` (so that `PYTHONPATH` decides)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(argv, env=env, cwd=folder, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    arguments = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    arguments.add_argument("--runs", type=int, default=21)
    arguments.add_argument("--against", type=Path, help="a directory holding another tomcli package")
    add_markdown_option(arguments)
    options = arguments.parse_args()
    with markdown_output(options.markdown):
        report(options)


def report(options: argparse.Namespace) -> None:
    with tempfile.TemporaryDirectory() as folder:
        env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1", "XDG_CACHE_HOME": str(Path(folder, "cache"))}
        env.pop("TOM_NO_BYTECODE_CACHE", None)
        bytecode = Path(folder, "cache", "tomcli", "bytecode")
        story = Path(folder, "story.tom")
        story.write_text(STORY, encoding="utf-8")
        tom = [sys.executable, "-m", "tomcli", "run", str(story)]
        commands = {  # label: (command, environment, whether the bytecode cache is emptied first)
            "python -c pass": ([sys.executable, "-c", "pass"], env, False),
            "tom run, bytecode cache warm": (tom, env, False),
            "tom run, bytecode cache cold": (tom, env, True),
            "tom run, bytecode cache off": (tom, {**env, "TOM_NO_BYTECODE_CACHE": "1"}, False),
        }
        if options.against:
            older = {**env, "PYTHONPATH": str(options.against.resolve())}
            commands[f"tom run ({options.against})"] = (tom, older, False)
        for argv, environment, _ in commands.values():  # warm the file cache and Lark's grammar cache
            cpu_seconds(argv, environment, folder)
        times: dict[str, list[float]] = {label: [] for label in commands}
        for _ in range(options.runs):
            for label, (argv, environment, cold) in commands.items():
                if cold:
                    shutil.rmtree(bytecode, ignore_errors=True)
                times[label].append(cpu_seconds(argv, environment, folder))
    bare = statistics.median(times["python -c pass"])
    for label, taken in times.items():
        median = statistics.median(taken)
        above = median - bare
        print(f"{label:<36} median CPU {median:.3f} s, best {min(taken):.3f} s, above bare {above:+.3f} s")
    print(f"({options.runs} runs each, alternately, PYTHONDONTWRITEBYTECODE=1)")


if __name__ == "__main__":
    main()
