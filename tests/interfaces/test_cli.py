"""The `tom` command end to end: output, `--json` schema, expectations, exit codes, errors."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

import tomcli
from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS


def tom_process(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    """`python -m tomcli ARGS`, for what only the real process shows (completion scripts)."""
    return subprocess.run(
        [sys.executable, "-m", "tomcli", *args],
        capture_output=True,
        timeout=60,
        env={**os.environ, **(env or {})},
    )


def test_run_prints_each_question_with_its_answer():
    result = tom("run", str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 0, result.stderr
    lines = result.stdout.decode().splitlines()
    at = lines.index("Where does A believe the red cube is?")
    assert lines[at + 1] == "  A believes the red cube is in box 1."


def test_json_schema_one_object_per_question():
    result = tom("run", "--json", str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 0
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    questions = [line for line in (SCENARIOS / "sally_anne.tom").read_text().splitlines() if "=>" in line]
    assert len(records) == len(questions)
    for record in records:
        assert {"file", "line", "question", "formula", "answer", "say"} <= set(record)
        assert isinstance(record["file"], str) and isinstance(record["line"], int)
        assert isinstance(record["answer"], bool | list)
    by_question = {r["question"]: r for r in records}
    where = by_question["Where does A believe the red cube is?"]
    assert where["answer"] == ["box 1"] and where["formula"] == "B_A In(red cube, x)"
    assert by_question["Does A see B?"]["answer"] is False
    assert by_question["B_x In(red cube, y)"]["answer"] == [["A", "box 1"], ["B", "box 2"]]
    assert by_question["Who believes the red cube is in box 1?"]["answer"] == ["A"]


def test_run_reads_standard_input_and_several_files():
    story = b"A and B are in the room.\nA puts the cube in box 1.\nWhere is the cube?\n"
    result = tom("run", "--json", "-", str(SCENARIOS / "second_order.tom"), stdin=story)
    records = [json.loads(line) for line in result.stdout.decode().splitlines()]
    assert records[0]["file"] == "<stdin>" and records[0]["answer"] == ["box 1"]
    assert records[1]["file"].endswith("second_order.tom")


def test_check_passes_the_scenarios():
    result = tom("check", str(SCENARIOS))
    assert result.returncode == 0, result.stdout.decode() + result.stderr.decode()
    last = result.stdout.decode().splitlines()[-1]
    assert last.endswith(" passed, 0 failed") and int(last.split()[0]) > 100


def test_check_reports_failures_with_file_and_line(tmp_path):
    story = tmp_path / "wrong.tom"
    story.write_text(
        "A is in the room.\nA puts the cube in box 1.\nWhere is the cube? => box 2\n"
        "Where is the cube? => box 1\n"
    )
    result = tom("check", str(story))
    out = result.stdout.decode()
    assert result.returncode == 1
    assert f"{story}:3" in out and "expected: box 2" in out and "got:      box 1" in out
    assert out.splitlines()[-1] == "1 passed, 1 failed"


def test_bad_input_is_one_clear_error_without_traceback(tmp_path):
    story = tmp_path / "bad.tom"
    story.write_text("A is in the room.\nA jumpz into box 1.\n")
    result = tom("run", str(story))
    err = result.stderr.decode()
    assert result.returncode == 1
    assert err.startswith(f"{story}:2:3: error: unexpected word 'jumpz'")
    assert "Traceback" not in err and "^" in err and "expected:" in err


def test_binary_and_non_utf8_files(tmp_path):
    nul = tmp_path / "nul.tom"
    nul.write_bytes(b"A is in the room.\nA en\0ters.\n")
    result = tom("run", str(nul))
    assert (
        result.returncode == 1 and f"{nul}:2:5: error: the file contains a NUL byte" in result.stderr.decode()
    )
    latin = tmp_path / "latin.tom"
    latin.write_bytes("A is in the room.\nA puts the cr\xe8me in box 1.\n".encode("latin-1"))
    result = tom("run", str(latin))
    assert (
        result.returncode == 1
        and f"{latin}:2:14: error: the file is not valid UTF-8" in result.stderr.decode()
    )


def test_missing_file_and_usage_errors():
    result = tom("run", "no/such/story.tom")
    assert result.returncode == 1 and "no such file" in result.stderr.decode()
    assert "Traceback" not in result.stderr.decode()
    assert tom("run").returncode == 2
    assert tom("frobnicate").returncode == 2


def test_an_error_keeps_the_answers_before_it(tmp_path):
    story = tmp_path / "half.tom"
    story.write_text("A is in the room.\nA puts the cube in box 1.\nWhere is the cube?\nB leaves.\n")
    result = tom("run", str(story))
    assert "The cube is in box 1." in result.stdout.decode()
    assert f"{story}:4:1: error: B is not in the room" in result.stderr.decode()


def test_check_of_a_directory_without_stories_is_a_usage_error(tmp_path):
    """Nothing to check is not "1 failed": it says so, checks nothing, and exits 2."""
    (tmp_path / "notes.txt").write_text("A enters.\n")
    result = tom("check", str(tmp_path), str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 2 and result.stdout == b""
    assert result.stderr.decode() == f"error: '{tmp_path}' has no .tom files under it; nothing to check\n"


def test_check_warns_of_a_story_without_expectations(tmp_path):
    story = tmp_path / "plain.tom"
    story.write_text("A enters.\nDoes A see A?\n")
    result = tom("check", str(story), str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 0
    assert result.stderr.decode() == f"warning: {story} has no expectations ('Question? => answer')\n"


def test_run_says_how_many_lines_of_the_story_were_not_read(tmp_path):
    story = tmp_path / "half.tom"
    story.write_text("A enters.\nB leaves.\nA leaves.\n\nDoes A see A?\n")
    err = tom("run", str(story)).stderr.decode()
    assert err.startswith(f"{story}:2:1: error: B is not in the room")
    assert err.endswith("\n  2 more lines of this story not read\n")  # the blank line aside
    story.write_text("A enters.\nB leaves.\n")
    assert "not read" not in tom("run", str(story)).stderr.decode()


def test_one_file_may_hold_several_stories_each_told_on_its_own(tmp_path):
    """`---` ends a story: the next starts from nothing, and a refused line ends only its own story."""
    story = tmp_path / "two.tom"
    story.write_text(
        "A enters.\nB leaves.\nDoes A see A? => yes\n---\n"
        "B enters.\nDoes B see B? => yes\nDoes B see A? => no\n"
    )
    result = tom("check", str(story))
    err = result.stderr.decode()
    assert result.returncode == 1 and result.stdout.decode().splitlines()[-1] == "1 passed, 2 failed"
    assert err.startswith(f"{story}:2:1: error: B is not in the room")
    assert "1 more line of this story not read" in err
    assert f"{story}:7:12: error: no agent called 'A' in the story" in err  # A was in the other story


def test_json_with_the_console_asked_for_says_the_console_is_replaced():
    story = str(SCENARIOS / "sally_anne.tom")
    warned = tom("run", "--json", "--say", "console", story)
    assert warned.returncode == 0 and all(line.startswith(b"{") for line in warned.stdout.splitlines())
    assert warned.stderr.decode() == "warning: --json prints JSON records in place of the console's answers\n"
    assert tom("run", "--json", story).stderr == b""


def test_version():
    result = tom("--version")
    assert result.returncode == 0 and result.stdout.decode() == f"tom {tomcli.__version__}\n"


def test_shell_completion_is_offered_for_bash_zsh_and_fish():
    assert "--install-completion" in tom("--help").stdout.decode()
    named = {"_TYPER_COMPLETE_TEST_DISABLE_SHELL_DETECTION": "1"}  # take the shell's name, not the parent's
    for shell, marker in (
        ("bash", "complete -o default -F _tom_completion tom"),
        ("zsh", "#compdef tom"),
        ("fish", "complete --command tom"),
    ):
        result = tom_process("--show-completion", shell, env=named)
        assert result.returncode == 0 and marker in result.stdout.decode(), shell


def test_help_lists_every_command():
    result = tom("--help")
    lines = result.stdout.decode().splitlines()
    table = lines[next(i for i, line in enumerate(lines) if "Commands" in line) + 1 :]
    rows = table[: next(i for i, line in enumerate(table) if line.startswith("╰"))]
    assert result.returncode == 0
    assert [row[2:].split()[0] for row in rows if row[2:3].strip()] == [
        "run",
        "check",
        "draw",
        "eval",
        "listen",
        "shell",
        "track",
    ]


OTHER_COMMAND_MODULES = (
    "tomcli.interfaces.commands.draw",
    "tomcli.interfaces.commands.eval",
    "tomcli.interfaces.commands.listen",
    "tomcli.interfaces.commands.shell",
    "tomcli.interfaces.commands.track",
)


def modules_loaded_by(command: str) -> set[str]:
    """The modules `tom COMMAND sally_anne.tom` has imported when it ends."""
    program = (
        "import sys\n"
        f"sys.argv = ['tom', {command!r}, {str(SCENARIOS / 'sally_anne.tom')!r}]\n"
        "from tomcli.interfaces.cli import main\n"
        "try:\n    main()\n"
        "finally:\n    print(' '.join(sorted(sys.modules)), file=sys.stderr)\n"
    )
    result = subprocess.run([sys.executable, "-c", program], capture_output=True, timeout=60)
    assert result.returncode == 0
    return set(result.stderr.decode().split())


@pytest.mark.parametrize("command", ["run", "check"])
def test_run_and_check_start_without_the_other_commands(command):
    """`tom run` and `tom check` are what scripts call: they must not pay for the other commands."""
    loaded = modules_loaded_by(command)
    assert f"tomcli.interfaces.commands.{command}" in loaded
    assert loaded.isdisjoint([*OTHER_COMMAND_MODULES, "prompt_toolkit", "graphviz", "rich"])


def test_run_starts_without_what_only_check_needs():
    loaded = modules_loaded_by("run")
    check_only = ["tomcli.interfaces.commands.check", "tomcli.interfaces.junit", "tomcli.interfaces.outputs"]
    assert "tomcli.interfaces.commands.run" in loaded and loaded.isdisjoint(check_only)


def test_a_story_past_the_bound_on_worlds_is_warned_of_at_its_line_and_answered(tmp_path):
    story = tmp_path / "tellings.tom"
    story.write_text(
        "A, B, C and D are in the room.\nA puts the marble in box 1.\n"
        + "".join(
            f"{'ABCD'[k % 4]} tells {'ABCD'[(k + 3) % 4]} that the marble is in box {k % 3 + 1}.\n"
            for k in range(5)
        )
        + "Where does D think the marble is? => box 2\n"
    )
    result = tom("run", str(story), "--max-worlds", "40")
    assert result.returncode == 0, result.stderr
    warning = result.stderr.decode()
    assert (
        f"{story}:" in warning and ": warning: the belief model would grow past --max-worlds here" in warning
    )
    assert "Traceback" not in warning and warning.count("warning:") == 1
    assert "D believes the marble is in box 2." in result.stdout.decode()


@pytest.mark.parametrize("command", ["run", "check", "draw", "eval", "listen", "shell", "track"])
def test_help_shows_the_help_of_every_argument(command):
    """click 8.5 with typer 0.24 drops arguments' help texts: the bounds on click keep them."""
    import click
    import typer.main

    from tomcli.interfaces import cli

    group = typer.main.get_command(cli.app)
    assert isinstance(group, click.Group)
    loaded = group.get_command(click.Context(group), command)
    assert loaded is not None
    arguments = [p for p in loaded.params if isinstance(p, click.Argument)]
    shown = " ".join(tom(command, "--help").stdout.decode().split())
    for argument in arguments:
        text = getattr(argument, "help", None)
        assert text, f"{command} {argument.name} has no help"
        assert " ".join(text.split())[:30] in shown.replace("│ ", ""), (command, argument.name)
