"""How fast bisimulation contraction (tomcli/logic/bisimulation.py) minimises large models.

    .venv/bin/python benchmarks/contraction.py

Two families, sizes 1 000 to 100 000 worlds: a binary belief tree whose leaves differ
(many refinement rounds, a few dozen blocks survive), and the union of many copies of a
small story model (one round, everything collapses onto the copy).  Prints worlds before
and after, and the time contraction took.
"""

from __future__ import annotations

import argparse
import time

from tomcli.logic.bisimulation import contract
from tomcli.logic.formulas import in_atom
from tomcli.logic.models import EpistemicModel, EpistemicState

BOX_1, BOX_2 = in_atom("red cube", "box 1"), in_atom("red cube", "box 2")


def belief_tree(size: int) -> EpistemicState:
    """A considers two worlds from each world (2w+1, 2w+2); only the last world differs."""
    last = size - 1
    a = {(w, min(2 * w + k, last)) for w in range(size) for k in (1, 2)}
    b = {(w, w) for w in range(size)}
    labels = {w: frozenset({BOX_2 if w == last else BOX_1}) for w in range(size)}
    return state_of(size, a, b, labels)


def repeated_copies(size: int) -> EpistemicState:
    """Figure 3's s4 (w_l -A-> w_r) copied size/2 times, every copy's w_l reachable from world 0."""
    pairs = size // 2
    a = {(2 * i, 2 * i + 1) for i in range(pairs)} | {(2 * i + 1, 2 * i + 1) for i in range(pairs)}
    b = {(2 * i, 2 * ((i + 1) % pairs)) for i in range(pairs)} | {(w, w) for w in range(1, 2 * pairs, 2)}
    labels = {w: frozenset({BOX_2 if w % 2 == 0 else BOX_1}) for w in range(2 * pairs)}
    return state_of(2 * pairs, a, b, labels)


def state_of(size: int, a: set, b: set, labels: dict) -> EpistemicState:
    model = EpistemicModel(tuple(range(size)), {"A": frozenset(a), "B": frozenset(b)}, labels)
    return EpistemicState(model, 0)


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_markdown_option(parser)
    with markdown_output(parser.parse_args().markdown):
        print_table()


def print_table() -> None:
    print(f"{'model':<16} {'worlds':>8} {'after':>6} {'seconds':>8}")
    for family in (belief_tree, repeated_copies):
        for size in (1_000, 10_000, 100_000):
            state = family(size)
            started = time.perf_counter()
            contraction = contract(state)
            elapsed = time.perf_counter() - started
            before, after = contraction.original_size, contraction.size
            print(f"{family.__name__:<16} {before:>8} {after:>6} {elapsed:>8.3f}")


if __name__ == "__main__":
    main()
