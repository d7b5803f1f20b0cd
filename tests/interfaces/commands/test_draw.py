"""`tom draw` end to end: every scenario draws, options, and errors without a traceback."""

from __future__ import annotations

import json
import re
import struct
import xml.etree.ElementTree as ET

import pytest
from typer.testing import CliRunner

from tests.support.programs import requires
from tests.support.storytelling import SCENARIOS, TWO_STORIES

SVG_TEXT = "{http://www.w3.org/2000/svg}text"
runner = CliRunner()


@pytest.fixture
def draw(tom_app):
    """`tom draw ARGS...` through typer's runner."""
    return lambda *args: runner.invoke(tom_app, ["draw", *args])


def test_observability_is_shown_compactly_or_hidden(draw, tmp_path):
    story = str(SCENARIOS / "sally_anne.tom")
    assert draw(story, "--at", "5", "-o", str(tmp_path / "s1.dot")).exit_code == 0
    assert "In(red cube, box 1)\nA ⇄ B" in (tmp_path / "s1.dot").read_text()
    result = draw(story, "--at", "5", "--no-observability", "-o", str(tmp_path / "h.dot"))
    assert result.exit_code == 0
    assert "⇄" not in (tmp_path / "h.dot").read_text()
    assert "s1: 1 world (1 before contraction)" in result.output


@pytest.mark.parametrize("story", sorted(SCENARIOS.glob("*.tom")), ids=lambda p: p.name)
@pytest.mark.parametrize("steps", [False, True], ids=["end", "steps"])
@requires("dot", "graphviz")
def test_every_scenario_draws(draw, story, steps, tmp_path):
    out = tmp_path / "picture.svg"
    result = draw(str(story), "-o", str(out), *(["--steps"] if steps else []))
    assert result.exit_code == 0, result.output
    assert result.output.startswith(f"wrote {out}")
    texts = [t.text or "" for t in ET.parse(out).getroot().iter(SVG_TEXT)]
    assert any(text.startswith("w0") for text in texts)


def test_without_dot_it_says_how_to_install_and_writes_dot(draw, tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    result = draw(str(SCENARIOS / "sally_anne.tom"), "-o", str(tmp_path / "s4.svg"))
    assert result.exit_code == 1
    assert "apt-get install graphviz" in result.output
    assert not (tmp_path / "s4.svg").exists()
    assert "doublecircle" in (tmp_path / "s4.dot").read_text()


@pytest.mark.parametrize(
    ("args", "code", "says"),
    [
        (["--at", "99"], 2, "the story has 40 lines"),
        (["-o", "out.bmp"], 2, "'.bmp': use .svg, .png, .pdf, .dot or .json"),
        (["--dpi", "nan"], 2, "nan is not a number of dots per inch"),
        (["--dpi", "2400"], 2, "2400 is not a number of dots per inch"),
        (["--max-worlds", "0"], 2, "--max-worlds"),
        (["-o", "-", "--format", "png"], 2, "PNG is binary: write it to a file"),
        (["-o", "-", "--format", "gif"], 2, "unknown format 'gif'"),
        (["-o", "out.svg", "--format", "json"], 2, "goes with -o -"),
    ],
)
def test_bad_options_are_usage_errors(draw, args, code, says):
    result = draw(str(SCENARIOS / "sally_anne.tom"), *args)
    assert result.exit_code == code
    assert says in result.output


def test_a_bad_story_is_reported_with_its_line(draw, tmp_path):
    story = tmp_path / "bad.tom"
    story.write_text("A enters.\nB puts the cube into box 1.\n")
    result = draw(str(story), "-o", str(tmp_path / "bad.svg"))
    assert result.exit_code == 1
    assert f"{story}:2:1: error: B is not in the room" in result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "bad.svg").exists()


@requires("dot", "graphviz")
def test_default_output_is_the_story_name_here_and_stdin_works(draw, tom_app, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert draw(str(SCENARIOS / "second_order.tom")).exit_code == 0
    assert ET.parse(tmp_path / "second_order.svg").getroot().tag.endswith("svg")
    story = "A enters.\nA puts the cube into box 1.\n"
    result = runner.invoke(tom_app, ["draw", "-", "-o", "piped.png"], input=story)
    assert result.exit_code == 0, result.output
    assert "s2: 1 world (1 before contraction)" in result.output
    assert (tmp_path / "piped.png").read_bytes().startswith(b"\x89PNG")


def test_an_unwritable_output_is_a_clear_error(draw, tmp_path):
    result = draw(str(SCENARIOS / "sally_anne.tom"), "-o", str(tmp_path / "no" / "such" / "dir.svg"))
    assert result.exit_code == 1
    assert "cannot write" in result.output and "Traceback" not in result.output


@requires("dot", "graphviz")
def test_pdf_and_a_chosen_resolution(draw, tmp_path):
    story = str(SCENARIOS / "sally_anne.tom")
    assert draw(story, "-o", str(tmp_path / "s4.pdf")).exit_code == 0
    assert (tmp_path / "s4.pdf").read_bytes().startswith(b"%PDF-")
    sizes = []
    for dpi in ("72", "216"):
        assert draw(story, "--dpi", dpi, "-o", str(tmp_path / f"s4-{dpi}.png")).exit_code == 0
        sizes.append(struct.unpack(">II", (tmp_path / f"s4-{dpi}.png").read_bytes()[16:24]))
    assert 2.5 < sizes[1][0] / sizes[0][0] < 3.5  # three times the resolution, three times the width
    assert draw(story, "--dpi", "0", "-o", str(tmp_path / "x.png")).exit_code == 2


def test_json_holds_worlds_atoms_relations_and_the_actual_world(draw, tmp_path):
    assert draw(str(SCENARIOS / "sally_anne.tom"), "-o", str(tmp_path / "s4.json")).exit_code == 0
    model = json.loads((tmp_path / "s4.json").read_text())
    assert model["schema"] == "tomcli-model/1"
    (state,) = model["states"]
    assert state["name"] == "s4" and state["actual"] == "w0" and state["agents"] == ["A", "B"]
    assert state["worlds"] == [
        {"id": "w0", "atoms": [{"In": ["red cube", "box 2"]}]},
        {"id": "w1", "atoms": [{"In": ["red cube", "box 1"]}]},
    ]
    assert state["relations"] == {"A": [["w0", "w1"], ["w1", "w1"]], "B": [["w0", "w0"], ["w1", "w1"]]}
    assert state["worlds_before_contraction"] == 2 and "ranks" not in state


def test_json_of_the_steps_names_each_action(draw, tmp_path):
    assert draw(str(SCENARIOS / "sally_anne.tom"), "--steps", "-o", str(tmp_path / "all.json")).exit_code == 0
    states = json.loads((tmp_path / "all.json").read_text())["states"]
    assert [s["name"] for s in states] == ["s0", "s1", "s2", "s3", "s4"]
    assert "action" not in states[0] and states[1]["action"] == "A: +In(red cube, box 1)"
    assert {"Sees": ["A", "B"]} in states[0]["worlds"][0]["atoms"]


def test_plausibility_pictures_show_each_less_plausible_world_with_its_rank(draw, tmp_path):
    story = tmp_path / "told.tom"
    story.write_text(
        "Sally and Anne are in the room.\nSally puts the marble in the basket.\nSally leaves the room.\n"
        "Anne moves the marble to the box.\nSally enters the room.\n"
        "Anne tells Sally that the marble is in the box.\n"
    )
    assert draw(str(story), "-o", str(tmp_path / "told.dot")).exit_code == 0
    dot = (tmp_path / "told.dot").read_text()
    assert re.search(r'label="Sally 1" color=gray50 style=dashed', dot), dot
    assert draw(str(story), "-o", str(tmp_path / "told.json")).exit_code == 0
    (state,) = json.loads((tmp_path / "told.json").read_text())["states"]
    worlds = {world["id"]: world["atoms"] for world in state["worlds"]}
    ranked = state["ranks"]["Sally"]
    assert ranked and all(rank >= 1 for _, _, rank in ranked)
    # Sally believes the marble is in the box, and ranks the basket below it.
    assert any({"In": ["marble", "basket"]} in worlds[to] for _, to, _ in ranked)


@pytest.mark.parametrize("output", [None, "story.svg", "./story.svg"])
def test_an_output_that_is_the_input_is_refused(draw, tmp_path, monkeypatch, output):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "story.svg").write_text("A enters.\n")
    result = draw("story.svg", *(["-o", output] if output else []))
    assert result.exit_code == 2
    assert "is also an input" in result.output
    assert (tmp_path / "story.svg").read_text() == "A enters.\n"


def test_a_story_past_the_bound_on_worlds_is_refused_at_its_file_with_a_hint(draw, tmp_path):
    """Past `--max-worlds` the general engine answers by regression and builds no model to draw."""
    from benchmarks.telling import bystanders

    story = tmp_path / "bystanders.tom"
    story.write_text("\n".join(bystanders(10, 20)) + "\n")
    result = draw(str(story), "-o", str(tmp_path / "b.dot"))
    assert result.exit_code == 1 and "Traceback" not in result.output
    assert f"{story}: error: the model is too large to draw" in result.output
    assert "--at" in result.output


def test_without_dot_the_fallback_never_overwrites_the_input(draw, tmp_path, monkeypatch):
    story = tmp_path / "story.dot"  # a story file named .dot, drawn to story.svg
    story.write_text((SCENARIOS / "sally_anne.tom").read_text())
    monkeypatch.setenv("PATH", str(tmp_path / "nowhere"))
    result = draw(str(story), "-o", str(tmp_path / "story.svg"))
    assert result.exit_code == 1
    assert story.read_text() == (SCENARIOS / "sally_anne.tom").read_text()
    fallback = tmp_path / "story.fallback.dot"
    assert "doublecircle" in fallback.read_text() and f"wrote the DOT text to {fallback}" in result.output


def test_a_model_past_max_worlds_is_refused_with_the_line(draw, tmp_path):
    result = draw(str(SCENARIOS / "sally_anne.tom"), "--max-worlds", "1", "-o", str(tmp_path / "s.svg"))
    assert result.exit_code == 1 and "sally_anne.tom:" in result.output
    assert "Traceback" not in result.output and not (tmp_path / "s.svg").exists()


def test_running_out_of_memory_is_reported_with_a_hint(draw, tmp_path, monkeypatch):
    from tomcli.interfaces.draw.graphs import Replay

    def exhausted(self):
        raise MemoryError

    monkeypatch.setattr(Replay, "steps", exhausted)
    result = draw(str(SCENARIOS / "sally_anne.tom"), "--steps", "-o", str(tmp_path / "s.svg"))
    assert (result.exit_code == 1 and result.exception is None) or isinstance(result.exception, SystemExit)
    assert "not enough memory to draw this story" in result.output
    assert "--at LINE" in result.output and "--max-worlds N" in result.output


def test_a_file_of_several_stories_draws_the_one_at_the_line_asked(draw, tmp_path):
    """`tom draw` refused the `---` between two stories, which `tom run` reads."""
    story = tmp_path / "two.tom"
    story.write_text(TWO_STORIES)
    last = draw(str(story), "-o", str(tmp_path / "last.json"))
    assert last.exit_code == 0, last.output
    assert "drawing story 2, lines 5-7" in last.stderr
    assert (
        "cube" in (tmp_path / "last.json").read_text()
        and "marble" not in (tmp_path / "last.json").read_text()
    )
    first = draw(str(story), "--at", "2", "-o", str(tmp_path / "first.json"))
    assert first.exit_code == 0 and "drawing story 1" in first.stderr
    assert (
        "marble" in (tmp_path / "first.json").read_text()
        and "cube" not in (tmp_path / "first.json").read_text()
    )


def test_without_o_an_existing_picture_is_not_replaced(draw, tmp_path, monkeypatch):
    """`tom draw FILE` wrote over FILE's .svg without a word."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sally_anne.svg").write_text("a picture of my own")
    refused = draw(str(SCENARIOS / "sally_anne.tom"))
    assert refused.exit_code == 2 and "'-o sally_anne.svg' replaces it" in refused.output
    assert (tmp_path / "sally_anne.svg").read_text() == "a picture of my own"
    assert draw(str(SCENARIOS / "sally_anne.tom"), "-o", "sally_anne.dot").exit_code == 0


@pytest.mark.parametrize(("chosen", "starts"), [([], "digraph {"), (["--format", "json"], "{")])
def test_o_dash_writes_text_to_standard_output_and_the_summary_to_stderr(
    draw, tmp_path, monkeypatch, chosen, starts
):
    """`-o -` was refused ("'': use .svg…")."""
    monkeypatch.chdir(tmp_path)
    result = draw(str(SCENARIOS / "sally_anne.tom"), "-o", "-", *chosen)
    assert result.exit_code == 0, result.output
    assert result.stdout.startswith(starts) and "wrote" not in result.stdout
    assert "wrote standard output" in result.stderr and "s4: 2 worlds" in result.stderr
    if chosen:
        assert json.loads(result.stdout)["schema"] == "tomcli-model/1"
    assert not list(tmp_path.iterdir())  # (no file besides)


@requires("dot", "graphviz")
def test_o_dash_writes_svg_to_standard_output(draw):
    result = draw(str(SCENARIOS / "second_order.tom"), "-o", "-", "--format", "svg")
    assert result.exit_code == 0 and ET.fromstring(result.stdout_bytes).tag.endswith("svg")


def test_o_dash_svg_without_dot_says_so_and_writes_nothing(draw, tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.chdir(tmp_path)
    result = draw(str(SCENARIOS / "sally_anne.tom"), "-o", "-", "--format", "svg")
    assert result.exit_code == 1 and result.stdout == "" and not list(tmp_path.iterdir())
    assert "cannot draw SVG" in result.stderr and "--format dot writes the DOT text" in result.stderr
