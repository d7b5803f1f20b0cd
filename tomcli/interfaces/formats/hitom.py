"""Hi-ToM (He et al. 2023): `{"data": [{story, question, answer, question_order, …}]}`.

Each (story, question) pair is in the file twice, once per prompting style, and the two
copies' gold answers disagree on about a quarter of the pairs: each row becomes its own
example, typed `MC|CoT order K Tell|No_Tell`, so `tom eval hitom` scores against both
label copies, per order and per telling.  A story is told as its numbered lines say (the
prompt's instructions and separators are not story lines), after the sentence that sets
Hi-ToM's trust rule — its generator lets a listener believe a claim only if it left the
room before the speaker, or was never there.

Hi-ToM's folder layout (`{Tell,No_Tell}/{CoT,MC}/length_N/sample_K/order_M.txt`, each file
a prompt with `Story:`, its numbered lines, `Question:` and `Answer:`) is read too: give the
folder (every `order_M.txt` under it) or one such file; its path gives the question type.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from pathlib import Path

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, Fields, reader, unreadable
from tomcli.language.vocabulary import POLICY_SENTENCES
from tomcli.sources import json_value, read_lines, read_text, split_lines

FIELDS = ("story", "question", "answer", "question_order", "deception", "prompting_type")
COPIES = {"VP": "MC", "CoTP": "CoT"}  # vanilla (multiple-choice) prompting, chain of thought
NUMBERED = re.compile(r"^\s*(\d+)\s+(\S.*)$")
ORDER_FILE = re.compile(r"^order_(\d+)\.txt$")
PROMPT_FIELD = re.compile(r"^(Question|Answer):\s*(.*)$")


def question_type(row: dict) -> str:
    """`MC order 2 Tell`: the label copy, the question's order, whether agents tell."""
    copy = COPIES.get(str(row["prompting_type"]), str(row["prompting_type"]))
    return f"{copy} order {row['question_order']} {'Tell' if row['deception'] else 'No_Tell'}"


def story_lines(text: str) -> tuple[tuple[int, str], ...]:
    """The numbered sentences, by their number; Hi-ToM's trust rule first (as line 0)."""
    lines = [(int(m.group(1)), m.group(2).strip()) for m in map(NUMBERED.match, split_lines(text)) if m]
    return ((0, POLICY_SENTENCES["hitom"]), *lines)


@reader("hitom", open_containers=True, description="Hi-ToM's JSON or folders (both label copies, orders 0-4)")
def read_hitom(path: str, fields: Fields) -> Iterator[Example]:
    if Path(path).is_dir() or ORDER_FILE.match(Path(path).name):
        yield from _read_folder(path)
        return
    rows = _rows(path, read_text(path))  # a document, often on one line: bounded by the input limit
    for index, row in enumerate(rows, start=1):
        try:
            example = _row_example(path, row, index)
        except TomError as error:
            example = unreadable(error, index)
        yield example


def _row_example(path: str, row: object, index: int) -> Example:
    """One row of the `data` list; a row that is not a whole Hi-ToM row is refused."""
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
    try:
        story = story_lines(str(row["story"]))
        return Example(
            story=story,
            question=str(row["question"]).strip(),
            gold=str(row["answer"]).strip(),
            question_type=question_type(row),
            source=path,
            line=story[-1][0] + 1,
            index=index,
        )
    except RecursionError:
        raise TomError(
            f"row {index} is nested too deeply to read", source=path, hint="fields are text"
        ) from None


def _read_folder(path: str) -> Iterator[Example]:
    """Every `order_M.txt` under a folder of Hi-ToM's layout (or that one file), in sample order."""
    root = Path(path)
    files = [root] if root.is_file() else [p for p in root.rglob("order_*.txt") if ORDER_FILE.match(p.name)]
    if not files:
        raise TomError(
            "no order_M.txt files in this folder", source=path, hint="e.g. Tell/CoT/length_1/sample_1/"
        )
    for index, file in enumerate(sorted(files, key=_natural), start=1):
        try:
            example = _prompt_example(str(file), index)
        except TomError as error:
            example = unreadable(error, index)
        yield example


def _natural(path: Path) -> list[int | str]:
    """`sample_2` before `sample_10`."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", str(path))]


def _prompt_example(path: str, index: int) -> Example:
    """One prompt file: its numbered story lines, `Question:` and `Answer:`; its type from its path."""
    lines = read_lines(path)
    found = {m.group(1): m.group(2).strip() for m in map(PROMPT_FIELD.match, lines) if m}
    missing = [name for name in ("Question", "Answer") if name not in found]
    if missing:
        raise TomError(
            f"no {' or '.join(missing)} line",
            source=path,
            hint="a Hi-ToM prompt has 'Question: …' and 'Answer: …'",
        )
    parts = Path(path).parts
    order = ORDER_FILE.match(parts[-1])
    copy = next((COPIES.get(p, p) for p in parts if p in (*COPIES, *COPIES.values())), "MC")
    telling = "Tell" if "Tell" in parts else "No_Tell"
    story = story_lines("\n".join(lines))
    return Example(
        story=story,
        question=found["Question"],
        gold=found["Answer"],
        question_type=f"{copy} order {order.group(1) if order else '?'} {telling}",
        source=path,
        line=story[-1][0] + 1,
        index=index,
    )


def _rows(path: str, text: str) -> list:
    """The file's `data` list, or a `TomError` that says what a Hi-ToM file looks like."""
    try:
        document = json_value(text)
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
