"""Hi-ToM (He et al. 2023): `{"data": [{story, question, answer, question_order, …}]}`.

Each (story, question) pair is in the file twice, once per prompting style, and the two
copies' gold answers disagree on about a quarter of the pairs: each row becomes its own
example, typed `MC|CoT order K Tell|No_Tell`, so `tom eval hitom` scores against both
label copies, per order and per telling.  A story is told as its numbered lines say (the
prompt's instructions and separators are not story lines), after the sentence that sets
Hi-ToM's trust rule — its generator lets a listener believe a claim only if it left the
room before the speaker, or was never there.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, reader
from tomcli.language.vocabulary import POLICY_SENTENCES
from tomcli.sources import read_lines

FIELDS = ("story", "question", "answer", "question_order", "deception", "prompting_type")
COPIES = {"VP": "MC", "CoTP": "CoT"}  # vanilla (multiple-choice) prompting, chain of thought
NUMBERED = re.compile(r"^\s*(\d+)\s+(\S.*)$")


def question_type(row: dict) -> str:
    """`MC order 2 Tell`: the label copy, the question's order, whether agents tell."""
    copy = COPIES.get(str(row["prompting_type"]), str(row["prompting_type"]))
    return f"{copy} order {row['question_order']} {'Tell' if row['deception'] else 'No_Tell'}"


def story_lines(text: str) -> tuple[tuple[int, str], ...]:
    """The numbered sentences, by their number; Hi-ToM's trust rule first (as line 0)."""
    lines = [(int(m.group(1)), m.group(2).strip()) for m in map(NUMBERED.match, text.splitlines()) if m]
    return ((0, POLICY_SENTENCES["hitom"]), *lines)


@reader("hitom", open_containers=True, description="Hi-ToM's JSON (both label copies, orders 0-4)")
def read_hitom(path: str) -> Iterator[Example]:
    rows = _rows(path, "\n".join(read_lines(path)))
    for index, row in enumerate(rows, start=1):
        if not isinstance(row, dict):
            raise TomError(
                f"row {index} is not an object",
                source=path,
                hint=f"each row is an object with {', '.join(FIELDS)}",
            )
        missing = [name for name in FIELDS if name not in row]
        if missing:
            raise TomError(
                f"row {index} has no {', '.join(missing)}",
                source=path,
                hint=f"each row needs {', '.join(FIELDS)}",
            )
        story = story_lines(str(row["story"]))
        yield Example(
            story=story,
            question=str(row["question"]).strip(),
            gold=str(row["answer"]).strip(),
            question_type=question_type(row),
            source=path,
            line=story[-1][0] + 1,
            index=index,
        )


def _rows(path: str, text: str) -> list:
    """The file's `data` list, or a `TomError` that says what a Hi-ToM file looks like."""
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        problem = f"{error.msg} at line {error.lineno}"
    else:
        rows = document.get("data") if isinstance(document, dict) else None
        if isinstance(rows, list):
            return rows
        problem = "expected an object with a 'data' list"
    raise TomError(
        f"not Hi-ToM's JSON: {problem}",
        source=path,
        hint='expected {"data": [{"story": ..., "question": ..., "answer": ..., ...}]}',
    )
