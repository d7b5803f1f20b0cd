"""`tom check --junit FILE`: the expectations as JUnit XML, the report CI systems read.

One `<testcase>` per expectation (`classname` the story file, `name` its line and question),
a `<failure>` for a wrong answer, an `<error>` for a story that stopped at a refused line."""

from __future__ import annotations

import re
from dataclasses import dataclass

NOT_IN_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")  # characters XML 1.0 cannot hold


@dataclass(frozen=True)
class Case:
    """One checked expectation, or one refusal that stopped a story."""

    file: str
    line: int | None
    name: str
    failure: str | None = None  # expected and got, for a wrong answer
    error: str | None = None  # the rendered error, for a refused line or an unreadable file


def junit_xml(cases: list[Case], suite: str = "tom check") -> str:
    """The cases as one `<testsuite>` inside `<testsuites>`, with the counts CI tools show."""
    from xml.etree import ElementTree as ET

    failures = sum(case.failure is not None for case in cases)
    errors = sum(case.error is not None for case in cases)
    counts = {"tests": str(len(cases)), "failures": str(failures), "errors": str(errors), "skipped": "0"}
    root = ET.Element("testsuites", {"name": suite, **counts})
    testsuite = ET.SubElement(root, "testsuite", {"name": suite, **counts})
    for case in cases:
        attributes = {"classname": _text(case.file), "name": _text(case.name), "file": _text(case.file)}
        if case.line is not None:
            attributes["line"] = str(case.line)
        testcase = ET.SubElement(testsuite, "testcase", attributes)
        for tag, kind, text in (("failure", "wrong answer", case.failure), ("error", "refused", case.error)):
            if text is not None:
                text = _text(text)
                ET.SubElement(testcase, tag, message=text.splitlines()[0], type=kind).text = text
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


def _text(text: str) -> str:
    return NOT_IN_XML.sub("\ufffd", text)
