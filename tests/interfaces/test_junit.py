"""JUnit XML for CI: one test case per expectation, its failure or error, the counts, and only
characters XML can hold."""

from __future__ import annotations

from xml.etree import ElementTree as ET

from tomcli.interfaces.junit import Case, junit_xml


def parsed(cases: list[Case]) -> ET.Element:
    return ET.fromstring(junit_xml(cases))


def test_counts_and_one_testcase_per_case():
    root = parsed(
        [
            Case("a.tom", 5, "Where is the cube?"),
            Case("a.tom", 6, "Where will A look?", failure="expected box 1, got box 2"),
            Case("b.tom", None, "b.tom", error="b.tom:3:1: refused"),
        ]
    )
    (suite,) = root
    assert {key: suite.get(key) for key in ("tests", "failures", "errors", "skipped")} == {
        "tests": "3",
        "failures": "1",
        "errors": "1",
        "skipped": "0",
    }
    cases = list(suite)
    assert [(case.get("classname"), case.get("line")) for case in cases] == [
        ("a.tom", "5"),
        ("a.tom", "6"),
        ("b.tom", None),
    ]
    assert cases[1].find("failure").get("message") == "expected box 1, got box 2"
    assert cases[2].find("error").get("type") == "refused"


def test_a_message_is_its_first_line_and_the_text_is_whole():
    (suite,) = parsed([Case("a.tom", 1, "q", failure="expected yes\ngot no")])
    failure = suite[0].find("failure")
    assert failure.get("message") == "expected yes" and failure.text == "expected yes\ngot no"


def test_characters_xml_cannot_hold_are_replaced():
    (suite,) = parsed([Case("a\x00.tom", 1, "bell\x07", error="escape \x1b[31m")])
    case = suite[0]
    assert case.get("classname") == "a\ufffd.tom" and case.get("name") == "bell\ufffd"
    assert case.find("error").text == "escape \ufffd[31m"
