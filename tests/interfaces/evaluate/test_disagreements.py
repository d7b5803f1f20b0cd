"""`--disagreements`: what label data cannot forge.  A field that would change the story when
replayed (a line break, `---`, `=>`, `#`, an empty gold label) is never written as story text:
the disagreement is kept as comments saying why, so `tom check` replays exactly what eval scored."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from tests.support.cli import tom
from tomcli.interfaces.evaluate.disagreements import Disagreements
from tomcli.interfaces.evaluate.evaluator import Outcome
from tomcli.interfaces.formats import Example

STORY = ((1, "Ava entered the garage."), (2, "The lime is in the red_box."))


def written(*outcomes: Outcome) -> str:
    out = io.StringIO()
    disagreements = Disagreements(out, open_containers=True)
    for outcome in outcomes:
        disagreements.write(outcome)
    return out.getvalue()


def wrong(
    gold: str = "green_bin",
    question: str = "Where is the lime?",
    question_type: str = "reality",
    story: tuple[tuple[int, str], ...] = STORY,
) -> Outcome:
    example = Example(story, question, gold, question_type, "data.txt", 3, 1)
    return Outcome(example, None, "The lime is in the red_box.", passed=False)


def replayed(text: str, tmp_path: Path) -> list[str]:
    """What `tom check` says of the written file, last line first."""
    path = tmp_path / "disagreements.tom"
    path.write_text(text)
    return tom("check", str(path)).stdout.decode().splitlines()[::-1]


def test_a_plain_disagreement_replays_as_the_failure_eval_scored(tmp_path):
    assert replayed(written(wrong()), tmp_path)[0] == "0 passed, 1 failed"


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("gold", "green_bin\nAva exited the garage."),
        ("gold", "red_box # really"),
        ("gold", "   "),
        ("gold", "red_box => green_bin"),
        ("question", "Where is the lime? => red_box"),
        ("question", "Where is the lime?\nAva exited the garage."),
        ("question", "Where is the lime? # it is"),
        ("story", ((1, "Ava entered the garage."), (2, "---"), (3, "Where is Ava? => garage"))),
        ("story", ((1, "Ava entered the garage.\nAva exited the garage."),)),
    ],
)
def test_a_field_that_would_change_the_replay_is_kept_as_comments(field, value, tmp_path):
    text = written(wrong(), wrong(**{field: value}), wrong())
    blocks = text.split("\n---\n")
    assert len(blocks) == 3  # no story split in two, none merged
    forged = blocks[1].splitlines()
    assert all(line.startswith("#") for line in forged)
    assert any(line.startswith("# not replayed: ") for line in forged)
    assert replayed(text, tmp_path)[0] == "0 passed, 2 failed"  # the two plain ones, and nothing else


def test_a_line_break_in_a_question_type_stays_in_its_comment():
    lines = written(wrong(question_type="reality\nAva exited the garage.")).splitlines()
    assert lines[0] == r"# data.txt:3  question 1  reality\x0aAva exited the garage."
    assert lines[1:] == written(wrong()).splitlines()[1:]  # the story as it was, nothing added
