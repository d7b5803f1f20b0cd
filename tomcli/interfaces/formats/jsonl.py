"""One JSON object per line: `story` (text, or a list of sentences, bAbI's line numbers
allowed), `question`, `answer`, and optionally `question_type` (field names: `--story-field` …)."""

from __future__ import annotations

import json
from collections.abc import Iterator

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, Fields, reader, story_sentences, unreadable
from tomcli.sources import InputLimits, json_value, line_too_long, read_text, split_lines, text_too_long


@reader("jsonl", open_containers=True, description="JSON lines with story, question, answer, question_type")
def read_jsonl(path: str, fields: Fields) -> Iterator[Example]:
    """One example a line; a line that is not a good record (or is past the line limit) is an
    unreadable one, and reading goes on."""
    count = 0
    limit = InputLimits.from_environment().line_bytes
    for number, text in enumerate(split_lines(read_text(path)), start=1):
        if not text.strip():
            continue
        count += 1
        try:
            if text_too_long(text, limit):
                raise line_too_long(path, number, limit)
            example = _example(path, fields, number, text, count)
        except TomError as error:
            example = unreadable(error, count)
        yield example


def _example(path: str, fields: Fields, number: int, text: str, index: int) -> Example:
    required = (fields.story, fields.question, fields.answer)
    try:
        record = json_value(text)
    except json.JSONDecodeError as error:
        raise TomError(
            f"not JSON: {error.msg}",
            column=error.colno,
            source=path,
            line=number,
            text=text,
            hint="one JSON object per line",
        ) from None
    missing = [name for name in required if not isinstance(record, dict) or name not in record]
    if missing or not isinstance(record, dict):
        raise TomError(
            f"a record without {', '.join(missing)}",
            source=path,
            line=number,
            hint=f"each line needs {', '.join(required)} (other names: --story-field, …)",
        )
    try:
        return Example(
            story=tuple((number, sentence) for sentence in story_sentences(record[fields.story])),
            question=str(record[fields.question]).strip(),
            gold=gold_label(record[fields.answer]),
            question_type=str(record.get(fields.question_type) or "question"),
            source=path,
            line=number,
            index=index,
        )
    except RecursionError:
        raise TomError(
            "a record nested too deeply to read", source=path, line=number, hint="stories are text or lists"
        ) from None


def gold_label(answer: object) -> str:
    """A gold answer as text: yes/no for a boolean, names joined by commas for a list."""
    if isinstance(answer, bool):
        return "yes" if answer else "no"
    if isinstance(answer, list):
        return ", ".join(map(str, answer))
    return str(answer)
