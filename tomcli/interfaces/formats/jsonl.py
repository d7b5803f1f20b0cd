"""One JSON object per line: `story` (text, or a list of sentences), `question`, `answer`,
and optionally `question_type`."""

from __future__ import annotations

import json
from collections.abc import Iterator

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, reader
from tomcli.sources import read_lines

FIELDS = ("story", "question", "answer")


@reader("jsonl", open_containers=True, description="JSON lines with story, question, answer, question_type")
def read_jsonl(path: str) -> Iterator[Example]:
    count = 0
    for number, text in enumerate(read_lines(path), start=1):
        if not text.strip():
            continue
        try:
            record = json.loads(text)
        except json.JSONDecodeError as error:
            raise TomError(
                f"not JSON: {error.msg}",
                column=error.colno,
                source=path,
                line=number,
                text=text,
                hint="one JSON object per line",
            ) from None
        missing = [name for name in FIELDS if not isinstance(record, dict) or name not in record]
        if missing:
            raise TomError(
                f"a record without {', '.join(missing)}",
                source=path,
                line=number,
                hint='each line needs {"story": ..., "question": ..., "answer": ...}',
            )
        story = record["story"]
        sentences = story if isinstance(story, list) else str(story).splitlines()
        count += 1
        yield Example(
            story=tuple((number, str(sentence)) for sentence in sentences),
            question=str(record["question"]).strip(),
            gold=_gold(record["answer"]),
            question_type=str(record.get("question_type") or "question"),
            source=path,
            line=number,
            index=count,
        )


def _gold(answer: object) -> str:
    if isinstance(answer, bool):
        return "yes" if answer else "no"
    if isinstance(answer, list):
        return ", ".join(map(str, answer))
    return str(answer)
