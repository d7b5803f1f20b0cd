"""Start-up of `tom run` on a ten-line story, above a bare `python -c pass` (the aim: at most 0.15 s).

Beside them, importing the command-line and parsing packages alone (`click`, `typer`, `lark`) shows
how much of the start-up is theirs before tomcli reads its grammar or the story.

The tree is installed as users get it, `pip install .` (not editable) into a virtual environment of
its own, where Python is free to write bytecode; `--against DIR` also installs the tree in DIR (an
older or altered copy) into another.  The commands run alternately, each timed by the CPU time of
the child process: the machine is shared, so wall time says more about the neighbours than about
`tom`.

    .venv/bin/python benchmarks/startup.py [--runs 21] [--against /tmp/before]
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

TREE = Path(__file__).resolve().parent.parent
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


def cpu_seconds(argv: list[str], folder: Path) -> float:
    """The user and system time the command took, run in `folder`."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(argv, cwd=folder, check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime


def installed(tree: Path, venv: Path) -> Path:
    """The `python` of a new virtual environment with `tree` installed in it, as `pip install .` does."""
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    constraints = ["-c", str(TREE / ".ci" / "constraints.txt")]  # the same versions for every tree compared
    subprocess.run([str(python), "-m", "pip", "install", "-q", *constraints, str(tree)], check=True)
    return python


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    arguments = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    arguments.add_argument("--runs", type=int, default=21)
    arguments.add_argument("--against", type=Path, help="a directory holding another tomcli tree")
    add_markdown_option(arguments)
    options = arguments.parse_args()
    with markdown_output(options.markdown):
        report(options)


def report(options: argparse.Namespace) -> None:
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        story = folder / "story.tom"
        story.write_text(STORY, encoding="utf-8")
        python = installed(TREE, folder / "venv")
        commands = {
            "python -c pass": [str(python), "-c", "pass"],
            # What the design's own packages cost before tomcli reads a line: the floor under `tom run`.
            "import click, typer, lark": [str(python), "-c", "import click, typer, lark"],
            "tom run": [str(python.parent / "tom"), "run", str(story)],
        }
        if options.against:
            older = installed(options.against.resolve(), folder / "against")
            commands[f"tom run ({options.against})"] = [str(older.parent / "tom"), "run", str(story)]
        for argv in commands.values():  # write the bytecode, warm the file cache and Lark's grammar cache
            cpu_seconds(argv, folder)
        times: dict[str, list[float]] = {label: [] for label in commands}
        for _ in range(options.runs):
            for label, argv in commands.items():
                times[label].append(cpu_seconds(argv, folder))
    bare = statistics.median(times["python -c pass"])
    for label, taken in times.items():
        median = statistics.median(taken)
        above = median - bare
        print(f"{label:<36} median CPU {median:.3f} s, best {min(taken):.3f} s, above bare {above:+.3f} s")
    print(f"({options.runs} runs each, alternately, from a regular install)")


if __name__ == "__main__":
    main()
