"""What `Why?` costs against the answer it explains, on the scale benchmark's office.

    .venv/bin/python benchmarks/explain.py                      # 100 agents × 10^6 events
    .venv/bin/python benchmarks/explain.py --events 100000      # a smaller story

The random office of benchmarks/scale.py (agents entering and leaving, objects put, moved and
removed among five containers), told as English sentences through a `Session` (the way `tom run`
and the shell tell it, so that each explanation names the story's lines); then random questions
of depth 1-5 (`Does i1 think that … ik believes the c is in b?`), each followed by `Why?`.
Each timing is the best of three (benchmarks/scale.py's `timed`), but `first answer` and `first
Why?`, the first time each question is answered and explained, timed once (with what it reads
not yet in the processor's caches; the first `Why?` also reads the sentences back to the agents'
outings that no explanation before it reached: `tomcli.story.explain.view` keeps what it has read).
Each question's first and later explanations are compared: they must be the same.
"""

from __future__ import annotations

import argparse
import gc
import statistics
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks.scale import office_events, office_questions, timed  # noqa: E402

if TYPE_CHECKING:
    from tomcli.story.session import Session

QUESTIONS = 20  # each asked, and explained, three times


def sentence(kind: str, agent: str, obj: str, box: str) -> str:
    """One office event as the story language says it."""
    return {
        "enter": f"{agent} enters the room.",
        "leave": f"{agent} leaves the room.",
        "put": f"{agent} puts the {obj} in {box}.",
        "move": f"{agent} moves the {obj} to {box}.",
        "remove": f"{agent} takes the {obj} out of {{box}}.",
    }[kind]


def question(believers: tuple[str, ...], obj: str, box: str) -> str:
    """`Does i1 think that … ik believes the c is in b?`: always a belief about a place, so `Why?` has one."""
    first, *others = believers
    nested = "".join(f" that {agent} believes" for agent in others)
    return f"Does {first} think{nested} the {obj} is in {box}?"


def office_session(agents: int, events: int) -> Session:
    """The random office told line by line, as `tom run` would tell its file."""
    from tomcli.story.session import Session

    session = Session("<office>")
    inside: dict[str, str] = {}  # where each object is: a removal names its container
    for number, (kind, agent, obj, box) in enumerate(office_events(agents, events), 1):
        text = sentence(kind, agent, obj, box)
        if kind == "remove":
            text = text.format(box=inside.pop(obj))
        elif kind in ("put", "move"):
            inside[obj] = box
        session.feed(text, number)
    return session


def main() -> None:
    from snippet import add_markdown_option, markdown_output  # beside this script

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agents", type=int, default=100)
    parser.add_argument("--events", type=int, default=10**6)
    parser.add_argument("--questions", type=int, default=QUESTIONS)
    add_markdown_option(parser)
    arguments = parser.parse_args()
    with markdown_output(arguments.markdown):
        report(arguments)


def report(arguments: argparse.Namespace) -> None:
    from tomcli.language.parser import parse_line

    started = time.perf_counter()
    session = office_session(arguments.agents, arguments.events)
    telling = time.perf_counter() - started
    gc.collect()
    parse_line("Why?")  # the parser's cache warm, as it is for the questions (timed best of three)
    first_answering, answering, first, explaining = [], [], [], []
    for believers, obj, box in office_questions(arguments.agents)[: arguments.questions]:
        asked = question(believers, obj, box or "box 1")
        started = time.perf_counter()
        session.feed(asked)
        first_answering.append(time.perf_counter() - started)
        seconds, _ = timed(session.feed, asked)
        answering.append(seconds)
        started = time.perf_counter()
        (said,) = session.feed("Why?")
        first.append(time.perf_counter() - started)
        seconds, again = timed(session.feed, "Why?")
        explaining.append(seconds)
        if said.because != again[0].because:  # what explanations keep between them changes nothing
            raise SystemExit(f"{asked} explained twice differently: {said.say!r}, {again[0].say!r}")
    print(f"{arguments.agents} agents × {arguments.events:,} events, told in {telling:.0f} s")
    print(f"{'':12}{'median ms':>10}{'mean ms':>10}{'worst ms':>10}")
    rows = (
        ("first answer", first_answering),
        ("answer", answering),
        ("first Why?", first),
        ("Why?", explaining),
    )
    for name, seconds in rows:
        typical, mean, worst = (1000 * f(seconds) for f in (statistics.median, statistics.fmean, max))
        print(f"{name:12}{typical:>10.3f}{mean:>10.3f}{worst:>10.3f}")
    answer, first_answer = statistics.median(answering), statistics.median(first_answering)
    print(
        f"Why? costs {statistics.median(explaining) / answer:.1f} × the answer (medians); the first time, "
        f"{statistics.median(first) / first_answer:.1f} × the answer's first time "
        f"({statistics.median(first) / answer:.1f} × the answer)"
    )


if __name__ == "__main__":
    main()
