"""`--disagreements`: what label data cannot forge.  A field that would change the story when
replayed (a line break, `---`, `=>`, `#`, an empty gold label) is never written as story text:
the disagreement is kept as comments saying why, so `tom check` replays exactly what eval scored."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from tests.support.cli import tom
from tests.support.outcomes import outcome
from tomcli.interfaces.evaluate.disagreements import Disagreements
from tomcli.interfaces.evaluate.evaluator import Outcome
from tomcli.interfaces.formats import Example
from tomcli.interfaces.stories import STORY_BREAK

STORY = ((1, "Ava entered the garage."), (2, "The lime is in the red_box."))


def written(*outcomes: Outcome, open_containers: bool = True) -> str:
    out = io.StringIO()
    disagreements = Disagreements(out, open_containers=open_containers)
    for each in outcomes:
        disagreements.write(each)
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


def test_a_disagreement_is_its_story_with_the_settings_gold_and_answer():
    text = written(outcome("basket"))
    lines = text.splitlines()
    assert lines[0] == "# bench.txt:5  question 1  first_order"
    assert lines[1] == "The containers are open."
    assert "Mila moved the apple to the basket." in lines
    assert "Where does Amelia think the apple is? => basket   # tom: Amelia believes" in text
    assert lines[-1].startswith("# why: Amelia saw that the apple was in the box (line 2).")


def test_stories_are_separated_and_a_refusal_shows_its_first_error_line():
    text = written(
        outcome("basket"), outcome("box", "Where does Amelia glorp the apple?"), open_containers=False
    )
    assert text.count(STORY_BREAK) == 1 and "The containers are closed." in text
    assert "=> box   # tom: bench.txt:5:19: error: unexpected word 'glorp'" in text


def test_tom_check_replays_the_file_and_fails_where_tom_disagreed(tmp_path):
    path = tmp_path / "disagreements.tom"
    path.write_text(written(outcome("basket"), outcome("basket", index=2)), encoding="utf-8")
    result = tom("check", str(path))
    assert result.returncode == 1
    assert result.stdout.decode().splitlines()[-1].startswith("0 passed, 2 failed")
