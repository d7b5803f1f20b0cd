"""What the shell prints for an answer: its expectation checked, as `tom check` does."""

from __future__ import annotations

from tests.support.shell import SALLY_ANNE, lines, typed


def test_an_expectation_met_says_ok_and_one_missed_says_fail():
    """`Where is the cube? => box 2` printed the answer with no PASS or FAIL."""
    shell, out = typed(lines(*SALLY_ANNE, "Where is the marble? => box", "Where is the marble? => basket"))
    assert "ok   <shell>:5: Where is the marble?" in out
    assert "FAIL <shell>:5: Where is the marble?" in out  # (questions take no line of `:history`)
    assert "  expected: basket\n" in out and "  got:      box (The marble is in the box.)" in out
    assert shell.failures == 1


def test_sentences_of_one_line_are_numbered_as_the_story_numbers_them(tmp_path):
    """Three sentences on one shell line were all cited as "(line 1)" in `Why?`."""
    saved = tmp_path / "story.tom"
    shell, out = typed(
        lines(
            "Sally and Anne are in the room. Sally puts the marble in the basket. Sally leaves the room.",
            "Anne moves the marble to the box.",
            "Where does Sally believe the marble is?",
            "Why?",
            ":history",
            f":save {saved}",
        )
    )
    assert "(line 2)" in out and "(line 3)" in out and "(line 4)" in out and "(line 1)" not in out
    assert "   3  Sally leaves the room.\n" in out and "   4  Anne moves the marble to the box.\n" in out
    assert saved.read_text().splitlines()[1:] == SALLY_ANNE  # `tom run` of it cites the same lines
    assert shell.failures == 0


def test_a_refused_sentence_of_a_line_takes_back_the_whole_line_and_points_into_it():
    shell, out = typed(lines("Sally enters. Anne mvoes."))
    assert shell.session.accepted == [] and "unexpected word 'mvoes'" in out
    shown = next(line for line in out.splitlines() if "| Sally enters. Anne mvoes." in line)  # as typed
    caret = next(line for line in out.splitlines() if "^" in line)
    assert caret.index("^") == shown.index("mvoes")
