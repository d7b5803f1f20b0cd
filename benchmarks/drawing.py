"""How fast `tom draw` and the shell's `:show` are as a room fills up (tomcli/interfaces/draw/graphs.py).

    .venv/bin/python benchmarks/drawing.py

One-world stories of 10 to 100 agents all in the room (everyone sees everyone: one group),
and the same agents split over two named rooms.  Prints the seconds to replay and contract
the story, to build the DOT text, to build the `:show` table, and to lay it out with `dot`
(when Graphviz is installed).  Before pivoting and the public-presence shortcut, 24 agents
in one room took 74 s to draw.
"""

from __future__ import annotations

import argparse
import io
import shutil
import time
from collections.abc import Callable

from rich.console import Console

from tomcli.interfaces.draw.graphs import Replay, state_graph, state_table


def one_room(size: int) -> list[str]:
    names = ", ".join(f"A{i}" for i in range(size - 1)) + f" and A{size - 1}"
    return [f"{names} are in the room.", "A0 puts the red cube in box 1."]


def two_rooms(size: int) -> list[str]:
    half = size // 2
    return [
        *(f"A{i} is in the kitchen." for i in range(half)),
        *(f"A{i} is in the hall." for i in range(half, size)),
        "A0 puts the red cube in box 1.",
    ]


def seconds(work: Callable[[], object]) -> tuple[float, object]:
    started = time.perf_counter()
    result = work()
    return time.perf_counter() - started, result


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_markdown_option(parser)
    with markdown_output(parser.parse_args().markdown):
        print_table()


def print_table() -> None:
    layout = shutil.which("dot") is not None
    print(f"{'story':<10} {'agents':>6} {'replay':>8} {'dot text':>8} {':show':>8} {'layout':>8}")
    for family in (one_room, two_rooms):
        for size in (10, 24, 50, 100):
            lines = list(enumerate(family(size), start=1))
            replay_time, snapshot = seconds(lambda lines=lines: Replay.of_lines("<bench>", lines).final())
            graph_time, graph = seconds(lambda snapshot=snapshot: state_graph(snapshot))
            console = Console(file=io.StringIO(), width=400)
            table_time, _ = seconds(lambda s=snapshot, c=console: c.print(state_table(s)))
            layout_time = (
                f"{seconds(lambda graph=graph: graph.pipe(format='svg'))[0]:>8.3f}" if layout else "no dot"
            )
            print(
                f"{family.__name__:<10} {size:>6} {replay_time:>8.3f} {graph_time:>8.3f} "
                f"{table_time:>8.3f} {layout_time:>8}"
            )


if __name__ == "__main__":
    main()
