"""ToMi and ToM-bAbI: bAbI-style numbered lines, a question as `question<TAB>answer<TAB>...`.

Numbering restarts at 1 for each story; a question sees the story lines before it.
ToM-bAbI's trailing tab-separated observer ids on story lines are dropped (the story
itself says who is where).  Question types come from a `.trace` file beside the data
(its second-to-last comma field, one line per question), or else from the question's form.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

from tomcli.errors import TomError
from tomcli.interfaces.formats import Example, Fields, reader, unreadable
from tomcli.sources import read_lines

FORMS = (
    (re.compile(r"\bat the (beginning|start)\b", re.I), "memory"),
    (re.compile(r"\breally\?*$", re.I), "reality"),
    (
        re.compile(r"\b(think|thinks|believe|believes)\b.*\b(search|searches|look|looks|thinks?)\b", re.I),
        "second_order",
    ),
    (re.compile(r"\blook for\b|\bthink|\bbelieve", re.I), "first_order"),
)


def question_form(question: str) -> str:
    """A question type read from the question itself, when no `.trace` gives one."""
    return next((kind for pattern, kind in FORMS if pattern.search(question)), "question")


def trace_types(path: str) -> list[str] | None:
    """The question types of the `.trace` beside `path`, if there is one."""
    trace = Path(path).with_suffix(".trace")
    if not trace.is_file():
        return None
    return [
        line.split(",")[-2] if line.count(",") else line for line in read_lines(str(trace)) if line.strip()
    ]


@reader(
    "tomi", open_containers=True, description="bAbI-style numbered lines (ToMi, ToM-bAbI), .trace for types"
)
def read_tomi(path: str, fields: Fields) -> Iterator[Example]:
    """One example per question; a bad line is an unreadable record, and so is each question of a
    story with a bad line (its story is not all there); reading goes on with the next."""
    types = trace_types(path)
    story: list[tuple[int, str]] = []
    broken: int | None = None  # the line of the current story that could not be read
    count = asked = 0  # records read, and questions among them (each has its line in a .trace)
    for number, text in enumerate(read_lines(path), start=1):
        if not text.strip():
            continue
        head, _, rest = text.strip().partition(" ")
        if not head.isdigit():
            count += 1
            broken = number
            yield unreadable(
                TomError(
                    "a bAbI line starts with its number",
                    column=1,
                    source=path,
                    line=number,
                    text=text,
                    hint="e.g. '1 Sally entered the kitchen.'",
                ),
                count,
            )
            continue
        if head == "1":
            story, broken = [], None
        sentence = rest.split("\t")[0]
        if not sentence.rstrip().endswith("?"):
            story.append((number, sentence))
            continue
        count += 1
        asked += 1
        try:
            example = _question(path, number, text, rest, tuple(story), broken, types, asked, count)
        except TomError as error:
            example = unreadable(error, count)
        yield example


def _question(
    path: str,
    number: int,
    text: str,
    rest: str,
    story: tuple[tuple[int, str], ...],
    broken: int | None,
    types: list[str] | None,
    asked: int,
    index: int,
) -> Example:
    """The `asked`-th question, on line `number` (`rest`: after its number), typed by the .trace's
    line if there is a .trace; or a `TomError` saying why it is refused."""
    sentence, *after_tabs = rest.split("\t")
    if broken is not None:
        raise TomError(
            f"the story of this question has a line that could not be read (line {broken})",
            source=path,
            line=number,
            hint="a question is not answered from a story that is not all there",
        )
    if not after_tabs or not after_tabs[0].strip():
        raise TomError(
            "a question without its answer",
            column=len(text) + 1,
            source=path,
            line=number,
            text=text,
            hint="write 'Question?<TAB>answer<TAB>1'",
        )
    if types is not None and asked > len(types):
        raise TomError(
            f"the .trace beside this file has only {len(types)} lines",
            source=path,
            line=number,
            hint="each question needs its line in the .trace file",
        )
    return Example(
        story,
        sentence.strip(),
        after_tabs[0].strip(),
        types[asked - 1] if types is not None else question_form(sentence),
        path,
        number,
        index,
    )
