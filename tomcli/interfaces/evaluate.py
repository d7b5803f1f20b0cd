"""`tom eval FORMAT FILE...`: answer every question of a benchmark file, score it against
the gold labels, per question type.

The formats (`tomi`, `jsonl`, …) are readers registered in `tomcli.interfaces.formats`;
that package's docstring says how to add one.  A story read once answers all of its
questions (ToMi repeats each story for six question types).  A story or question the
language cannot read is *refused*: counted apart from wrong answers, its first few errors
shown, and the refused sentences counted by shape at the end of the summary.
"""

from __future__ import annotations

import gc
import json
import multiprocessing
import os
import sys
from collections import Counter
from collections.abc import Iterable, Iterator
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, TextIO

import typer

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, Fields, Format
from tomcli.interfaces.options import Containers
from tomcli.interfaces.outputs import atomic_output, refuse_inputs_as_outputs, usage_error
from tomcli.interfaces.stories import STORY_BREAK, report
from tomcli.interfaces.terminal import progress, red
from tomcli.language.vocabulary import POLICY_SENTENCES, answer
from tomcli.story.render import as_json

if TYPE_CHECKING:
    from tomcli.story.session import Session

Value = bool | tuple  # an answer's value: yes/no, or names
SHOWN_REFUSALS = 5  # refusals shown with their error as they happen; `--json` has them all
SHOWN_SHAPES = 20  # shapes of refused sentences listed in the summary
BATCHES_PER_JOB = 50  # the work is dealt out in about this many batches per process


@dataclass(frozen=True)
class Outcome:
    """A benchmark question answered, or the reason it could not be (it was refused)."""

    example: Example
    answer: Value | None  # None when the story or question could not be read
    say: str
    passed: bool
    refusal: TomError | None = None
    because: str = ""  # a wrong answer's explanation (`Why?`), for `--disagreements`

    @property
    def error(self) -> str | None:
        return None if self.refusal is None else self.refusal.render()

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
        if self.refusal is not None:
            record["error"] = self.error
            record["error_line"] = self.refusal.line
            record["error_column"] = self.refusal.column
        return record


def gold_expected(gold: str) -> bool | tuple[tuple[str, ...], ...]:
    """A gold label read as an expectation (`=> …`): yes/no, nowhere, or names."""
    meaning = answer(gold.strip())
    if meaning is not None:
        return meaning
    return tuple((name.strip(),) for name in gold.split(",") if name.strip())


@dataclass
class Evaluator:
    """Answers examples, reading each distinct story once; counts the refused sentences by shape.

    A story's answers do not depend on the numbers of its lines, so a story told again on other
    lines (ToMi repeats each story for its six questions) is not read again for an answer that
    passes.  An answer that fails or is refused is given from the story read on its own lines,
    since its explanation and its error cite them."""

    open_containers: bool
    shapes: Counter[str] = field(default_factory=Counter)  # one count per refused story or question
    _stories: dict[tuple, Session | TomError] = field(default_factory=dict)  # a session, or why it stopped
    _told: dict[tuple, Session] = field(default_factory=dict)  # a session read, by its sentences' texts

    def outcome(self, example: Example) -> Outcome:
        if example.refusal is None and (example.source, example.story) not in self._stories:
            told = self._told.get(_sentences(example))
            if told is not None:
                outcome = _answer(example, told, Counter())
                if outcome.passed:
                    return outcome
        session = example.refusal or self._session(example)
        outcome = _answer(example, session, self.shapes)
        if outcome.passed or isinstance(session, TomError) or outcome.refusal is not None:
            return outcome
        return replace(outcome, because=_because(session, example))

    def _session(self, example: Example) -> Session | TomError:
        from tomcli.story.session import Session

        key = (example.source, example.story)
        if key not in self._stories:
            if len(self._stories) > 64:
                self._stories.clear()
                self._told.clear()
            session = Session(example.source, open_containers=self.open_containers)
            try:
                for number, text in example.story:
                    session.feed(text, number)
                self._stories[key] = session
                self._told.setdefault(_sentences(example), session)
            except TomError as error:
                self.shapes[_shape(error, session)] += 1
                self._stories[key] = error
        return self._stories[key]


def _answer(example: Example, session: Session | TomError, shapes: Counter[str]) -> Outcome:
    """The answer from that session, unexplained; a refused question's shape is counted in `shapes`."""
    from tomcli.story.session import matches

    if isinstance(session, TomError):
        return Outcome(example, None, "", False, session)
    try:
        replies = session.feed(example.question, example.line)
    except TomError as error:
        shapes[_shape(error, session)] += 1
        return Outcome(example, None, "", False, error)
    if len(replies) != 1:
        several = TomError(
            "not one question",
            source=example.source,
            line=example.line,
            text=example.question,
            hint="a benchmark question is one question",
        )
        return Outcome(example, None, "", False, several)
    answer = replies[0].answer
    return Outcome(example, answer.value, answer.say, matches(answer.value, gold_expected(example.gold)))


def _shape(error: TomError, session: Session) -> str:
    """The shape of the sentence refused with `error`, counted in the summary."""
    from tomcli.interfaces.shapes import refused_sentence, sentence_shape

    return sentence_shape(refused_sentence(error), session.story.world)


def _sentences(example: Example) -> tuple:
    """The example's story as its file and sentences, whatever lines they are on."""
    return (example.source, tuple(text for _, text in example.story))


def _because(session: Session, example: Example) -> str:
    """Why the question just answered got its answer (empty if it cannot be explained)."""
    try:
        (why,) = session.feed("Why?", example.line)
    except TomError:  # the answer rests on no belief about where something is (a yes/no about sight)
        return ""
    return why.say if why.because is not None and why.because.available else ""


@dataclass(frozen=True)
class Score:
    """One question type's (or the total's) counts."""

    passed: int = 0
    refused: int = 0
    total: int = 0

    @property
    def failed(self) -> int:
        return self.total - self.passed - self.refused

    def plus(self, outcome: Outcome) -> Score:
        return Score(
            self.passed + outcome.passed, self.refused + (outcome.refusal is not None), self.total + 1
        )

    def to_json(self) -> dict:
        return {"passed": self.passed, "failed": self.failed, "refused": self.refused, "total": self.total}


def scores(outcomes: list[Outcome]) -> tuple[dict[str, Score], Score]:
    """The counts per question type, in sorted order, and in all."""
    by_type: dict[str, Score] = {}
    total = Score()
    for o in outcomes:
        kind = o.example.question_type
        by_type[kind] = by_type.get(kind, Score()).plus(o)
        total = total.plus(o)
    return dict(sorted(by_type.items())), total


def summary(
    outcomes: list[Outcome], shapes: Counter[str] | None = None, stream: TextIO | None = None
) -> list[str]:
    """Accuracy per question type, the total, the refused sentences by shape (if any), and the
    closing `N passed, N failed` (`, N refused` if any); `stream` is where it goes, for colour."""
    by_type, total = scores(outcomes)
    refusals = total.refused > 0
    width = max([len("question type"), *map(len, by_type)])
    refused_column = f"  {'refused':>7}" if refusals else ""
    lines = [f"{'question type':<{width}}  {'passed':>7}{refused_column}  {'total':>7}  accuracy"]
    for kind, score in [*by_type.items(), ("total", total)]:
        accuracy = f"{100 * score.passed / score.total:.1f}%" if score.total else "-"
        refused = f"  {score.refused:>7}" if refusals else ""
        lines.append(f"{kind:<{width}}  {score.passed:>7}{refused}  {score.total:>7}  {accuracy:>8}")
    if shapes:
        lines.append("refused sentences, by shape:")
        lines.extend(f'{count:>7} × "{shape}"' for shape, count in shapes.most_common(SHOWN_SHAPES))
        if len(shapes) > SHOWN_SHAPES:
            lines.append(f"  … and {len(shapes) - SHOWN_SHAPES} more shapes (--json lists every refusal)")
    failed = red(f"{total.failed} failed", stream) if total.failed else "0 failed"
    closing = f"{total.passed} passed, {failed}"
    if refusals:
        closing += f", {red(f'{total.refused} refused', stream)}"
    return [*lines, closing]


def summary_json(outcomes: list[Outcome], shapes: Counter[str], unreadable: list[str]) -> dict:
    """`--summary-json`: the counts per question type and in all, the refused shapes, unreadable files."""
    by_type, total = scores(outcomes)
    return {
        "types": {kind: score.to_json() for kind, score in by_type.items()},
        "total": total.to_json(),
        "refused_shapes": dict(shapes.most_common()),
        "unreadable_files": unreadable,
    }


class Disagreements:
    """`--disagreements FILE`: each disagreement as a story of its own, with the settings it was
    scored under, ending `question => gold   # tom: answer`; `tom check FILE` replays them all."""

    def __init__(self, out: TextIO, open_containers: bool) -> None:
        self.out = out
        self.settings = (
            f"The containers are {'open' if open_containers else 'closed'}.",
            POLICY_SENTENCES["everyone"],  # what the evaluator assumes; the story's own sentence wins
        )
        self.written = 0

    def write(self, o: Outcome) -> None:
        e = self.out.write
        example = o.example
        if self.written:
            e(f"{STORY_BREAK}\n")
        e(f"# {example.source}:{example.line}  question {example.index}  {example.question_type}\n")
        for text in [*self.settings, *(text for _, text in example.story)]:
            e(f"{text}\n")
        got = o.error.splitlines()[0] if o.error else o.say
        e(f"{example.question} => {example.gold}   # tom: {got}\n")
        if o.because:
            e(f"# why: {o.because}\n")
        self.written += 1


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
        typer.Option(
            "--disagreements", metavar="FILE", help="Write each disagreement as a story `tom check` replays."
        ),
    ] = None,
    summary_file: Annotated[
        Path | None,
        typer.Option("--summary-json", metavar="FILE", help="Write the counts per question type as JSON."),
    ] = None,
    containers: Annotated[
        Containers | None,
        typer.Option("--containers", help="Override the format's default (the benchmarks assume open)."),
    ] = None,
    story_field: Annotated[
        str, typer.Option("--story-field", "--story-column", help="The story's JSON field or CSV column.")
    ] = Fields.story,
    question_field: Annotated[
        str, typer.Option("--question-field", "--question-column", help="The question's field or column.")
    ] = Fields.question,
    answer_field: Annotated[
        str, typer.Option("--answer-field", "--answer-column", help="The gold answer's field or column.")
    ] = Fields.answer,
    type_field: Annotated[
        str, typer.Option("--type-field", "--type-column", help="The question type's field or column.")
    ] = Fields.question_type,
    jobs: Annotated[
        int | None,
        typer.Option("--jobs", "-j", min=1, help="Processes that answer at once (default: one per core)."),
    ] = None,
) -> None:
    """Answer every question of a benchmark file and score the answers against its gold labels."""
    from tomcli.interfaces.formats import formats

    known = formats()
    if format_name not in known:
        usage_error(f"unknown format '{format_name}'; known: {', '.join(sorted(known))}")
    refuse_inputs_as_outputs({"--disagreements": disagreements, "--summary-json": summary_file}, files)
    chosen = replace(known[format_name], fields=Fields(story_field, question_field, answer_field, type_field))
    open_containers = chosen.open_containers if containers is None else containers is Containers.open
    evaluator = Evaluator(open_containers)
    with ExitStack() as outputs:
        written = (
            Disagreements(
                outputs.enter_context(atomic_output(disagreements, "--disagreements")), open_containers
            )
            if disagreements
            else None
        )
        summary_out = (
            outputs.enter_context(atomic_output(summary_file, "--summary-json")) if summary_file else None
        )
        processes = jobs or os.cpu_count() or 1
        outcomes, unreadable = _score(chosen, files, evaluator, processes, json_out, written)
        stream = sys.stderr if json_out else sys.stdout
        print("\n".join(summary(outcomes, evaluator.shapes, stream)), file=stream)
        if summary_out is not None:
            json.dump(
                summary_json(outcomes, evaluator.shapes, unreadable),
                summary_out,
                ensure_ascii=False,
                indent=2,
            )
            summary_out.write("\n")
    raise typer.Exit(0 if not unreadable and all(o.passed for o in outcomes) else 1)


def _score(
    chosen: Format,
    files: list[str],
    evaluator: Evaluator,
    jobs: int,
    json_out: bool,
    written: Disagreements | None,
) -> tuple[list[Outcome], list[str]]:
    """Every file's outcomes, printed or written as asked, the first few refusals shown; and the
    files that could not be read (each reported, the others read on)."""
    outcomes: list[Outcome] = []
    unreadable: list[str] = []
    shown: set[str] = set()
    with progress("answering", None) as advance:
        for path in files:
            examples: list[Example] = []
            unread: TomError | None = None
            try:
                examples.extend(chosen.read(path))
            except TomError as error:
                unreadable.append(path)
                unread = error
            for outcome in answered(evaluator, examples, jobs):
                outcomes.append(outcome)
                _show_refusal(outcome, shown)
                if json_out:
                    print(json.dumps(outcome.to_json(), ensure_ascii=False))
                if written is not None and not outcome.passed:
                    written.write(outcome)
                advance()
            if unread is not None:
                report(unread)
    if len(shown) > SHOWN_REFUSALS:
        print(
            f"… {len(shown) - SHOWN_REFUSALS} more refusals not shown (--json lists them all)",
            file=sys.stderr,
        )
    return outcomes, unreadable


def answered(evaluator: Evaluator, examples: list[Example], jobs: int) -> Iterator[Outcome]:
    """The examples' outcomes, in order.  They are answered story by story, so that each story is
    read once wherever its questions stand in the file; with `jobs` > 1 by forked processes, each
    taking the next batch of stories, longest first, whenever it is done with one (`_batches`: a
    few long stories at the end of a file then do not keep one process busy while the others
    wait).  The refused shapes are added up in the examples' order, as one process answering in
    order counts them.  (Where processes cannot fork, one process answers.)"""
    with _fewer_collections():
        stories = _stories(examples)
        if jobs < 2 or len(stories) < 2 or "fork" not in multiprocessing.get_all_start_methods():
            answers = (
                (story, _answer_story(evaluator.open_containers, [examples[i] for i in story]))
                for story in stories
            )
            yield from _in_order(answers, evaluator.shapes)
            return
        from tomcli.language.parser import parse_line
        from tomcli.story import session  # noqa: F401  (imported once, before forking)

        parse_line("")  # build the parser before forking, not once in every process
        global _SHARED  # a forked process finds its examples here: nothing but answers is pickled
        _SHARED = (evaluator.open_containers, examples, stories)
        try:
            with multiprocessing.get_context("fork").Pool(min(jobs, len(stories))) as pool:
                batches = pool.imap_unordered(_answer_shared, _batches(examples, stories, jobs))
                told = (story for batch in batches for story in batch)
                answers = ((stories[n], _unpacked(examples, stories[n], packed)) for n, packed in told)
                yield from _in_order(answers, evaluator.shapes)
        finally:
            _SHARED = None


@contextmanager
def _fewer_collections() -> Iterator[None]:
    """Answering makes and drops many small models, and at Python's default pace the cycle
    collector takes a tenth of the time to look at them: collect less often while answering.
    What exists before is frozen (not looked at again; forked processes share it untouched)."""
    threshold = gc.get_threshold()
    gc.freeze()
    gc.set_threshold(20_000, *threshold[1:])
    try:
        yield
    finally:
        gc.set_threshold(*threshold)
        gc.unfreeze()


Story = list[int]  # the positions of one story's examples among all examples, in order
Counted = tuple[str, ...]  # the shapes of what was refused while answering one example
Answered = tuple[Value | None, str, bool, tuple[type[TomError], dict] | None, str]  # an Outcome, to pickle
_SHARED: tuple[bool, list[Example], list[Story]] | None = None


def _stories(examples: list[Example]) -> list[Story]:
    """The examples grouped by story (told on any lines), in the order of each story's first example."""
    stories: dict[tuple, Story] = {}
    for i, example in enumerate(examples):
        stories.setdefault(_sentences(example), []).append(i)
    return list(stories.values())


def _cost(examples: list[Example], story: Story) -> int:
    """How long a story takes to answer, roughly: its sentences and questions."""
    return len(examples[story[0]].story) + len(story)


def _batches(examples: list[Example], stories: list[Story], jobs: int) -> list[list[int]]:
    """The stories' numbers, longest first, in batches that a process takes one at a time: each
    about a `BATCHES_PER_JOB`-th of a process's share of the work, so a long story goes alone and
    short ones together (fewer round trips), and the last, shortest ones even out the end."""
    costs = [_cost(examples, story) for story in stories]
    target = sum(costs) / (jobs * BATCHES_PER_JOB)
    batches: list[list[int]] = []
    weight = target
    for n in sorted(range(len(stories)), key=lambda n: -costs[n]):
        if weight >= target:
            batches.append([])
            weight = 0
        batches[-1].append(n)
        weight += costs[n]
    return batches


def _answer_story(open_containers: bool, examples: list[Example]) -> list[tuple[Outcome, Counted]]:
    """One story's examples answered in order, each with the shapes counted in answering it."""
    evaluator = Evaluator(open_containers)
    answers = []
    for example in examples:
        outcome = evaluator.outcome(example)
        answers.append((outcome, tuple(evaluator.shapes.elements())))
        evaluator.shapes.clear()
    return answers


def _answer_shared(batch: list[int]) -> list[tuple[int, list[tuple[Answered, Counted]]]]:
    """In a forked process: the stories of `_SHARED` numbered in `batch`, their outcomes packed
    to travel back."""
    assert _SHARED is not None
    open_containers, examples, stories = _SHARED
    answered = []
    for n in batch:
        told = _answer_story(open_containers, [examples[i] for i in stories[n]])
        answered.append((n, [(_packed(outcome), shapes) for outcome, shapes in told]))
    return answered


def _in_order(
    answers: Iterable[tuple[Story, list[tuple[Outcome, Counted]]]], shapes: Counter[str]
) -> Iterator[Outcome]:
    """The outcomes of stories answered in any order, in the examples' order as soon as each is
    due; the shapes counted for each are added to `shapes` as it is given."""
    ready: dict[int, tuple[Outcome, Counted]] = {}
    due = 0
    for story, told in answers:
        ready.update(zip(story, told, strict=True))
        while due in ready:
            outcome, counted = ready.pop(due)
            shapes.update(counted)
            yield outcome
            due += 1


def _packed(o: Outcome) -> Answered:
    """An outcome without its example; a refusal travels as its fields (an error made by
    `dataclasses.replace` would not unpickle)."""
    refusal = None if o.refusal is None else (type(o.refusal), _fields(o.refusal))
    return (o.answer, o.say, o.passed, refusal, o.because)


def _unpacked(
    examples: list[Example], story: Story, packed: list[tuple[Answered, Counted]]
) -> list[tuple[Outcome, Counted]]:
    """A story's outcomes as `_answer_shared` packed them, with their examples again."""
    told = []
    for i, ((value, say, passed, refusal, because), shapes) in zip(story, packed, strict=True):
        error = None if refusal is None else _error(*refusal)
        told.append((Outcome(examples[i], value, say, passed, error, because), shapes))
    return told


def _fields(error: TomError) -> dict:
    return {f.name: getattr(error, f.name) for f in fields(error)}


def _error(kind: type[TomError], values: dict) -> TomError:
    return kind(**values)


def _show_refusal(outcome: Outcome, shown: set[str]) -> None:
    """The first few distinct refusals on stderr, as they come; the rest only counted."""
    error = outcome.error
    if error is None or error in shown:
        return
    shown.add(error)
    if len(shown) <= SHOWN_REFUSALS:
        print(error, file=sys.stderr)
