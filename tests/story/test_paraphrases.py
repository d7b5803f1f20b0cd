"""The paraphrase corpus: the classic false-belief tasks retold in many hands' styles, every
expectation checked, and its size kept (at least ten tasks, three hundred lines)."""

from __future__ import annotations

import pytest

from tests.support.storytelling import SCENARIOS, tell

PARAPHRASES = sorted((SCENARIOS / "paraphrases").glob("*.tom"))


def test_the_corpus_holds_ten_tasks_and_three_hundred_lines():
    lines = sum(len(path.read_text(encoding="utf-8").splitlines()) for path in PARAPHRASES)
    assert len(PARAPHRASES) >= 10 and lines >= 300


@pytest.mark.parametrize("path", PARAPHRASES, ids=[path.stem for path in PARAPHRASES])
def test_every_line_reads_and_every_expectation_holds(path):
    lines = path.read_text(encoding="utf-8").splitlines()
    session = tell("")
    replies = [reply for number, line in enumerate(lines, 1) for reply in session.feed(line, number)]
    expected = [reply for reply in replies if reply.expected is not None]
    failed = [reply.say for reply in expected if not reply.passed]
    assert expected and failed == []
    assert sum(1 for line in lines if "=>" in line) == len(expected)  # no expectation left unchecked
