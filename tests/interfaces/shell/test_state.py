"""What the shell prints for an answer: its expectation checked, as `tom check` does."""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest

from tests.support.shell import SALLY_ANNE, lines, new_shell, typed
from tomcli.interfaces.shell.app import interactive, interruptible
from tomcli.interfaces.shell.commands import COMMANDS, command, run_command
from tomcli.interfaces.shell.history import autosave_path, history_path, newest_unsaved, open_history
from tomcli.story.story import Story


def test_an_expectation_met_says_ok_and_one_missed_says_fail():
    """`Where is the cube? => box 2` printed the answer with no PASS or FAIL."""
    shell, out = typed(lines(*SALLY_ANNE, "Where is the marble? => box", "Where is the marble? => basket"))
    assert "ok   <shell>:5: Where is the marble?" in out
    assert "FAIL <shell>:5: Where is the marble?" in out  # (questions take no line of `:history`)
    assert "  expected: basket\n" in out and "  got:      box (The marble is in the box.)" in out
    assert shell.failures == 1


def test_sentences_of_one_line_are_numbered_as_the_story_numbers_them(tmp_path):
    """Three sentences on one shell line were all cited as "(line 1)" in `Why?`."""
    saved = tmp_path / "story.tom"
    shell, out = typed(
        lines(
            "Sally and Anne are in the room. Sally puts the marble in the basket. Sally leaves the room.",
            "Anne moves the marble to the box.",
            "Where does Sally believe the marble is?",
            "Why?",
            ":history",
            f":save {saved}",
        )
    )
    assert "(line 2)" in out and "(line 3)" in out and "(line 4)" in out and "(line 1)" not in out
    assert "   3  Sally leaves the room.\n" in out and "   4  Anne moves the marble to the box.\n" in out
    assert saved.read_text().splitlines()[1:] == SALLY_ANNE  # `tom run` of it cites the same lines
    assert shell.failures == 0


def test_a_refused_sentence_of_a_line_takes_back_the_whole_line_and_points_into_it():
    shell, out = typed(lines("Sally enters. Anne mvoes."))
    assert shell.session.accepted == [] and "unexpected word 'mvoes'" in out
    shown = next(line for line in out.splitlines() if "| Sally enters. Anne mvoes." in line)  # as typed
    caret = next(line for line in out.splitlines() if "^" in line)
    assert caret.index("^") == shown.index("mvoes")


def told(shell) -> list[str]:
    return [text for _, text in shell.session.accepted]


def test_ctrl_c_in_a_sentence_puts_back_the_half_changed_story(monkeypatch):
    """Ctrl-C during a long line closed the shell (exit 130) and lost the story."""
    shell = new_shell()
    for line in SALLY_ANNE:
        interruptible(shell, line)
    original = Story.tell

    def interrupted(story: Story, statement) -> None:
        monkeypatch.setattr(Story, "tell", original)  # once
        story.tell_part(statement)  # the story changes, then Ctrl-C arrives before the history does
        raise KeyboardInterrupt

    monkeypatch.setattr(Story, "tell", interrupted)
    interruptible(shell, "Sally enters the room.")
    assert "interrupted: the story is as it was (4 lines)" in shell.console.export_text()
    assert told(shell) == SALLY_ANNE and shell.session.story.world.present == {"Anne"}
    assert shell.running
    interruptible(shell, "Where does Sally believe the marble is?")
    assert "Sally believes the marble is in the basket." in shell.console.export_text()


def test_ctrl_c_in_a_command_returns_to_the_prompt():
    @command("slow-test", "", "a command that the user interrupts")
    def slow(shell, argument: str) -> None:
        raise KeyboardInterrupt

    try:
        shell, out = typed(lines(*SALLY_ANNE, ":slow-test", "Where is the marble?"))
    finally:
        del COMMANDS["slow-test"]
    assert "interrupted: the story is as it was (4 lines)" in out
    assert "The marble is in the box." in out and told(shell) == SALLY_ANNE


def test_ctrl_c_while_loading_loads_nothing(monkeypatch, tmp_path):
    story = tmp_path / "story.tom"
    story.write_text("\n".join(SALLY_ANNE) + "\n")
    shell = new_shell()
    interruptible(shell, "Bob enters.")
    calls = []
    original = Story.tell

    def interrupted_at_the_third(story: Story, statement) -> None:
        calls.append(statement)
        if len(calls) == 3:
            monkeypatch.setattr(Story, "tell", original)
            raise KeyboardInterrupt
        original(story, statement)

    monkeypatch.setattr(Story, "tell", interrupted_at_the_third)
    interruptible(shell, f":load {story}")
    assert told(shell) == ["Bob enters."] and set(shell.session.story.world.agents) == {"Bob"}


def test_leaving_an_unsaved_story_keeps_it_and_says_where(private_state_directory):
    _, out = typed(lines(*SALLY_ANNE))
    kept = newest_unsaved()
    assert kept is not None and kept.parent == private_state_directory
    assert kept.name.startswith("unsaved-") and kept.suffix == ".tom"
    assert f"it is kept in {kept}" in out and f":load {kept}" in out
    assert kept.read_text().splitlines()[1:] == SALLY_ANNE
    again, _ = typed(lines(f":load {kept}", "Where is the marble?"))
    assert told(again) == SALLY_ANNE


def test_each_session_keeps_its_own_unsaved_story_and_the_next_names_the_newest(private_state_directory):
    typed(lines("Sally enters."))
    first = newest_unsaved()
    _, out = typed(lines("Anne enters."))
    second = newest_unsaved()
    assert first is not None and second is not None and first != second
    assert first.read_text().splitlines()[1:] == ["Sally enters."]  # not overwritten
    assert second.read_text().splitlines()[1:] == ["Anne enters."]
    assert f"a story left unsaved is kept in {first}" in " ".join(out.split())
    assert autosave_path() not in (first, second)  # a third session would keep a third file


def test_a_saved_or_empty_story_leaves_quietly(tmp_path):
    _, out = typed(lines(*SALLY_ANNE, f":save {tmp_path / 'story.tom'}"))
    assert "kept in" not in out and newest_unsaved() is None
    _, out = typed(lines(":help"))
    assert "kept in" not in out and newest_unsaved() is None
    _, out = typed(lines(f":load {tmp_path / 'story.tom'}"))
    assert "kept in" not in out


def test_save_over_an_existing_file_on_a_full_disk_keeps_the_old_file(tmp_path, monkeypatch):
    """The old file was replaced by a 4 KB fragment."""
    saved = tmp_path / "story.tom"
    saved.write_text("# the old story\nSally enters.\n")
    shell = new_shell()
    for line in SALLY_ANNE:
        shell.tell(line)

    real_fdopen = os.fdopen

    class FullDisk:
        """A file that takes the first 16 bytes, then fails as a full disk does."""

        def __init__(self, *args, **kwargs) -> None:
            self.file = real_fdopen(*args, **kwargs)

        def __enter__(self):
            return self

        def __exit__(self, *exc) -> None:
            self.close()

        def close(self) -> None:
            self.file.close()

        @property
        def buffer(self):  # bytes go to the same failing file
            return self

        def write(self, data: bytes) -> int:
            self.file.write(data[:16].decode())
            self.file.flush()
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fdopen", FullDisk)
    run_command(shell, f":save! {saved}")
    monkeypatch.undo()
    out = shell.console.export_text()
    assert "cannot write" in out and "No space left on device" in out
    assert saved.read_text() == "# the old story\nSally enters.\n"
    assert list(tmp_path.iterdir()) == [saved]  # no temporary file left behind


def test_undo_takes_back_one_sentence_of_a_line_of_two():
    """`:undo` took back a whole line; the README says the last sentence."""
    shell, out = typed(
        lines(
            *SALLY_ANNE[:2],
            "Sally leaves the room. Anne moves the marble to the box.",
            ":undo",
            "Where is the marble?",
            ":history",
            ":undo",
            ":history",
        )
    )
    assert "took back: Anne moves the marble to the box." in out
    assert "The marble is in the basket." in out
    assert "   3  Sally leaves the room.\n" in out
    assert "took back: Sally leaves the room." in out
    assert told(shell) == SALLY_ANNE[:2] and shell.session.story.world.present == {"Sally", "Anne"}


def test_error_positions_and_history_count_the_same_lines():
    """A typo after `:history` was line 4 while `:history` showed it as line 3."""
    _, out = typed(lines(*SALLY_ANNE[:2], ":history", ":formula on", "Sally mvoes the marble.", ":history"))
    assert "<shell>:3:7: error: unexpected word 'mvoes'" in out
    assert "   2  Sally puts the marble in the basket." in out


def test_speaker_must_be_an_agent_of_the_story():
    shell, out = typed(
        lines(":speaker Sally", *SALLY_ANNE, ":speaker Bob", ":speaker Sallie", ":speaker Anne")
    )
    assert "'Sally' is not an agent of the story" in out and "tell the story first" in out
    assert "'Bob' is not an agent of the story" in out and "expected: Sally, Anne" in out
    assert "did you mean ':speaker Sally'?" in out
    assert shell.session.speaker == "Anne" and shell.failures == 3


def test_load_of_a_missing_file_hints_about_load_not_standard_input(tmp_path):
    _, out = typed(lines(f":load {tmp_path / 'nosuch.tom'}"))
    assert "no such file" in out and "':load' reads one .tom story file" in out
    assert "'-'" not in out


def test_a_history_file_that_is_a_directory_warns_once_and_the_shell_goes_on():
    """ "Unhandled exception in event loop" at every prompt."""
    history_path().mkdir(parents=True)
    shell = new_shell()
    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import DummyOutput

    with create_pipe_input() as pipe:
        pipe.send_text(lines(*SALLY_ANNE, "Where is the marble?") + "\x04")
        interactive(shell, open_history(shell.warn), input=pipe, output=DummyOutput())
    out = shell.console.export_text()
    assert out.count("history is not kept") == 1 and "The marble is in the box." in out


@pytest.mark.parametrize("agents", [12])
def test_show_lists_agents_in_story_order(agents):
    from tomcli.interfaces.shell.commands import load_command_modules

    load_command_modules()
    names = [f"A{i}" for i in range(agents)]
    shell = new_shell()
    shell.tell(", ".join(names[:-1]) + f" and {names[-1]} are in the room.")
    run_command(shell, ":show")
    header = next(row for row in shell.console.export_text().splitlines() if "A0 →" in row)
    assert [cell.strip().removesuffix(" →") for cell in header.split("┃")[3:-1]] == names


def test_saved_text_is_what_was_told(tmp_path):
    shell = new_shell()
    for line in SALLY_ANNE:
        shell.tell(line)
    assert shell.save(Path(tmp_path / "s.tom")) == 4 and not shell.unsaved


def test_each_new_name_is_noted_where_it_first_appears_at_the_prompt():
    shell = new_shell()
    shell.tell("Sally and Anne are in the room.")
    shell.tell("Sally puts the marble in the basket. Anne moves the marbel to the box.")
    shell.tell("Where is the marble?")
    out = shell.console.export_text()
    assert "new: agent Sally, Anne" in out
    assert "new: object marble, marbel; container basket, box" in out
    assert "'marbel' is a new name, one typo away from 'marble'" in out
    assert out.count("new:") == 2  # a question names nothing new


def test_batch_mode_notes_no_new_names():
    shell = new_shell()
    shell.batch = True
    shell.tell("Sally is in the room.")
    assert "new:" not in shell.console.export_text()
