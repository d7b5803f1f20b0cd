"""`tom eval FORMAT FILE...`: answer every question of a benchmark file, score it against
the gold labels, per question type.

The formats (`tomi`, `jsonl`, …) are readers registered in `tomcli.interfaces.formats`;
that package's docstring says how to add one.  A story read once answers all of its
questions (ToMi repeats each story for six question types).
"""

from __future__ import annotations

import sys
from collections import Counter
from contextlib import nullcontext
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, NoReturn, TextIO

import typer

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, Format
from tomcli.interfaces.options import Containers
from tomcli.language.vocabulary import answer
from tomcli.story.render import as_json

if TYPE_CHECKING:
    from tomcli.story.session import Session

Value = bool | tuple  # an answer's value: yes/no, or names


@dataclass(frozen=True)
class Outcome:
    """A benchmark question answered, or the reason it could not be."""

    example: Example
    answer: Value | None  # None when the story or question could not be read
    say: str
    passed: bool
    error: str | None = None

    def to_json(self) -> dict:
        e = self.example
        record = {
            "file": e.source,
            "line": e.line,
            "index": e.index,
            "type": e.question_type,
            "question": e.question,
            "gold": e.gold,
            "answer": None if self.answer is None else as_json(self.answer),
            "say": self.say,
            "passed": self.passed,
        }
        if self.error:
            record["error"] = self.error
        return record


def gold_expected(gold: str) -> bool | tuple[tuple[str, ...], ...]:
    """A gold label read as an expectation (`=> …`): yes/no, nowhere, or names."""
    meaning = answer(gold.strip())
    if meaning is not None:
        return meaning
    return tuple((name.strip(),) for name in gold.split(",") if name.strip())


class Evaluator:
    """Answers examples, reading each distinct story once."""

    def __init__(self, open_containers: bool) -> None:
        self.open_containers = open_containers
        self._stories: dict[tuple, Session | TomError] = {}  # a story's session, or why it stopped

    def outcome(self, example: Example) -> Outcome:
        from tomcli.story.session import matches

        session = self._session(example)
        if isinstance(session, TomError):
            return Outcome(example, None, "", False, session.render())
        try:
            replies = session.feed(example.question, example.line)
        except TomError as error:
            return Outcome(example, None, "", False, error.render())
        if len(replies) != 1:
            return Outcome(example, None, "", False, f"{example.source}:{example.line}: not one question")
        answer = replies[0].answer
        return Outcome(example, answer.value, answer.say, matches(answer.value, gold_expected(example.gold)))

    def _session(self, example: Example) -> Session | TomError:
        from tomcli.story.session import Session

        key = (example.source, example.story)
        if key not in self._stories:
            if len(self._stories) > 64:
                self._stories.clear()
            session = Session(example.source, open_containers=self.open_containers)
            try:
                for number, text in example.story:
                    session.feed(text, number)
                self._stories[key] = session
            except TomError as error:
                self._stories[key] = error
        return self._stories[key]


def summary(outcomes: list[Outcome]) -> list[str]:
    """Accuracy per question type, the total, and the closing `N passed, N failed`."""
    total: Counter[str] = Counter()
    passed: Counter[str] = Counter()
    for o in outcomes:
        kind = o.example.question_type
        total[kind] += 1
        passed[kind] += o.passed
    width = max([len("question type"), *map(len, total)])
    lines = [f"{'question type':<{width}}  {'passed':>7}  {'total':>7}  accuracy"]
    for kind in sorted(total):
        lines.append(_row(kind, passed[kind], total[kind], width))
    ok, count = sum(passed.values()), sum(total.values())
    lines.append(_row("total", ok, count, width))
    lines.append(f"{ok} passed, {count - ok} failed")
    return lines


def _row(kind: str, passed: int, total: int, width: int) -> str:
    accuracy = f"{100 * passed / total:.1f}%" if total else "-"
    return f"{kind:<{width}}  {passed:>7}  {total:>7}  {accuracy:>8}"


def write_disagreement(out: TextIO, o: Outcome) -> None:
    """The whole story and the question, as story-language lines a person can check."""
    e = o.example
    out.write(f"# {e.source}:{e.line}  question {e.index}  {e.question_type}\n")
    for _, text in e.story:
        out.write(f"{text}\n")
    got = o.error.splitlines()[0] if o.error else o.say
    out.write(f"{e.question} => {e.gold}   # tom: {got}\n\n")


def evaluate(
    format_name: Annotated[
        str, typer.Argument(metavar="FORMAT", help="tomi, jsonl (or a format added later).")
    ],
    files: Annotated[list[str], typer.Argument(help="Benchmark files in that format.")],
    json_out: Annotated[
        bool, typer.Option("--json", help="One JSON object per question on stdout (summary on stderr).")
    ] = False,
    disagreements: Annotated[
        Path | None,
        typer.Option("--disagreements", help="Write each disagreement, with its whole story, here."),
    ] = None,
    containers: Annotated[
        Containers | None,
        typer.Option("--containers", help="Override the format's default (the benchmarks assume open)."),
    ] = None,
) -> None:
    """Answer every question of a benchmark file and score the answers against its gold labels."""
    from tomcli.interfaces.formats import formats

    known = formats()
    if format_name not in known:
        _usage(f"unknown format '{format_name}'; known: {', '.join(sorted(known))}")
    chosen = known[format_name]
    open_containers = chosen.open_containers if containers is None else containers is Containers.open
    try:
        out = open(disagreements, "w", encoding="utf-8") if disagreements else nullcontext()  # noqa: SIM115
    except OSError as error:
        _usage(f"cannot write '{disagreements}': {error.strerror}")
    with out as handle:
        outcomes, readable = _score(chosen, files, Evaluator(open_containers), json_out, handle)
    print("\n".join(summary(outcomes)), file=sys.stderr if json_out else sys.stdout)
    raise typer.Exit(0 if readable and all(o.passed for o in outcomes) else 1)


def _score(
    chosen: Format, files: list[str], evaluator: Evaluator, json_out: bool, out: TextIO | None
) -> tuple[list[Outcome], bool]:
    """Every file's outcomes, printed or written as asked; False if some file was unreadable."""
    import json

    from tomcli.interfaces.stories import report

    outcomes: list[Outcome] = []
    readable = True
    for path in files:
        try:
            for example in chosen.read(path):
                outcome = evaluator.outcome(example)
                outcomes.append(outcome)
                if json_out:
                    print(json.dumps(outcome.to_json(), ensure_ascii=False))
                if out is not None and not outcome.passed:
                    write_disagreement(out, outcome)
        except TomError as error:
            report(error)
            readable = False
    return outcomes, readable


def _usage(message: str) -> NoReturn:
    print(f"error: {message}", file=sys.stderr)
    raise typer.Exit(2)
