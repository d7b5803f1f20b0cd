"""Drawing to a file: the suffix picks the format, DOT text stands in where `dot` is missing, and a
file that cannot be written is a clear error."""

from __future__ import annotations

import json

import graphviz
import pytest

from tests.support.storytelling import SCENARIOS
from tomcli.errors import TomError
from tomcli.interfaces.draw.files import DotMissing, output_format, write_drawing, write_picture
from tomcli.interfaces.draw.graphs import Replay, Snapshot, state_graph
from tomcli.sources import read_lines


def steps() -> list[Snapshot]:
    path = str(SCENARIOS / "sally_anne.tom")
    return Replay.of_lines(path, enumerate(read_lines(path), start=1)).steps()


@pytest.mark.parametrize(
    ("name", "kind"), [("a.svg", "svg"), ("a.PNG", "png"), ("a.gv", "dot"), ("a.json", "json")]
)
def test_the_suffix_picks_the_format(tmp_path, name, kind):
    assert output_format(tmp_path / name) == kind


@pytest.mark.parametrize("name", ["picture.jpg", "picture"])
def test_an_unknown_suffix_names_the_formats_there_are(tmp_path, name):
    with pytest.raises(TomError, match="unknown picture format") as raised:
        output_format(tmp_path / name)
    assert ".svg" in (raised.value.expected or "") and "out.svg" in (raised.value.hint or "")


def test_json_holds_the_last_state_or_with_steps_every_state(tmp_path):
    snapshots = steps()
    last = json.loads(write_drawing(snapshots, tmp_path / "m.json").read_text(encoding="utf-8"))
    every = json.loads(
        write_drawing(snapshots, tmp_path / "all.json", steps=True).read_text(encoding="utf-8")
    )
    assert len(last["states"]) == 1 and len(every["states"]) == len(snapshots) > 1
    assert last["states"][0] == every["states"][-1]


def test_dot_text_needs_no_graphviz_program(tmp_path):
    path = write_drawing(steps(), tmp_path / "m.dot")
    assert path.read_text(encoding="utf-8").startswith("digraph")


def test_without_dot_the_dot_text_is_written_and_how_to_install_it_said(tmp_path, monkeypatch):
    def missing(*args, **kwargs):
        raise graphviz.ExecutableNotFound(["dot"])

    monkeypatch.setattr(graphviz.Digraph, "pipe", missing)
    with pytest.raises(DotMissing, match="install") as raised:
        write_picture(state_graph(steps()[-1]), tmp_path / "m.svg")
    assert raised.value.written == tmp_path / "m.dot" and raised.value.written.is_file()
    assert not (tmp_path / "m.svg").exists()


def test_a_folder_that_does_not_exist_is_a_clear_error(tmp_path):
    with pytest.raises(TomError, match="cannot write") as raised:
        write_drawing(steps(), tmp_path / "absent" / "m.dot")
    assert "writable" in (raised.value.hint or "")
