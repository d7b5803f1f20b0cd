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
from tomcli.interfaces.formats import Example, Fields, reader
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
    types = trace_types(path)
    story: list[tuple[int, str]] = []
    count = 0
    for number, text in enumerate(read_lines(path), start=1):
        if not text.strip():
            continue
        head, _, rest = text.strip().partition(" ")
        if not head.isdigit():
            raise TomError(
                "a bAbI line starts with its number",
                column=1,
                source=path,
                line=number,
                text=text,
                hint="e.g. '1 Sally entered the kitchen.'",
            )
        if head == "1":
            story = []
        sentence, *after_tabs = rest.split("\t")
        if not sentence.rstrip().endswith("?"):
            story.append((number, sentence))
            continue
        if not after_tabs or not after_tabs[0].strip():
            raise TomError(
                "a question without its answer",
                column=len(text) + 1,
                source=path,
                line=number,
                text=text,
                hint="write 'Question?<TAB>answer<TAB>1'",
            )
        count += 1
        if types is not None and count > len(types):
            raise TomError(
                f"the .trace beside this file has only {len(types)} lines",
                source=path,
                line=number,
                hint="each question needs its line in the .trace file",
            )
        kind = types[count - 1] if types is not None else question_form(sentence)
        yield Example(tuple(story), sentence.strip(), after_tabs[0].strip(), kind, path, number, count)
