"""Scoring: counts per question type in sorted order, the summary's columns, and its JSON."""

from __future__ import annotations

from collections import Counter

from tests.support.outcomes import mixed, outcome
from tomcli.interfaces.evaluate.scoring import Score, scores, summary, summary_json


def test_counts_per_type_in_sorted_order_and_in_all():
    by_type, total = scores(mixed())
    assert list(by_type) == ["first_order", "reality"]
    assert by_type["first_order"] == Score(passed=1, refused=0, total=2)
    assert by_type["reality"] == Score(passed=0, refused=1, total=1)
    assert (total.passed, total.failed, total.refused, total.total) == (1, 1, 1, 3)


def test_the_summary_has_a_refused_column_only_when_something_was_refused():
    assert summary([outcome()]) == [
        "question type   passed    total  accuracy",
        "first_order          1        1    100.0%",
        "total                1        1    100.0%",
        "1 passed, 0 failed",
    ]
    lines = summary(mixed(), Counter({"<Agent> glorps the <object>.": 1}))
    assert lines[0].split() == ["question", "type", "passed", "refused", "total", "accuracy"]
    assert lines[-3:] == [
        "refused sentences, by shape:",
        '      1 × "<Agent> glorps the <object>."',
        lines[-1],
    ]
    assert lines[-1] == "1 passed, 1 failed, 1 refused"  # no colour: the test's stdout is no terminal


def test_the_json_summary_has_every_count_and_the_unreadable_files():
    shapes = Counter({"<Agent> glorps.": 2})
    assert summary_json(mixed(), shapes, ["gone.txt"]) == {
        "types": {
            "first_order": {"passed": 1, "failed": 1, "refused": 0, "total": 2},
            "reality": {"passed": 0, "failed": 0, "refused": 1, "total": 1},
        },
        "total": {"passed": 1, "failed": 1, "refused": 1, "total": 3},
        "refused_shapes": {"<Agent> glorps.": 2},
        "unreadable_files": ["gone.txt"],
    }
