"""What `tom listen` hears and says back: the recogniser's lines as text, and its apologies."""

from __future__ import annotations

import io

from tomcli.interfaces.listening import SORRY, Apology, heard_lines
from tomcli.sources import LINE_ENV


def test_an_utterance_that_does_not_parse_gets_the_plain_apology():
    apology = Apology.to("sally blorp the", "<stdin>", 3, "sally blorp the", "unexpected word")
    assert (apology.kind, apology.say, apology.line) == ("not understood", SORRY, 3)
    assert apology.to_json()["error"] == "unexpected word"


def test_a_sentence_understood_but_impossible_is_told_why():
    apology = Apology.to("Sally leaves the room.", "<stdin>", 1, "sally leaves the room", "Sally is not here")
    assert (apology.kind, apology.say) == ("refused", "Sorry, Sally is not here.")


def test_heard_lines_keep_their_numbers_past_bad_bytes_and_overlong_lines(monkeypatch):
    monkeypatch.setenv(LINE_ENV, "32")
    warnings: list[str] = []
    stream = io.BytesIO(b"hello \xff robot\n" + b"x" * 100 + b"\nwhere is sally\n")
    assert list(heard_lines(stream, warnings.append)) == ["hello \ufffd robot\n", "\n", "where is sally\n"]
    assert len(warnings) == 1 and warnings[0].startswith("line 2: longer than 32 bytes")


def test_a_line_that_never_ends_stops_the_listener_with_a_warning(monkeypatch):
    from tests.test_sources import Zeros

    monkeypatch.setenv(LINE_ENV, "32")
    monkeypatch.setenv("TOM_MAX_INPUT_BYTES", "1000")
    warnings: list[str] = []
    assert list(heard_lines(io.BufferedReader(Zeros()), warnings.append)) == ["\n"]
    assert warnings == [
        "line 1: longer than 32 bytes; no line break follows: reading stopped "
        "(set TOM_MAX_LINE_BYTES to read longer lines)"
    ]
