"""The built-in `:commands`: saving without loss, `:redo`, `:edit`, `:why QUESTION`, `:beliefs`."""

from __future__ import annotations

import stat

import pytest

from tests.support.shell import SALLY_ANNE, lines, typed
from tomcli.interfaces.shell.commands import load_command_modules


@pytest.fixture(autouse=True)
def every_command() -> None:
    load_command_modules()  # `:edit` is registered by a module of its own


STORY_WITH_QUESTIONS = """\
# Sally and Anne, with what the story expects
Sally and Anne are in the room.
Sally puts the marble in the basket.

Where is the marble? => basket
Sally leaves the room.
Anne moves the marble to the box.
# Anne knows where it is; Sally does not
Where is the marble? => box
Where does Sally believe the marble is? => basket
"""


def told(shell) -> list[str]:
    return [text for _, text in shell.session.accepted]


def test_save_after_load_keeps_questions_expectations_and_comments(tmp_path):
    """`:save` turned a loaded story into its sentences alone."""
    story = tmp_path / "s.tom"
    story.write_text(STORY_WITH_QUESTIONS)
    shell, out = typed(lines(f":load {story}", "Sally enters the room.", ":save"))
    assert f"saved 11 lines to {story}" in out
    assert story.read_text().splitlines()[1:] == [
        *STORY_WITH_QUESTIONS.splitlines(),
        "Sally enters the room.",
    ]
    assert not shell.unsaved


def test_save_after_undo_drops_the_questions_about_what_was_taken_back(tmp_path):
    story = tmp_path / "s.tom"
    story.write_text(STORY_WITH_QUESTIONS)
    target = tmp_path / "shorter.tom"
    typed(lines(f":load {story}", ":undo", f":save {target}"))
    assert target.read_text().splitlines()[1:] == STORY_WITH_QUESTIONS.splitlines()[:6]


def test_save_refuses_to_overwrite_another_file_without_a_bang(tmp_path):
    """`:save FILE` replaced a 12-line story with one line, without a word."""
    other = tmp_path / "other.tom"
    other.write_text(STORY_WITH_QUESTIONS)
    _, out = typed(lines("Sally enters.", f":save {other}"))
    assert f"'{other}' exists" in out and f":save! {other}" in out
    assert other.read_text() == STORY_WITH_QUESTIONS
    _, out = typed(lines("Sally enters.", f":save! {other}", "Anne enters.", f":save {other}"))
    assert other.read_text().splitlines()[1:] == ["Sally enters.", "Anne enters."]
    assert "exists" not in out  # once saved there, it is the story's own file


def test_save_without_a_file_and_without_a_story_file_says_what_to_type():
    _, out = typed(lines("Sally enters.", ":save"))
    assert "':save' needs a file name" in out


def test_redo_tells_again_what_undo_took_back():
    shell, out = typed(
        lines(*SALLY_ANNE, ":undo", ":undo", ":redo", "Where is the marble?", ":redo", ":redo")
    )
    assert (
        "told again: Sally leaves the room." in out and "told again: Anne moves the marble to the box." in out
    )
    assert "nothing to redo" in out
    assert told(shell) == SALLY_ANNE


def test_a_new_sentence_after_undo_forgets_what_redo_would_tell():
    shell, out = typed(lines(*SALLY_ANNE, ":undo", "Sally enters the room.", ":redo"))
    assert "nothing to redo" in out and told(shell) == [*SALLY_ANNE[:3], "Sally enters the room."]


def editor(tmp_path, body: str):
    script = tmp_path / "editor.sh"
    script.write_text(f"#!/bin/sh\n{body}\n")
    script.chmod(script.stat().st_mode | stat.S_IEXEC)
    return str(script)


def test_edit_opens_the_story_in_editor_and_tells_the_edited_story(tmp_path, monkeypatch):
    monkeypatch.setenv("EDITOR", editor(tmp_path, "sed -i '$d' \"$1\""))  # the last line deleted
    shell, out = typed(lines(*SALLY_ANNE, ":edit", "Where is the marble?"))
    assert told(shell) == SALLY_ANNE[:3] and "The marble is in the basket." in out
    assert "edited: the story is told again (3 lines)" in out


def test_edit_with_an_editor_that_fails_or_is_unset_keeps_the_story(tmp_path, monkeypatch):
    monkeypatch.setenv("EDITOR", editor(tmp_path, "exit 3"))
    monkeypatch.delenv("VISUAL", raising=False)
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "the editor" in out and "exit status 3" in out and told(shell) == SALLY_ANNE
    monkeypatch.delenv("EDITOR")
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "$EDITOR is not set" in out and told(shell) == SALLY_ANNE
    monkeypatch.setenv("EDITOR", "'vi")
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "$EDITOR cannot be read as a command" in out and told(shell) == SALLY_ANNE
    monkeypatch.setenv("EDITOR", str(tmp_path / "no-such-editor"))
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "cannot start the editor" in out and told(shell) == SALLY_ANNE


def test_edit_that_breaks_the_story_keeps_the_story_as_it_was(tmp_path, monkeypatch):
    monkeypatch.setenv("EDITOR", editor(tmp_path, "echo 'Sally mvoes.' >> \"$1\""))
    monkeypatch.delenv("VISUAL", raising=False)
    shell, out = typed(lines(*SALLY_ANNE, ":edit"))
    assert "unexpected word 'mvoes'" in out and "the story is as it was" in out
    assert told(shell) == SALLY_ANNE


def test_why_question_asks_it_and_explains_it():
    """`:why Where is the red cube?` became "Why Where is the red cube?" and was refused."""
    shell, out = typed(lines(*SALLY_ANNE, ":why Where does Sally believe the marble is?"))
    assert "Why Where" not in out and shell.failures == 0
    assert "Sally believes the marble is in the basket." in out
    assert "did not see" in out  # the explanation: Sally missed the move


def test_why_question_of_yes_no_form_and_with_why_typed_too():
    shell, out = typed(lines(*SALLY_ANNE, ":why Why does Sally believe the marble is in the basket?"))
    assert shell.failures == 0 and "Yes." in out and "did not see" in out


def test_beliefs_shows_where_each_object_really_is():
    _, out = typed(lines(*SALLY_ANNE, ":beliefs"))
    assert "really is in" in out
    row = next(line for line in out.splitlines() if "Sally" in line and "marble" in line)
    assert row.split("│")[-2].strip() == "box"
