"""Running story files: the loop `tom run` and `tom check` share."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.story.session import Reply, Session, decode_lines, read_lines


def story_lines(path: str) -> list[str]:
    """`-` is standard input; anything else a file."""
    if path == "-":
        return decode_lines(sys.stdin.buffer.read(), "<stdin>")
    return read_lines(path)


def replay(
    path: str, open_containers: bool = False, trust: ast.TrustPolicy = ast.TrustPolicy.everyone
) -> Iterator[Reply]:
    """Every answer of one story file, in order; stops with `TomError` at the first bad line."""
    source = "<stdin>" if path == "-" else path
    session = Session(source, open_containers=open_containers, trust=trust)
    for number, text in enumerate(story_lines(path), start=1):
        yield from session.feed(text, number)


def story_files(paths: list[str]) -> Iterator[str]:
    """Files as given, and every `.tom` file under a directory, in sorted order (a directory with
    none is passed on as it is, so that reading it reports the problem)."""
    for path in paths:
        stories = sorted(Path(path).rglob("*.tom")) if path != "-" and Path(path).is_dir() else []
        if stories:
            yield from map(str, stories)
        else:
            yield path


def report(error: TomError) -> None:
    print(error.render(), file=sys.stderr)
