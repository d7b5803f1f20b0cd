"""Hi-ToM: folders of prompts read in sample order and typed by their path, a prompt without its
answer refused, and the shared file's score."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.support.benchmark_files import passed
from tests.support.samples import whole_benchmark
from tests.support.storytelling import SHARED
from tomcli.errors import TomError
from tomcli.interfaces.formats import formats

HITOM = SHARED / "data" / "hitom" / "Hi-ToM_data.json"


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


@whole_benchmark
@pytest.mark.skipif(not HITOM.is_file(), reason="Hi-ToM is not in ../shared/data/hitom")
def test_the_shared_hitom_file_scores_at_least_as_before():
    assert sum(passed("hitom", HITOM)) >= 997  # of 1,200, before the readers took fields and CSV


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
