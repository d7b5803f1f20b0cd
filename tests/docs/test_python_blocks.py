"""Every ```python block of the README and of the docs site runs as written (from the project
root), and a line `expression  # value` shows the value the expression really has at that point."""

from __future__ import annotations

import contextlib
import io
import re
from pathlib import Path

import pytest

from tests.docs.test_transcripts import PAGES, ROOT

BLOCKS = [
    (page, page.read_text(encoding="utf-8")[: match.start()].count("\n") + 2, match.group(1))
    for page in PAGES
    for match in re.finditer(r"```python\n(.*?)```", page.read_text(encoding="utf-8"), re.S)
]
SHOWN = re.compile(
    r"^(?P<expression>[\w.]+(?:\(.*\))?(?:\.\w+)*)\s+# (?P<value>'.*'|\(.*\)|True|False)(?:: .*)?$"
)


def checked(code: str) -> str:
    """The block with each `expression  # value` line turned into an assertion."""
    lines = []
    for line in code.splitlines():
        shown = SHOWN.match(line)
        if shown and "=" not in shown["expression"]:
            line = f"assert repr({shown['expression']}) == {shown['value']!r}, {line!r}"
        lines.append(line)
    return "\n".join(lines)


def test_the_pages_hold_python_blocks():
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize(
    ("page", "line", "code"), BLOCKS, ids=[f"{page.relative_to(ROOT)}:{line}" for page, line, _ in BLOCKS]
)
def test_python_block_runs_and_shows_true_values(page: Path, line: int, code: str, monkeypatch):
    monkeypatch.chdir(ROOT)
    program = checked(code)
    assert program.count("assert repr(") >= 3 or "tomcli" not in code
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(program, f"{page.relative_to(ROOT)}:{line}", "exec"), {"__name__": "docs"})
