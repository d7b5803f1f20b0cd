"""Reading benchmark files for `tom eval`: every file's outcomes, an unreadable file reported while
the others are read on, and refusals shown only the first few times."""

from __future__ import annotations

import io
import json

from tests.support.benchmark_files import NUMBERED, QUESTION
from tests.support.outcomes import outcome
from tomcli.interfaces.evaluate.disagreements import Disagreements
from tomcli.interfaces.evaluate.evaluator import Evaluator
from tomcli.interfaces.evaluate.files import SHOWN_REFUSALS, score_files, show_refusal
from tomcli.interfaces.formats import formats


def records(tmp_path, *golds: str):
    path = tmp_path / f"{len(list(tmp_path.iterdir()))}.jsonl"
    path.write_text(
        "".join(json.dumps({"story": NUMBERED, "question": QUESTION, "answer": g}) + "\n" for g in golds)
    )
    return str(path)


def test_every_file_is_scored_and_an_unreadable_one_is_reported(tmp_path, capsys):
    files = [records(tmp_path, "box", "basket"), str(tmp_path / "absent.jsonl"), records(tmp_path, "box")]
    out = io.StringIO()
    outcomes, unreadable = score_files(
        formats()["jsonl"], files, Evaluator(open_containers=True), 1, False, Disagreements(out, True)
    )
    assert [o.passed for o in outcomes] == [True, False, True]
    assert unreadable == [files[1]]
    assert "absent.jsonl" in capsys.readouterr().err
    assert out.getvalue().count("=> basket") == 1  # the one disagreement, written


def test_json_out_prints_one_record_per_outcome(tmp_path, capsys):
    files = [records(tmp_path, "box", "basket")]
    score_files(formats()["jsonl"], files, Evaluator(open_containers=True), 1, True, None)
    printed = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [record["passed"] for record in printed] == [True, False]


def test_only_the_first_few_distinct_refusals_are_shown(capsys):
    shown: set[str] = set()
    for word in ["glorp", "glorp", *(f"zog{n}" for n in range(SHOWN_REFUSALS + 2))]:
        show_refusal(outcome("box", f"Where does Amelia {word} the apple?"), shown)
    show_refusal(outcome("box"), shown)  # an answer, not a refusal
    assert len(shown) == SHOWN_REFUSALS + 3
    assert capsys.readouterr().err.count("error: unexpected word") == SHOWN_REFUSALS
