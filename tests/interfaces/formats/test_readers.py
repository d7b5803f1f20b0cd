"""The benchmark readers: numbered story lines in every reader, field and column names of one's
own, CSV, and Hi-ToM's folder layout; and the shared benchmark files still score as before."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.support.storytelling import SHARED
from tomcli.errors import TomError
from tomcli.interfaces.evaluate.evaluator import Evaluator
from tomcli.interfaces.formats import Fields, formats, story_sentences

runner = CliRunner()
NUMBERED = "1 Mila entered the den.\n2 Amelia entered the den.\n3 The apple is in the box now.\n"
NUMBERED += "4 Amelia exited the den.\n5 Mila moved the apple to the basket."
QUESTION = "Where does Amelia think the apple is?"


def passed(name: str, path: Path, fields: Fields | None = None) -> list[bool]:
    chosen = formats()[name]
    if fields is not None:
        from dataclasses import replace

        chosen = replace(chosen, fields=fields)
    evaluator = Evaluator(open_containers=True)
    return [evaluator.outcome(example).passed for example in chosen.read(str(path))]


def test_bAbI_line_numbers_are_not_part_of_the_sentence():
    assert story_sentences(NUMBERED)[0] == "Mila entered the den."
    assert story_sentences(["1 Mila entered the den.", "", "2 Box 2 is here."]) == [
        "Mila entered the den.",
        "Box 2 is here.",
    ]
    assert story_sentences("2 boxes are here.") == ["boxes are here."]  # a number, then a word: bAbI's


@pytest.mark.parametrize("story", [NUMBERED, NUMBERED.splitlines()])
def test_numbered_json_lines_stories_are_read(tmp_path, story):
    path = tmp_path / "s.jsonl"
    path.write_text(json.dumps({"story": story, "question": QUESTION, "answer": "box"}) + "\n")
    assert passed("jsonl", path) == [True]


def test_json_lines_field_names_are_the_user_s(tmp_path, tom_app):
    path = tmp_path / "s.jsonl"
    record = {"context": NUMBERED, "q": QUESTION, "label": "box", "kind": "first_order"}
    path.write_text(json.dumps(record) + "\n")
    assert passed("jsonl", path, Fields("context", "q", "label", "kind")) == [True]
    options = [
        "--story-field",
        "context",
        "--question-field",
        "q",
        "--answer-field",
        "label",
        "--type-field",
        "kind",
    ]
    result = runner.invoke(tom_app, ["eval", "jsonl", str(path), *options])
    assert result.exit_code == 0, result.output
    assert "first_order" in result.output and "1 passed, 0 failed" in result.output
    [unread] = formats()["jsonl"].read(str(path))
    assert unread.refusal is not None and unread.question_type == "unreadable"
    assert "a record without story, question, answer" in unread.refusal.message


def test_csv_stories_as_text_or_list_literals(tmp_path, tom_app):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer", "question_type"])
        writer.writerow([NUMBERED, QUESTION, "box", "first_order"])
        writer.writerow([repr(NUMBERED.splitlines()), QUESTION, "box", "first_order"])
        writer.writerow([json.dumps(NUMBERED.splitlines()), "Is the apple in the basket?", "True", "reality"])
    assert passed("csv", path) == [True, True, True]
    result = runner.invoke(tom_app, ["eval", "csv", str(path)])
    assert result.exit_code == 0 and "3 passed, 0 failed" in result.output


def test_csv_column_names_are_the_user_s_and_a_missing_one_is_named(tmp_path, tom_app):
    path = tmp_path / "s.csv"
    path.write_text(f'text,q,gold\n"{NUMBERED}",{QUESTION},box\n', encoding="utf-8")
    with pytest.raises(TomError, match="no column story, question, answer"):
        list(formats()["csv"].read(str(path)))
    options = ["--story-column", "text", "--question-column", "q", "--answer-column", "gold"]
    result = runner.invoke(tom_app, ["eval", "csv", str(path), *options])
    assert result.exit_code == 0 and "1 passed, 0 failed" in result.output


PROMPT = """Read the following story and answer the multiple-choice question.
Story:
1 Avery and Owen entered the living_room.
2 The lettuce is in the green_drawer.
3 Avery exited the living_room.
4 Owen moved the lettuce to the green_bathtub.
Question: Where does Avery think the lettuce is?
Answer: green_drawer
Choices: A. green_drawer, B. green_bathtub

Note: You should assume the following. (1) An agent witnesses everything before exiting a location.
"""


def test_hitom_folders_are_read_in_sample_order_typed_by_their_path(tmp_path):
    for sample in (10, 2):
        folder = tmp_path / "Tell" / "CoT" / "length_1" / f"sample_{sample}"
        folder.mkdir(parents=True)
        (folder / "order_1.txt").write_text(PROMPT)
    examples = list(formats()["hitom"].read(str(tmp_path)))
    assert [Path(e.source).parent.name for e in examples] == ["sample_2", "sample_10"]
    assert {e.question_type for e in examples} == {"CoT order 1 Tell"}
    assert [text for _, text in examples[0].story[1:]] == [
        "Avery and Owen entered the living_room.",
        "The lettuce is in the green_drawer.",
        "Avery exited the living_room.",
        "Owen moved the lettuce to the green_bathtub.",
    ]
    assert passed("hitom", tmp_path) == [True, True]
    one = tmp_path / "Tell" / "CoT" / "length_1" / "sample_2" / "order_1.txt"
    assert passed("hitom", one) == [True]


def test_a_hitom_prompt_without_its_answer_is_refused(tmp_path):
    folder = tmp_path / "No_Tell" / "MC" / "length_1" / "sample_1"
    folder.mkdir(parents=True)
    (folder / "order_0.txt").write_text(PROMPT.replace("Answer: green_drawer\n", ""))
    (tmp_path / "Tell" / "MC" / "length_1" / "sample_1").mkdir(parents=True)
    (tmp_path / "Tell" / "MC" / "length_1" / "sample_1" / "order_0.txt").write_text(PROMPT)
    unread, good = formats()["hitom"].read(str(tmp_path))
    assert unread.refusal is not None and "no Answer line" in unread.refusal.message
    assert unread.refusal.source == str(folder / "order_0.txt") and good.refusal is None
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(TomError, match=r"no order_M\.txt files"):
        list(formats()["hitom"].read(str(empty)))


# ---------------------------------------------------------------- the shared copies: at least today's scores

TOMI = SHARED / "data" / "tomi" / "fb_all_val.txt"
HITOM = SHARED / "data" / "hitom" / "Hi-ToM_data.json"


@pytest.mark.skipif(not TOMI.is_file(), reason="the ToMi splits are not in ../shared/data/tomi")
def test_the_shared_tomi_split_scores_at_least_as_before():
    assert sum(passed("tomi", TOMI)) >= 5512  # of 5,994, before the readers took fields and CSV


@pytest.mark.skipif(not HITOM.is_file(), reason="Hi-ToM is not in ../shared/data/hitom")
def test_the_shared_hitom_file_scores_at_least_as_before():
    assert sum(passed("hitom", HITOM)) >= 997  # of 1,200, before the readers took fields and CSV


def test_a_bad_csv_row_is_refused_and_the_rows_after_it_are_read(tmp_path):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer"])
        writer.writerow(["only a story"])
        writer.writerow(["[" * 30_000, QUESTION, "box"])
        writer.writerow([NUMBERED, QUESTION, "box"])
    short, deep, good = formats()["csv"].read(str(path))
    assert short.refusal is not None and short.refusal.message == "a row without question, answer"
    assert short.refusal.line == 2 and short.refusal.hint
    assert deep.refusal is not None and "nested too deeply" in deep.refusal.message and deep.refusal.line == 3
    assert good.refusal is None and (good.line, good.index) == (4 + NUMBERED.count("\n"), 3)


GOOD_RECORD = json.dumps({"story": NUMBERED, "question": QUESTION, "answer": "box"})


@pytest.mark.parametrize(
    ("bad_line", "message"),
    [
        ('{"story": "x", "question": "q", "answer": ' + "9" * 5000 + "}", "a number longer than 4300 digits"),
        ('{"story": "x", "question": "q", "answer": "\\ud800"}', "not valid Unicode: a lone surrogate"),
        (
            json.dumps({"story": "x" * 70_000, "question": "q", "answer": "a"}),
            "the line is longer than 65536",
        ),
    ],
)
def test_a_json_line_that_cannot_be_held_is_one_refused_record(tmp_path, bad_line, message):
    path = tmp_path / "s.jsonl"
    path.write_text(f"{GOOD_RECORD}\n{bad_line}\n{GOOD_RECORD}\n", encoding="utf-8")
    first, bad, last = formats()["jsonl"].read(str(path))
    assert first.refusal is None and last.refusal is None and last.line == 3
    assert bad.refusal is not None and message in bad.refusal.message and bad.refusal.line == 2


@pytest.mark.parametrize(
    ("answer", "message"),
    [
        ("{[1]: 2}", "unhashable type: 'list'"),
        ("{{}}", "unhashable type: 'dict'"),
        ("['\\ud800']", "not valid Unicode"),
    ],
)
def test_a_csv_cell_python_cannot_build_refuses_its_row(tmp_path, answer, message):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer"])
        writer.writerow(["Mila entered the den.", "Where is Mila?", answer])
        writer.writerow([NUMBERED, QUESTION, "box"])
    bad, good = formats()["csv"].read(str(path))
    assert bad.refusal is not None and message in bad.refusal.message
    assert (bad.refusal.source, bad.refusal.line, bad.refusal.text) == (str(path), 2, answer)
    assert good.refusal is None


def test_a_csv_row_past_the_line_limit_is_refused_and_the_rest_read(tmp_path):
    path = tmp_path / "s.csv"
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(["story", "question", "answer"])
        writer.writerow(["A enters. " * 7_000, QUESTION, "box"])
        writer.writerow([NUMBERED, QUESTION, "box"])
    long, good = formats()["csv"].read(str(path))
    assert long.refusal is not None and long.refusal.message == "a row longer than 65536 bytes"
    assert long.refusal.line == 2 and good.refusal is None


def test_a_hitom_document_on_one_line_is_not_refused_as_a_long_line(tmp_path):
    row = {
        "story": "1 Mila entered the den.",
        "question": "Where is Mila?",
        "answer": "den",
        "question_order": 0,
        "deception": False,
        "prompting_type": "VP",
    }
    path = tmp_path / "hitom.json"
    path.write_text(json.dumps({"data": [row] * 600}), encoding="utf-8")
    assert path.stat().st_size > 1 << 16 and "\n" not in path.read_text()
    examples = list(formats()["hitom"].read(str(path)))
    assert len(examples) == 600 and all(example.refusal is None for example in examples)
