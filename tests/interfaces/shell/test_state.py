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
