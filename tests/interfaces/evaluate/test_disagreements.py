"""`--disagreements`: each wrong or refused answer as a story of its own that `tom check` replays."""

from __future__ import annotations

import io

from tests.support.cli import tom
from tests.support.outcomes import outcome
from tomcli.interfaces.evaluate.disagreements import Disagreements
from tomcli.interfaces.stories import STORY_BREAK


def written(*outcomes, open_containers: bool = True) -> str:
    out = io.StringIO()
    disagreements = Disagreements(out, open_containers)
    for each in outcomes:
        disagreements.write(each)
    assert disagreements.written == len(outcomes)
    return out.getvalue()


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
