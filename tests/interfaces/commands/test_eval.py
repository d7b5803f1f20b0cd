"""`tom eval`: the summary, JSON records, refusals, disagreements and the output files."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from tomcli.interfaces.formats import formats

TOMI = formats()["tomi"]
runner = CliRunner()

# ---------------------------------------------------------------- the command


def test_eval_prints_accuracy_per_type_and_the_closing_line(tomi_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file)])
    lines = result.output.splitlines()
    assert result.exit_code == 1  # one disagreement
    assert any(line.split() == ["second_order_0_no_tom", "0", "1", "0.0%"] for line in lines)
    assert lines[-1] == "3 passed, 1 failed"


def test_eval_json_and_disagreements(tomi_file, tmp_path, tom_app):
    report = tmp_path / "disagreements.txt"
    result = runner.invoke(
        tom_app, ["eval", "tomi", str(tomi_file), "--json", "--disagreements", str(report)]
    )
    records = [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]
    assert len(records) == 4
    assert records[2] == {
        "file": str(tomi_file),
        "line": 16,
        "index": 3,
        "type": "second_order_0_no_tom",
        "question": "Where does Ava think that Ben searches for the lime?",
        "gold": "green_bin",
        "answer": ["red_box"],
        "say": "Ava believes Ben will look for the lime in the red_box.",
        "passed": False,
    }
    written = report.read_text()
    assert written == (
        f"# {tomi_file}:16  question 3  second_order_0_no_tom\n"
        "The containers are open.\nAgents trust everyone.\n"  # the settings it was scored under
        "Ava entered the garage.\nBen entered the garage.\nThe lime is in the red_box.\n"
        "Ben exited the garage.\nAva moved the lime to the green_bin.\nAva exited the garage.\n"
        "Ben entered the garage.\n"
        "Where does Ava think that Ben searches for the lime? => green_bin   # tom: Ava believes"
        " Ben will look for the lime in the red_box.\n"
        "# why: Ava and Ben both saw that the lime was in the red_box (line 11). Ben did not see Ava"
        " move the lime to the green_bin (line 13): Ben had left the garage (line 12). Ava did not see"
        " Ben come in and see inside the red_box (line 15): Ava had left the garage (line 14).\n"
    )
    assert "Mia" not in written  # only the disagreeing story


def test_closed_containers_change_the_answers(tomi_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), "--containers", "closed"])
    assert result.output.splitlines()[-1] == "3 passed, 1 failed"


def test_an_unknown_format_is_a_usage_error(tomi_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "babi", str(tomi_file)])
    assert result.exit_code == 2 and "unknown format 'babi'" in result.output


def test_refusals_are_counted_apart_shown_and_summed_up_by_shape(tomi_file, refused_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), str(refused_file)])
    lines = result.stdout.splitlines()
    assert result.exit_code == 1
    assert lines[0].split() == ["question", "type", "passed", "refused", "total", "accuracy"]
    assert lines[lines.index("refused sentences, by shape:") - 1].split() == ["total", "3", "4", "8", "37.5%"]
    assert lines[-4:] == [
        "refused sentences, by shape:",
        '      2 × "<Agent> hung out in the <room>."',  # one per story, however many questions it has
        '      1 × "Where is the <object> hiding?"',
        "3 passed, 1 failed, 4 refused",
    ]
    errors = [line for line in result.stderr.splitlines() if ": error: " in line]
    assert errors == [
        f"{refused_file}:3:5: error: unexpected word 'hung'",
        f"{refused_file}:7:5: error: unexpected word 'hung'",
        f"{refused_file}:11:14: error: no object or container called 'lime hiding' in the story",
    ]


def test_only_the_first_few_refusals_are_shown(tmp_path, tom_app):
    path = tmp_path / "many.txt"
    path.write_text(
        "".join(f"1 Ava entered the garage.\n2 Ava sat down {n}.\n3 Is Ava here?\tyes\t1\n" for n in range(8))
    )
    result = runner.invoke(tom_app, ["eval", "tomi", str(path)])
    assert sum(": error: " in line for line in result.stderr.splitlines()) == 5
    assert result.stderr.splitlines()[-1] == "… 3 more refusals not shown (--json lists them all)"
    assert result.stdout.splitlines()[-1] == "0 passed, 0 failed, 8 refused"


def test_json_records_carry_the_refusal_with_its_column(refused_file, tom_app):
    result = runner.invoke(tom_app, ["eval", "tomi", str(refused_file), "--json"])
    records = [json.loads(line) for line in result.stdout.splitlines()]
    assert [(r["error_line"], r["error_column"]) for r in records] == [(3, 5), (3, 5), (7, 5), (11, 14)]
    assert records[0]["error"].startswith(f"{refused_file}:3:5: error: unexpected word 'hung'")
    assert records[0]["passed"] is False and records[0]["answer"] is None
    assert result.stderr.splitlines()[-1] == "0 passed, 0 failed, 4 refused"  # the summary on stderr


def test_the_summary_as_json(tomi_file, refused_file, tmp_path, tom_app):
    out = tmp_path / "summary.json"
    runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), str(refused_file), "--summary-json", str(out)])
    written = json.loads(out.read_text())
    assert written["types"]["second_order_0_no_tom"] == {"passed": 0, "failed": 1, "refused": 0, "total": 1}
    assert written["types"]["reality"] == {"passed": 1, "failed": 0, "refused": 2, "total": 3}
    assert written["total"] == {"passed": 3, "failed": 1, "refused": 4, "total": 8}
    assert written["refused_shapes"] == {
        "<Agent> hung out in the <room>.": 2,
        "Where is the <object> hiding?": 1,
    }
    assert written["unreadable_files"] == []


def test_an_unreadable_file_is_reported_and_the_others_are_read(tomi_file, tmp_path, tom_app):
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"1 Jack\xff entered the hallway.\n")
    result = runner.invoke(tom_app, ["eval", "tomi", str(bad), str(tomi_file)])
    assert result.exit_code == 1 and f"{bad}:1:7: error: the file is not valid UTF-8" in result.stderr
    assert result.stdout.splitlines()[-1] == "3 passed, 1 failed"


def test_a_bad_record_is_refused_and_the_rest_of_its_file_is_read(tomi_file, tmp_path, tom_app):
    bad = tmp_path / "bad.txt"
    bad.write_text("Jack entered the hallway.\n" + tomi_file.read_text())
    result = runner.invoke(tom_app, ["eval", "tomi", str(bad), "--json"])
    assert result.exit_code == 1 and f"{bad}:1:1: error: a bAbI line starts with its number" in result.stderr
    records = [json.loads(line) for line in result.stdout.splitlines()]
    assert [r["passed"] for r in records] == [False, True, True, False, True]
    assert records[0]["type"] == "unreadable" and records[0]["error_line"] == 1
    assert result.stderr.rstrip().endswith("3 passed, 1 failed, 1 refused")
    deep = tmp_path / "deep.jsonl"
    good = {"story": "Ava entered the garage. The lime is in the red_box.", "question": "Where is the lime?"}
    deep.write_text("[" * 30_000 + "]" * 30_000 + "\n" + json.dumps({**good, "answer": "red_box"}) + "\n")
    result = runner.invoke(tom_app, ["eval", "jsonl", str(deep)])
    assert result.exit_code == 1 and "not JSON: nested too deeply" in result.stderr
    assert "Traceback" not in result.output
    assert result.stdout.splitlines()[-1] == "1 passed, 0 failed, 1 refused"


# ---------------------------------------------------------------- disagreements replayed, outputs


def test_disagreements_are_stories_that_check_replays_failing_as_reported(
    tomi_file, refused_file, tmp_path, tom_app
):
    """Each disagreement is a story of its own, with its settings: `tom check` fails each one
    exactly as `tom eval` reported it (a wrong answer as the same answer, a refusal as the same error)."""
    report = tmp_path / "disagreements.tom"
    evaluated = runner.invoke(
        tom_app, ["eval", "tomi", str(tomi_file), str(refused_file), "--disagreements", str(report)]
    )
    written = report.read_text()
    assert written.count("\n---\n") == 4  # five blocks
    checked = runner.invoke(
        tom_app, ["check", str(report)]
    )  # closed containers by default: the file says open
    assert checked.exit_code == 1 and checked.stdout.splitlines()[-1] == "0 passed, 5 failed"
    reported = re.findall(r"# tom: (.*)", written)
    got = re.findall(r"^  got:      .* \((.*)\)$", checked.stdout, re.MULTILINE)
    assert got == [reported[0]] == ["Ava believes Ben will look for the lime in the red_box."]
    refused = [line for line in checked.stderr.splitlines() if ": error: " in line]
    assert [line.split(": error: ")[1] for line in refused] == [r.split(": error: ")[1] for r in reported[1:]]
    assert evaluated.stdout.splitlines()[-1] == "3 passed, 1 failed, 4 refused"


@pytest.mark.parametrize("option", ["--disagreements", "--summary-json"])
def test_an_output_that_is_an_input_is_refused_before_anything_is_written(tomi_file, option, tom_app):
    before = tomi_file.read_text()
    same_file = str(tomi_file.parent / "." / tomi_file.name)
    result = runner.invoke(tom_app, ["eval", "tomi", str(tomi_file), option, same_file])
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr == f"error: {option} '{same_file}' is also an input; writing it would destroy it\n"
    assert tomi_file.read_text() == before


def test_an_output_in_a_missing_folder_is_a_usage_error(tomi_file, tmp_path, tom_app):
    result = runner.invoke(
        tom_app, ["eval", "tomi", str(tomi_file), "--summary-json", str(tmp_path / "no" / "s.json")]
    )
    assert result.exit_code == 2 and "cannot write --summary-json" in result.stderr
    assert "No such file or directory" in result.stderr


def test_a_reader_that_stops_reading_costs_no_output_file(tomi_file, tmp_path):
    """`tom eval … --json --summary-json s.json --disagreements d.tom | head -2` wrote neither file."""
    summary, disagreements = tmp_path / "s.json", tmp_path / "d.tom"
    arguments = ["eval", "tomi", str(tomi_file), "--summary-json", str(summary), "--disagreements"]
    for json_out in (["--json"], []):
        summary.unlink(missing_ok=True)
        disagreements.unlink(missing_ok=True)
        command = [sys.executable, "-m", "tomcli", *arguments, str(disagreements), *json_out]
        with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE) as process:
            assert process.stdout is not None and process.stderr is not None
            process.stdout.close()  # the reader is gone before the first record
            errors = process.stderr.read().decode()
        assert "Broken pipe" not in errors and "Traceback" not in errors
        assert json.loads(summary.read_text())["total"] and disagreements.read_text().startswith("#")
