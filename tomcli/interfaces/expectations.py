"""An expectation (`Question? => answer`) that an answer missed, as `tom check` and the shell show it."""

from __future__ import annotations

from tomcli.language.ast import Said
from tomcli.story.render import show
from tomcli.story.session import Reply


def expected_and_got(reply: Reply) -> tuple[str, str]:
    """What the story expected and what the answer was, each as one line of text."""
    if isinstance(reply.expected, Said):
        return f'"{reply.expected.text}"', f'"{reply.answer.say}"'
    return show(reply.expected), f"{show(reply.answer.value)} ({reply.answer.say})"  # type: ignore[arg-type]
