"""The shell's `:draw` and `:show`, registered through the shell's command registry."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import pytest

from tests.support.programs import requires
from tests.support.shell import told_shell
from tomcli.interfaces.shell.commands import COMMANDS, load_command_modules, run_command
from tomcli.interfaces.shell.state import ShellState

SALLY_ANNE = [
    "A and B are in the room.",
    "A puts the red cube into box 1.",
    "A leaves the room.",
    "B moves the red cube to box 2.",
]


@pytest.fixture
def shell() -> ShellState:
    return told_shell(SALLY_ANNE)


def output(shell: ShellState) -> str:
    return shell.console.export_text()


def test_draw_and_show_are_registered_with_help():
    load_command_modules()
    assert COMMANDS["draw"].path and COMMANDS["draw"].usage == "[FILE]"
    assert "who points where" in COMMANDS["show"].help


@requires("dot", "graphviz")
def test_draw_writes_the_current_state_and_prints_its_path(shell, tmp_path):
    target = tmp_path / "now.svg"
    run_command(shell, f":draw {target}")
    assert f"wrote {target} (s4: 2 worlds (2 before contraction))" in output(shell)
    texts = {t.text for t in ET.parse(target).getroot().iter("{http://www.w3.org/2000/svg}text")}
    assert {"w0", "w1", "In(red cube, box 2)", "In(red cube, box 1)", "A", "B", "A, B"} <= texts


@requires("dot", "graphviz")
def test_draw_without_a_name_writes_state_svg_here(shell, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    run_command(shell, ":draw")
    assert (tmp_path / "state.svg").read_bytes().lstrip().startswith(b"<?xml")


def test_draw_follows_the_story_as_it_changes(shell, tmp_path):
    run_command(shell, ":undo")
    run_command(shell, f":draw {tmp_path / 'before.dot'}")
    assert "In(red cube, box 1)" in (tmp_path / "before.dot").read_text()
    assert "s2: 1 world" in output(shell)


def test_show_prints_each_world_its_atoms_and_where_each_agent_points(shell):
    run_command(shell, ":show")
    rows = output(shell).splitlines()
    actual = next(row for row in rows if "w0 (actual)" in row)
    other = next(row for row in rows if row.startswith("│ w1 "))
    assert [cell.strip() for cell in actual.split("│")[2:5]] == ["In(red cube, box 2)", "w1", "w0"]
    assert [cell.strip() for cell in other.split("│")[2:5]] == ["In(red cube, box 1)", "w1", "w1"]


def test_bad_arguments_are_errors_and_the_shell_goes_on(shell, tmp_path):
    run_command(shell, f":draw {tmp_path / 'state.bmp'}")
    run_command(shell, ":show everything")
    text = output(shell)
    assert "unknown picture format '.bmp'" in text
    assert "':show' takes no argument" in text
    assert shell.failures == 2 and shell.running
    assert not (tmp_path / "state.bmp").exists()


def test_draw_writes_json(shell, tmp_path):
    run_command(shell, f":draw {tmp_path / 'now.json'}")
    (state,) = json.loads((tmp_path / "now.json").read_text())["states"]
    assert state["name"] == "s4" and state["actual"] == "w0" and len(state["worlds"]) == 2
    assert "wrote" in output(shell) and shell.failures == 0


@requires("dot", "graphviz")
def test_draw_writes_pdf(shell, tmp_path):
    run_command(shell, f":draw {tmp_path / 'now.pdf'}")
    assert (tmp_path / "now.pdf").read_bytes().startswith(b"%PDF-")


def test_draw_without_a_name_says_where_it_wrote_and_never_overwrites(shell, tmp_path, monkeypatch):
    """`:draw` wrote state.svg into the current directory without saying where, over any old one."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "state.svg").write_text("an old picture")
    run_command(shell, ":draw")
    assert (tmp_path / "state.svg").read_text() == "an old picture"
    refused = output(shell)  # (each `output` takes what was printed since the last)
    assert "'state.svg' exists" in refused and "':draw! state.svg'" in refused
    run_command(shell, f":draw {tmp_path / 'now.dot'}")
    run_command(shell, f":draw {tmp_path / 'now.dot'}")
    assert f"wrote {tmp_path / 'now.dot'}" in output(shell) and shell.failures == 2
    run_command(shell, f":draw! {tmp_path / 'now.dot'} --why Where is the red cube?")
    assert shell.failures == 2


def test_draw_names_the_whole_path_of_a_relative_file(shell, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    run_command(shell, ":draw here.dot")
    assert f"wrote {tmp_path / 'here.dot'} (" in output(shell)
