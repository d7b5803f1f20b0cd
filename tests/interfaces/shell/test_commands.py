"""The shell, driven through prompt-toolkit's pipe input: sentences, questions, `:commands`."""

from __future__ import annotations

import subprocess
import sys

import pytest

from tests.support.shell import SALLY_ANNE, lines, new_shell, typed
from tests.support.storytelling import SCENARIOS
from tomcli.interfaces.shell.app import handle
from tomcli.interfaces.shell.commands import COMMANDS, command, find, run_command
from tomcli.interfaces.shell.state import ShellState
from tomcli.language import ast
from tomcli.story.session import Limits, Session


def test_tell_the_story_and_ask_every_question_form():
    shell, out = typed(
        lines(
            *SALLY_ANNE,
            "Where is the marble?",
            "Where does Sally believe the marble is?",
            "Where will Sally look for the marble?",
            "Where does Anne think that Sally believes the marble is?",
            "Does Sally believe the marble is in the basket?",
            "Is the marble in the basket?",
            "What does Sally believe is in the basket?",
            "Who believes the marble is in the box?",
            "Does Sally see Anne?",
            "B_Anne B_Sally In(marble, x)",
        )
    )
    assert not shell.running or shell.failures == 0
    for answer in (
        "The marble is in the box.",
        "Sally believes the marble is in the basket.",
        "Sally will look for the marble in the basket.",
        "Anne believes that Sally believes the marble is in the basket.",
        "Yes.",
        "No.",
        "Sally believes the marble is in the basket.",
        "Anne believes the marble is in the box.",
        "basket.",
    ):
        assert answer in out


def test_a_typo_prints_a_caret_and_loses_nothing():
    shell, out = typed(lines(*SALLY_ANNE[:2], "Sally mvoes the marble to the box.", "Where is the marble?"))
    assert "<shell>:3:7: error: unexpected word 'mvoes'" in out
    assert "      |       ^^^^^" in out and "did you mean 'moves'?" in out
    assert "The marble is in the basket." in out
    assert [text for _, text in shell.session.accepted] == SALLY_ANNE[:2]


def test_a_refused_sentence_changes_nothing():
    shell, out = typed(lines(*SALLY_ANNE, "Sally puts the marble in the box. Anne leaves.", ":history"))
    assert "Sally is not in the room" in out
    assert shell.session.story.world.present == {"Anne"} and len(shell.session.accepted) == 4


def test_ctrl_c_cancels_the_line_and_ctrl_d_leaves():
    shell, _ = typed("Sally enters the room.\r", "Sally leaves", "\x03", "Where is", "\x03", "\x04")
    assert [text for _, text in shell.session.accepted] == ["Sally enters the room."]
    assert shell.failures == 0


def test_quit_stops_the_loop():
    shell, _ = typed(lines(":quit", "Sally enters."))
    assert not shell.running and shell.session.accepted == []


def test_undo_reset_and_history():
    shell, out = typed(
        lines(*SALLY_ANNE, ":undo", "Where is the marble?", ":history", ":reset", ":history", ":undo")
    )
    assert "took back: Anne moves the marble to the box." in out
    assert "The marble is in the basket." in out
    assert "   3  Sally leaves the room." in out
    assert "the story is empty again" in out and "the story is empty" in out
    assert "nothing to undo" in out and shell.session.accepted == []


def test_reset_keeps_the_settings_the_shell_was_started_with():
    shell = new_shell()
    shell.session = Session(
        open_containers=True,
        trust=ast.TrustPolicy.nobody,
        strict=True,
        speaker="Sally",
        limits=Limits(max_worlds=77, timeout=9.0),
    )
    handle(shell, "Sally enters.")
    before = shell.session
    handle(shell, ":reset")
    after = shell.session
    assert after is not before and after.accepted == [] and after.story.mark() == 0
    assert (after.open_containers, after.trust, after.strict, after.speaker, after.limits) == (
        True,
        ast.TrustPolicy.nobody,
        True,
        "Sally",
        Limits(max_worlds=77, timeout=9.0),
    )
    assert after.story.open_containers and after.story.trust is ast.TrustPolicy.nobody
    assert after.story.strict and after.story.max_worlds == 77


def test_formula_on_shows_the_query_behind_every_answer():
    _, out = typed(
        lines(
            *SALLY_ANNE,
            ":formula on",
            "Where does Anne think Sally believes the marble is?",
            ":formula off",
            "Where is the marble?",
            ":formula sideways",
        )
    )
    assert "  B_Anne B_Sally In(marble, x)" in out and "\n  In(marble, x)\n" not in out
    assert "formulas are on" in out and "':formula' takes on or off, not 'sideways'" in out


def test_beliefs_table():
    _, out = typed(lines(*SALLY_ANNE, "Sally puts the ball in the box.", ":beliefs"))
    assert "Sally is not in the room" in out  # she is out: the ball sentence is refused
    row = next(line for line in out.splitlines() if "Sally" in line and "marble" in line)
    assert row.split("│")[1:-1] == [
        " Sally ",
        " marble ",
        " basket            ",
        " —                     ",
        " basket               ",
    ]
    anne = next(line for line in out.splitlines() if "Anne" in line and "marble" in line)
    assert "box" in anne.split("│")[3] and "basket" in anne.split("│")[4]


def test_save_replays_to_the_same_state_and_load_reads_it_back(tmp_path):
    saved = tmp_path / "story.tom"
    shell, out = typed(lines(*SALLY_ANNE, "Where is the marble?", f":save {saved}"))
    assert f"saved 4 lines to {saved}" in out
    assert saved.read_text().splitlines()[1:] == [text for _, text in shell.session.accepted]
    run = subprocess.run(
        [sys.executable, "-m", "tomcli", "run", "--json", str(saved)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 0 and run.stdout == ""
    again, out = typed(lines(f":load {saved}", "Where does Sally believe the marble is?"))
    assert again.session.accepted == [(n + 2, t) for n, t in enumerate(SALLY_ANNE)]
    assert "loaded 4 lines" in out and "Sally believes the marble is in the basket." in out


def test_load_is_all_or_nothing(tmp_path):
    bad = tmp_path / "bad.tom"
    bad.write_text("Sally enters.\nSally puts the marble in the basket.\nSally puts the marble in the box.\n")
    shell, out = typed(lines("Anne enters.", f":load {bad}", f":load {tmp_path / 'missing.tom'}"))
    assert f"{bad}:3:16: error: the marble is already in the basket" in out
    assert "nothing was loaded" in out and "no such file" in out
    assert [t for _, t in shell.session.accepted] == ["Anne enters."]


def test_load_answers_the_files_questions():
    _, out = typed(lines(f":load {SCENARIOS / 'sally_anne.tom'}"))
    assert "A believes the red cube is in box 1." in out


def test_speaker_and_announcements():
    shell, out = typed(
        lines(
            *SALLY_ANNE,
            "Sally enters.",
            ":speaker Sally",
            "I have come to pick up the marble.",
            "Anne: I have come to pick up the marble.",
            "Sally reaches for the basket.",
            ":speaker off",
            "I have come to pick up the marble.",
            ":speaker sally",
        )
    )
    assert "» The marble is in the box." in out
    assert "» If you are looking for the marble, it is now in the box." in out
    assert out.count("»") == 2  # Anne knows: silence
    assert "who is speaking?" in out and "'sally' is not an agent's name" in out
    assert shell.session.speaker is None


def test_unknown_commands_suggest_the_closest():
    _, out = typed(lines(":hisotry", ":", ":help undo", ":help"))
    assert "unknown command ':hisotry'" in out and "did you mean ':history'?" in out
    assert ":undo  take back the last story sentence" in out
    for name, entry in COMMANDS.items():
        assert entry.help and f":{name}" in out


def test_commands_register_with_the_decorator():
    @command("echo-test", "TEXT", "say TEXT back", aliases=("et",))
    def echo(shell: ShellState, argument: str) -> None:
        shell.note(argument.upper())

    try:
        shell = new_shell()
        run_command(shell, ":et hello")
        assert "HELLO" in shell.console.export_text() and find("echo-test").synopsis == ":echo-test TEXT"
        with pytest.raises(ValueError, match="registered twice"):
            command("et", "", "again")(echo)
    finally:
        del COMMANDS["echo-test"]
        from tomcli.interfaces.shell import commands

        del commands._BY_ALIAS["et"]


def test_blank_lines_and_comments_do_nothing():
    shell = new_shell()
    for line in ("", "   ", "# a comment"):
        handle(shell, line)
    assert shell.failures == 0 and shell.session.accepted == []
