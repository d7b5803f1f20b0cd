"""Answering a file's examples story by story, in worker processes when there are several stories.

Each story is read once wherever its questions stand in the file.  The workers are handed the
examples once, when they start (`ProcessPoolExecutor`'s initializer), and take batches of story
numbers; only answers travel back.  The outcomes come out in the examples' order, and the refused
shapes are added up in that order, as one process answering in order counts them.
"""

from __future__ import annotations

import os
from collections import Counter
from collections.abc import Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import TYPE_CHECKING

from tomcli.errors import TomError
from tomcli.interfaces.evaluate.evaluator import Evaluator, Outcome, Value, story_text
from tomcli.interfaces.formats import Example

if TYPE_CHECKING:
    from tomcli.story.session import Limits

BATCHES_PER_JOB = 50  # the work is dealt out in about this many batches per process

Story = list[int]  # the positions of one story's examples among all examples, in order
Counted = tuple[str, ...]  # the shapes of what was refused while answering one example
Answered = tuple[Value | None, str, bool, TomError | None, str]  # an Outcome without its example


@dataclass(frozen=True)
class Work:
    """What every worker is handed once: the setting, the examples and their stories."""

    open_containers: bool
    limits: Limits | None  # `--max-worlds`, `--timeout` (None: the defaults)
    examples: list[Example]
    stories: list[Story]


_work: Work | None = None  # in a worker process: its `Work`, from `_receive`


def answered(evaluator: Evaluator, examples: list[Example], jobs: int) -> Iterator[Outcome]:
    """The examples' outcomes, in order; the refused shapes are added to `evaluator.shapes`.  With
    `jobs` > 1 (capped at the stories and the cores), worker processes each take the next batch of
    stories, longest first, whenever they are done with one (`batches`: a few long stories at the
    end of a file then do not keep one process busy while the others wait)."""
    stories = story_groups(examples)
    processes = min(jobs, len(stories), os.cpu_count() or 1)
    if processes < 2:
        answers = (
            (story, answer_story(evaluator.open_containers, evaluator.limits, [examples[i] for i in story]))
            for story in stories
        )
        yield from in_order(answers, evaluator.shapes)
        return
    from tomcli.language.parser import parse_line

    parse_line("")  # build the parser before the workers start, not once in every one
    work = Work(evaluator.open_containers, evaluator.limits, examples, stories)
    with ProcessPoolExecutor(processes, initializer=_receive, initargs=(work,)) as pool:
        done = pool.map(_answer_batch, batches(examples, stories, processes))
        told = (story for batch in done for story in batch)
        answers = ((stories[n], _unpacked(examples, stories[n], packed)) for n, packed in told)
        yield from in_order(answers, evaluator.shapes)


def story_groups(examples: list[Example]) -> list[Story]:
    """The examples grouped by story (told on any lines), in the order of each story's first example."""
    stories: dict[tuple, Story] = {}
    for i, example in enumerate(examples):
        stories.setdefault(story_text(example), []).append(i)
    return list(stories.values())


def batches(examples: list[Example], stories: list[Story], jobs: int) -> list[list[int]]:
    """The stories' numbers, longest first, in batches that a process takes one at a time: each
    about a `BATCHES_PER_JOB`-th of a process's share of the work, so a long story goes alone and
    short ones together (fewer round trips), and the last, shortest ones even out the end."""
    costs = [_cost(examples, story) for story in stories]
    target = sum(costs) / (jobs * BATCHES_PER_JOB)
    grouped: list[list[int]] = []
    weight = target
    for n in sorted(range(len(stories)), key=lambda n: -costs[n]):
        if weight >= target:
            grouped.append([])
            weight = 0
        grouped[-1].append(n)
        weight += costs[n]
    return grouped


def _cost(examples: list[Example], story: Story) -> int:
    """How long a story takes to answer, roughly: its sentences and questions."""
    return len(examples[story[0]].story) + len(story)


def answer_story(
    open_containers: bool, limits: Limits | None, examples: list[Example]
) -> list[tuple[Outcome, Counted]]:
    """One story's examples answered in order, each with the shapes counted in answering it."""
    evaluator = Evaluator(open_containers, limits)
    answers = []
    for example in examples:
        outcome = evaluator.outcome(example)
        answers.append((outcome, tuple(evaluator.shapes.elements())))
        evaluator.shapes.clear()
    return answers


def _receive(work: Work) -> None:
    """A worker's initializer: keep the work it is handed, once."""
    global _work
    _work = work


def _answer_batch(batch: list[int]) -> list[tuple[int, list[tuple[Answered, Counted]]]]:
    """In a worker: the stories numbered in `batch`, their outcomes without their examples."""
    assert _work is not None, "a worker answers only after `_receive`"
    done = []
    for n in batch:
        examples = [_work.examples[i] for i in _work.stories[n]]
        told = answer_story(_work.open_containers, _work.limits, examples)
        done.append((n, [(_packed(outcome), shapes) for outcome, shapes in told]))
    return done


def in_order(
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
    """An outcome without its example, which the parent has."""
    return (o.answer, o.say, o.passed, o.refusal, o.because)


def _unpacked(
    examples: list[Example], story: Story, packed: list[tuple[Answered, Counted]]
) -> list[tuple[Outcome, Counted]]:
    """A story's outcomes as `_answer_batch` packed them, with their examples again."""
    return [
        (Outcome(examples[i], value, say, passed, refusal, because), shapes)
        for i, ((value, say, passed, refusal, because), shapes) in zip(story, packed, strict=True)
    ]
