"""What `tom` writes besides its answers: JUnit XML, files written whole or not at all, never over
an input; a progress bar and colour on a terminal only; and a standard output that cannot be written."""

from __future__ import annotations

import os
import pty
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree

import pytest

from tests.support.cli import tom
from tests.support.storytelling import SCENARIOS
from tomcli.interfaces.outputs import atomic_output

SALLY = str(SCENARIOS / "sally_anne.tom")
TOM = [sys.executable, "-m", "tomcli"]


def test_junit_has_one_testcase_per_expectation_and_an_error_per_refusal(tmp_path):
    story = tmp_path / "story.tom"
    story.write_text(
        "A enters.\nDoes A see A? => yes\nDoes A see A? => no\n---\nB leaves.\nDoes B see B? => yes\n"
    )
    report = tmp_path / "report.xml"
    result = tom("check", str(story), SALLY, "--junit", str(report))
    assert result.returncode == 1
    suites = ElementTree.parse(report).getroot()
    (suite,) = suites
    cases = suite.findall("testcase")
    expectations = sum("=>" in line for line in Path(SALLY).read_text().splitlines())
    assert len(cases) == 3 + expectations
    assert suites.attrib["tests"] == suite.attrib["tests"] == str(len(cases))
    assert (suite.attrib["failures"], suite.attrib["errors"]) == ("1", "1")
    first, wrong, refused = cases[:3]
    assert first.attrib == {
        "classname": str(story),
        "name": "line 2: Does A see A?",
        "file": str(story),
        "line": "2",
    }
    assert list(first) == []
    (failure,) = wrong
    assert failure.tag == "failure" and failure.text == "expected: no\ngot:      yes (Yes.)"
    (error,) = refused
    assert error.tag == "error" and error.attrib["message"].startswith(
        f"{story}:5:1: error: B is not in the room"
    )
    assert all(case.attrib["classname"] == SALLY and not list(case) for case in cases[3:])


def test_an_output_that_is_an_input_is_refused(tmp_path):
    story = tmp_path / "story.tom"
    story.write_text("A enters.\nDoes A see A? => yes\n")
    result = tom("check", str(story), "--junit", str(story))
    assert result.returncode == 2 and b"is also an input" in result.stderr
    assert story.read_text() == "A enters.\nDoes A see A? => yes\n"


def test_a_file_is_replaced_only_once_it_is_written_whole(tmp_path):
    old = tmp_path / "out.txt"
    old.write_text("before\n")
    old.chmod(0o640)
    with pytest.raises(KeyboardInterrupt), atomic_output(old, "--out") as handle:
        handle.write("half")
        raise KeyboardInterrupt
    assert old.read_text() == "before\n" and os.listdir(tmp_path) == ["out.txt"]  # no temporary left
    with atomic_output(old, "--out") as handle:
        handle.write("after\n")
    assert old.read_text() == "after\n" and os.listdir(tmp_path) == ["out.txt"]
    assert old.stat().st_mode & 0o777 == 0o640  # the file's own permissions kept


# ---------------------------------------------------------------- on a terminal, and not


def on_a_terminal(*args: str) -> str:
    """What the command writes when stdout and stderr are a terminal."""
    leader, follower = pty.openpty()
    env = {key: value for key, value in os.environ.items() if key not in ("NO_COLOR", "TERM")}
    process = subprocess.Popen([*TOM, *args], stdout=follower, stderr=follower, env={**env, "TERM": "xterm"})
    os.close(follower)
    written = b""
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:  # the terminal is gone once the command has exited
            break
        if not chunk:
            break
        written += chunk
    process.wait(timeout=60)
    os.close(leader)
    return written.decode()


def test_check_shows_a_progress_bar_and_a_red_fail_on_a_terminal_only(tmp_path):
    story = tmp_path / "wrong.tom"
    story.write_text("A enters.\nDoes A see A? => no\n")
    shown = on_a_terminal("check", str(story), str(SCENARIOS))
    assert "checking" in shown and "\x1b[31mFAIL\x1b[0m" in shown and "\x1b[31m1 failed\x1b[0m" in shown
    piped = subprocess.run([*TOM, "check", str(story), str(SCENARIOS)], capture_output=True)
    assert b"\x1b" not in piped.stdout + piped.stderr and b"checking" not in piped.stderr
    assert piped.stdout.decode().splitlines()[0] == f"FAIL {story}:2: Does A see A?"


def test_eval_shows_a_progress_bar_on_a_terminal_only(tmp_path):
    data = tmp_path / "s.txt"
    data.write_text("1 Ava entered the garage.\n2 Is Ava in the garage?\tno\t1\n")
    shown = on_a_terminal("eval", "tomi", str(data))
    assert "answering" in shown and "\x1b[31m1 failed\x1b[0m" in shown
    piped = subprocess.run([*TOM, "eval", "tomi", str(data)], capture_output=True)
    assert b"\x1b" not in piped.stdout + piped.stderr and piped.stderr == b""


# ---------------------------------------------------------------- standard output unusable

COMMANDS = [["run", SALLY], ["check", SALLY], ["eval", "tomi", "{tomi}"], ["--help"]]


def with_tomi_file(command: list[str], folder: Path) -> list[str]:
    data = folder / "s.txt"
    data.write_text("1 Ava entered the garage.\n2 Is Ava in the garage?\tyes\t1\n")
    return [str(data) if word == "{tomi}" else word for word in command]


@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: c[0])
def test_a_full_standard_output_is_one_line_of_error(command, tmp_path):
    with open("/dev/full", "w") as full:
        result = subprocess.run(
            [*TOM, *with_tomi_file(command, tmp_path)], stdout=full, stderr=subprocess.PIPE
        )
    assert result.returncode == 1
    assert result.stderr.decode() == "error: cannot write to standard output: No space left on device\n"


@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: c[0])
def test_a_closed_standard_output_is_one_line_of_error(command, tmp_path):
    closing = ["sh", "-c", 'exec "$@" >&-', "sh"]
    result = subprocess.run([*closing, *TOM, *with_tomi_file(command, tmp_path)], capture_output=True)
    assert result.returncode == 1 and result.stderr.decode() == "error: standard output is closed\n"


def test_a_reader_that_stops_reading_ends_the_command_quietly(tmp_path):
    """`tom run … | head -1`: no error, no traceback, and not exit 0 (the answers were not all taken)."""
    story = tmp_path / "long.tom"
    story.write_text("A enters.\n" + "Does A see A?\n" * 20000)
    process = subprocess.Popen([*TOM, "run", str(story)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert process.stdout is not None and process.stderr is not None
    process.stdout.read(10)
    process.stdout.close()
    assert process.wait(timeout=60) == 1 and process.stderr.read() == b""


@pytest.mark.parametrize(
    ("command", "first_words"), [(["run", "--json"], b'{"file"'), (["check"], b"0 passed, 1 failed")]
)
def test_a_closed_standard_error_drops_diagnostics_instead_of_mixing_them_into_stdout(
    command, first_words, tmp_path
):
    story = tmp_path / "s.tom"
    story.write_text("Sally is in the room.\nWhere is Sally?\nA puts the ball.\n")
    closing = ["sh", "-c", 'exec "$@" 2>&-', "sh"]
    result = subprocess.run([*closing, *TOM, *command, str(story)], stdout=subprocess.PIPE)
    assert result.returncode == 1  # the exit code still says it
    (line,) = result.stdout.splitlines()  # the answer, or the count, and nothing else
    assert line.startswith(first_words)


def test_a_read_only_output_is_refused_before_any_work(tmp_path):
    report = tmp_path / "report.xml"
    report.write_text("precious\n")
    report.chmod(0o444)
    result = tom("check", SALLY, "--junit", str(report))
    assert result.returncode == 2 and report.read_text() == "precious\n"
    assert result.stderr.decode() == (
        f"error: cannot write --junit '{report}': the file is read-only "
        "(make it writable, or choose another name)\n"
    )


def test_a_fifo_output_receives_the_report_and_stays_a_fifo(tmp_path):
    fifo = tmp_path / "report.fifo"
    os.mkfifo(fifo)
    reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE)
    result = tom("check", SALLY, "--junit", str(fifo))
    written, _ = reader.communicate(timeout=30)
    assert result.returncode == 0 and written.startswith(b"<?xml")
    assert fifo.is_fifo() and os.listdir(tmp_path) == ["report.fifo"]


# ---------------------------------------------------------------- outputs that would destroy inputs

STORY = "A enters.\nDoes A see A? => yes\n"


@pytest.mark.parametrize(
    "command",
    [
        ["check", "-", "--junit", "{input}"],
        ["draw", "-", "-o", "{input}"],
        ["track", "--events-out", "{input}"],
    ],
    ids=lambda c: c[0],
)
def test_an_output_that_is_the_standard_input_is_refused(command, tmp_path):
    given = tmp_path / ("events.jsonl" if command[0] == "track" else "story.dot")
    given.write_text(STORY)
    with given.open("rb") as stdin:
        result = subprocess.run(
            [*TOM, *(str(given) if word == "{input}" else word for word in command)],
            stdin=stdin,
            capture_output=True,
            timeout=120,
        )
    assert result.returncode == 2 and b"is also an input" in result.stderr, result.stderr
    assert given.read_text() == STORY


def hitom_folder(root: Path) -> Path:
    sample = root / "Tell" / "MC" / "length_1" / "sample_1"
    sample.mkdir(parents=True)
    for order in (0, 1):
        (sample / f"order_{order}.txt").write_text(
            "Story:\n1 Ava entered the garage.\nQuestion: Where is Ava?\nAnswer: garage\n"
        )
    return sample


@pytest.mark.parametrize("option", ["--disagreements", "--summary-json"])
def test_an_output_inside_an_input_folder_is_refused(option, tmp_path):
    sample = hitom_folder(tmp_path)
    before = (sample / "order_0.txt").read_text()
    result = tom("eval", "hitom", str(tmp_path), option, str(sample / "order_0.txt"))
    assert result.returncode == 2 and b"is also an input" in result.stderr
    assert (sample / "order_0.txt").read_text() == before


def test_two_outputs_naming_the_same_file_are_refused(tmp_path):
    data = tmp_path / "s.txt"
    data.write_text("1 Ava entered the garage.\n2 Is Ava in the garage?\tno\t1\n")
    out = tmp_path / "out.txt"
    result = tom("eval", "tomi", str(data), "--disagreements", str(out), "--summary-json", str(out))
    assert result.returncode == 2 and not out.exists()
    assert result.stderr.decode() == f"error: --disagreements and --summary-json both name '{out}'\n"


def test_an_output_that_is_the_trace_beside_a_tomi_file_is_refused(tomi_file):
    trace = tomi_file.with_suffix(".trace")
    before = trace.read_text()
    result = tom("eval", "tomi", str(tomi_file), "--summary-json", str(trace))
    assert result.returncode == 2 and trace.read_text() == before
