"""Answering in worker processes: every number of jobs gives what one gives, in the same order."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from tomcli.interfaces.evaluate.evaluator import Evaluator
from tomcli.interfaces.evaluate.scoring import summary
from tomcli.interfaces.formats import formats

TOMI = formats()["tomi"]
runner = CliRunner()


@pytest.mark.parametrize("options", [[], ["--json"]])
def test_every_number_of_jobs_gives_what_one_job_gives(tomi_file, refused_file, tmp_path, options, tom_app):
    files = [str(tomi_file), str(refused_file), str(tomi_file)]
    results, summaries = [], []
    for jobs in ("1", "2", "5"):
        out = tmp_path / f"summary-{jobs}.json"
        result = runner.invoke(
            tom_app, ["eval", "tomi", *files, *options, "--jobs", jobs, "--summary-json", str(out)]
        )
        results.append((result.exit_code, result.stdout, result.stderr))
        summaries.append(out.read_text())
    assert results[0][0] == 1 and "refused sentences, by shape:" in results[0][2 if options else 1]
    assert results[1:] == [results[0], results[0]]
    assert summaries[1:] == [summaries[0], summaries[0]]


def test_examples_are_answered_story_by_story_wherever_a_story_is_told(tomi_file):
    from tomcli.interfaces.evaluate.parallel import story_groups

    examples = list(TOMI.read(str(tomi_file))) * 3
    stories = story_groups(examples)
    assert sorted(i for story in stories for i in story) == list(range(len(examples)))
    assert [story[0] for story in stories] == sorted(story[0] for story in stories)
    for story in stories:
        assert len({tuple(text for _, text in examples[i].story) for i in story}) == 1
    assert len(stories) == len({e.story for e in examples}) == 2


def test_the_refused_shapes_add_up_in_file_order_for_every_number_of_jobs(tmp_path, tom_app):
    """Two shapes refused once each: their order in the summary is the order they are met in."""
    path = tmp_path / "interleaved.jsonl"
    stories = ["Ava entered the garage. Ava hung out in the garage.", "Ben entered the den."]
    records = [
        {"story": stories[1], "question": "Where is Ben?", "answer": "den"},
        {"story": stories[0], "question": "Where is Ava?", "answer": "garage"},
        {"story": stories[1], "question": "Where is Ben hiding?", "answer": "den"},
    ]  # answered story by story, Ben's question would be refused first
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    evaluator = Evaluator(open_containers=True)
    in_order = [evaluator.outcome(e) for e in formats()["jsonl"].read(str(path))]
    expected = summary(in_order, evaluator.shapes)
    first, second = evaluator.shapes  # each refused once: the summary lists them as met
    assert "hung out" in first and "hiding" in second
    for jobs in ("1", "2", "3"):
        result = runner.invoke(tom_app, ["eval", "jsonl", str(path), "--jobs", jobs])
        assert result.stdout.splitlines() == expected


def test_the_processes_are_at_most_the_stories_and_the_cores(tmp_path, monkeypatch):
    """Guards `--jobs 256`, which forked 258 processes and took 1.6 GB: the workers started are
    capped at the stories to answer and at the cores, whatever is asked."""
    from tomcli.interfaces.evaluate import parallel

    started: list[int] = []

    class Recorded(parallel.ProcessPoolExecutor):
        def __init__(self, processes: int, **kwargs) -> None:
            started.append(processes)
            super().__init__(processes, **kwargs)

    monkeypatch.setattr(parallel, "ProcessPoolExecutor", Recorded)
    monkeypatch.setattr(parallel.os, "cpu_count", lambda: 2)
    path = tmp_path / "three.jsonl"
    stories = [f"P{k} entered the den." for k in range(3)]
    path.write_text(
        "".join(json.dumps({"story": s, "question": "Where is P0?", "answer": "den"}) + "\n" for s in stories)
    )
    examples = list(formats()["jsonl"].read(str(path)))
    outcomes = list(parallel.answered(Evaluator(open_containers=True), examples, 256))
    assert len(outcomes) == 3 and started == [2]
    monkeypatch.setattr(parallel.os, "cpu_count", lambda: 64)
    assert len(list(parallel.answered(Evaluator(open_containers=True), examples, 256))) == 3
    assert started == [2, 3]
