"""ToMi: numbered stories restarting at 1, questions with their gold, types from the `.trace`,
and the shared split's score."""

from __future__ import annotations

import pytest

from tests.support.benchmark_files import NUMBERED, QUESTION, passed
from tests.support.samples import whole_benchmark
from tests.support.storytelling import SHARED
from tomcli.interfaces.formats import formats

TOMI = SHARED / "data" / "tomi" / "fb_all_val.txt"


@whole_benchmark
@pytest.mark.skipif(not TOMI.is_file(), reason="the ToMi splits are not in ../shared/data/tomi")
def test_the_shared_tomi_split_scores_at_least_as_before():
    assert sum(passed("tomi", TOMI)) >= 5512  # of 5,994, before the readers took fields and CSV


def test_a_question_sees_the_story_lines_before_it_and_numbering_restarts_a_story(tmp_path):
    path = tmp_path / "s.txt"
    second_story = "1 Ann entered the den.\n2 The pen is in the box.\n3 Where is the pen really?\tbox\t1\n"
    story = NUMBERED + f"\n6 {QUESTION}\tbox\t1\n" + second_story
    path.write_text(story, encoding="utf-8")
    first, second = formats()["tomi"].read(str(path))
    assert (first.question, first.gold, first.line, first.index) == (QUESTION, "box", 6, 1)
    assert [text for _, text in first.story][-1] == "Mila moved the apple to the basket."
    assert second.story[0] == (7, "Ann entered the den.") and second.line == 9  # lines of the file
    assert second.question_type == "reality"
    assert passed("tomi", path) == [True, True]


def test_the_question_types_come_from_the_trace_beside_the_data(tmp_path):
    path = tmp_path / "s.txt"
    path.write_text(NUMBERED + f"\n6 {QUESTION}\tbox\t1\n", encoding="utf-8")
    path.with_suffix(".trace").write_text("a,b,first_order_1_tom,c\n", encoding="utf-8")
    (example,) = formats()["tomi"].read(str(path))
    assert example.question_type == "first_order_1_tom"
