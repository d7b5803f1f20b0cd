"""Telling story files: the loops the commands and the shell share."""

from __future__ import annotations

import sys
from collections.abc import Iterable, Iterator
from pathlib import Path

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.sources import STDIN, source_name, story_lines
from tomcli.story.session import Reply, Session


def tell_lines(session: Session, source: str, lines: Iterable[str]) -> Iterator[Reply]:
    """Feed a file's lines (numbered from 1) to a session, yielding its replies as they come;
    the first refused line stops it with a `TomError` placed in `source` at that line."""
    for number, text in enumerate(lines, start=1):
        try:
            yield from session.feed(text, number)
        except TomError as error:
            raise error.at(source, number, text) from None


def replay(
    path: str, open_containers: bool = False, trust: ast.TrustPolicy = ast.TrustPolicy.everyone
) -> Iterator[Reply]:
    """Every answer of one story file (`-`: standard input), in order; stops with `TomError`
    at the first bad line."""
    source = source_name(path)
    session = Session(source, open_containers=open_containers, trust=trust)
    yield from tell_lines(session, source, story_lines(path))


def story_files(paths: list[str]) -> Iterator[str]:
    """Files as given, and every `.tom` file under a directory, in sorted order (a directory with
    none is passed on as it is, so that reading it reports the problem)."""
    for path in paths:
        stories = sorted(Path(path).rglob("*.tom")) if path != STDIN and Path(path).is_dir() else []
        if stories:
            yield from map(str, stories)
        else:
            yield path


def report(error: TomError) -> None:
    print(error.render(), file=sys.stderr)
