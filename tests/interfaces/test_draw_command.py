"""`tom draw` end to end: every scenario draws, options, and errors without a traceback."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
from typer.testing import CliRunner

from tests.support.storytelling import SCENARIOS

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
        (["-o", "out.pdf"], 2, "name it out.svg, out.png or out.dot"),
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
