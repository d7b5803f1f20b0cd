"""CSV with a header: a story column (text, one sentence a line, or a Python/JSON list literal;
bAbI's line numbers allowed) and question, answer and question-type columns (`--story-column` …)."""

from __future__ import annotations

import ast
import csv
import io
import json
from collections.abc import Iterator
from dataclasses import replace

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, Fields, reader, story_sentences, unreadable
from tomcli.interfaces.formats.jsonl import gold_label
from tomcli.sources import (
    LINE_ENV,
    InputLimits,
    holds_lone_surrogate,
    read_text,
    split_lines,
    text_too_long,
)


@reader("csv", open_containers=True, description="CSV with story, question, answer, question_type columns")
def read_csv(path: str, fields: Fields) -> Iterator[Example]:
    rows = csv.DictReader(io.StringIO("\n".join(split_lines(read_text(path)))))
    required = (fields.story, fields.question, fields.answer)
    missing = [name for name in required if name not in (rows.fieldnames or [])]
    if missing:
        raise TomError(
            f"no column {', '.join(missing)}",
            source=path,
            line=1,
            hint=f"the header names the columns; other names: --story-column, --question-column, … "
            f"(this file has: {', '.join(rows.fieldnames or [])})",
        )
    index = 0
    while True:
        index += 1
        try:
            row = next(rows, None)
            if row is None:
                return
            example = _example(path, fields, row, rows.line_num, index)
        except csv.Error as error:
            example = unreadable(TomError(f"not CSV: {error}", source=path, line=rows.line_num), index)
        except TomError as error:
            example = unreadable(error, index)
        yield example


def _example(path: str, fields: Fields, row: dict[str, str], line: int, index: int) -> Example:
    """One row's example; a row short of a needed cell, or too deeply nested to read, is refused."""
    missing = [name for name in (fields.story, fields.question, fields.answer) if row.get(name) is None]
    if missing:
        raise TomError(
            f"a row without {', '.join(missing)}",
            source=path,
            line=line,
            hint="each row has a cell for every column of the header",
        )
    limit = InputLimits.from_environment().line_bytes
    if text_too_long("".join(map(str, row.values())), limit):
        raise TomError(
            f"a row longer than {limit} bytes",
            source=path,
            line=line,
            hint=f"to read longer rows, set {LINE_ENV} to more bytes",
        )
    try:
        return Example(
            story=tuple((line, sentence) for sentence in story_sentences(_story(row[fields.story]))),
            question=str(row[fields.question]).strip(),
            gold=gold_label(_literal(row[fields.answer])),
            question_type=str(row.get(fields.question_type) or "question"),
            source=path,
            line=line,
            index=index,
        )
    except (RecursionError, MemoryError):
        raise TomError(
            "a cell nested too deeply to read", source=path, line=line, hint="stories are text or lists"
        ) from None
    except TomError as error:
        raise replace(error.at(path, line), hint="stories are text or lists, answers text") from None


def _story(cell: str) -> object:
    """A story cell: a list literal (`['1 Mila entered the den.', …]`) or the text itself."""
    value = _literal(cell)
    return value if isinstance(value, list) else cell


def _literal(cell: str) -> object:
    """A cell written as a JSON or Python literal (a list, a boolean), else the text; a literal
    Python can parse but not build (`{[1]: 2}`, `{{}}`) or whose text is not Unicode (`'\\ud800'`)
    is a `TomError`, placed on its row by the caller."""
    text = cell.strip()
    if text[:1] not in "[{" and text not in ("True", "False", "true", "false"):
        return cell
    for parse in (json.loads, ast.literal_eval):
        try:
            value = parse(text)
        except (ValueError, SyntaxError):
            continue
        except TypeError as error:
            raise TomError(f"a cell that is not a literal tomcli can read: {error}", text=cell) from None
        if holds_lone_surrogate(value):
            raise TomError("a cell that is not valid Unicode (a lone surrogate)", text=cell)
        return value
    return cell
