"""Every ```python block of the README runs as written (from the project root), and a line
`expression  # value` shows the value the expression really has at that point."""

from __future__ import annotations

import contextlib
import io
import re

import pytest

from tests.docs.test_readme import README, ROOT

TEXT = README.read_text(encoding="utf-8")
BLOCKS = [
    (TEXT[: match.start()].count("\n") + 2, match.group(1))
    for match in re.finditer(r"```python\n(.*?)```", TEXT, re.S)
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


@pytest.mark.parametrize(("line", "code"), BLOCKS, ids=[f"line{line}" for line, _ in BLOCKS])
def test_readme_python_block_runs_and_shows_true_values(line, code, monkeypatch):
    monkeypatch.chdir(ROOT)
    program = checked(code)
    assert program.count("assert repr(") >= 3 or "tomcli" not in code
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(program, f"README.md:{line}", "exec"), {"__name__": "readme"})
