"""The shared options, the voice's among them: parsed the same by every command."""

from __future__ import annotations

import pytest
import typer
from typer.testing import CliRunner

from tomcli.interfaces.commands.options import Containers, ContainersOption, StoryOption, TrustOption
from tomcli.interfaces.commands.voice import VoiceOptions, speaks
from tomcli.language.ast import TrustPolicy


def echo_app() -> typer.Typer:
    """A command taking every shared option and printing what it got."""
    app = typer.Typer()

    @app.command()
    @speaks
    def echo(
        voice: VoiceOptions,
        containers: ContainersOption = Containers.closed,
        trust: TrustOption = TrustPolicy.everyone,
        story: StoryOption = None,
    ) -> None:
        robot, animated = voice.options["robot"], voice.options["animated"]
        print(repr((voice.say, robot, animated, containers, trust, story)))

    return app


def invoke(*args: str, env: dict[str, str] | None = None):
    return CliRunner().invoke(echo_app(), list(args), env=env)


def test_the_defaults():
    result = invoke(env={"TOM_ROBOT_URL": ""})
    assert result.exit_code == 0
    assert result.output.strip() == repr(
        ("console", None, False, Containers.closed, TrustPolicy.everyone, None)
    )


def test_every_option_parsed():
    result = invoke(
        "--say", "console,pepper", "--robot", "pepper.local", "--animated",
        "--containers", "open", "--trust", "hitom", "--story", "a.tom",
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    assert result.output.strip() == repr(
        ("console,pepper", "pepper.local", True, Containers.open, TrustPolicy.hitom, "a.tom")
    )


def test_the_robot_comes_from_the_environment():
    result = invoke(env={"TOM_ROBOT_URL": "tcp://10.0.0.7:9559"})
    assert "'tcp://10.0.0.7:9559'" in result.output


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["--say", "speaker"], "Invalid value for '--say': unknown sink 'speaker'"),
        (["--containers", "ajar"], "'ajar' is not one of 'open', 'closed'"),
        (["--trust", "some"], "'some' is not one of 'everyone', 'nobody', 'hitom'"),
    ],
)
def test_a_bad_value_is_a_usage_error(args, says):
    result = invoke(*args)
    assert result.exit_code == 2
    assert says in " ".join(result.output.replace("│", " ").split())


@pytest.mark.parametrize("command", ["run", "listen", "track"])
@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e30", "0", "100000"])
def test_a_timeout_that_is_not_finite_and_in_range_is_a_usage_error(command, value):
    from tests.support.cli import tom

    result = tom(command, "--timeout", value, *(["-"] if command == "run" else []), stdin=b"")
    said = " ".join(result.stderr.decode().replace("│", " ").split())  # (typer draws a box)
    assert result.returncode == 2 and "is not a number of seconds from 0.001 to 86400" in said


def test_a_timeout_in_range_is_taken():
    from tests.support.cli import tom

    result = tom("run", "--timeout", "86400", "-", stdin=b"Sally enters.\nWhere is Sally?\n")
    assert result.returncode == 0 and b"Sally is in the room." in result.stdout


ROBOT_STORY = (
    b"Pepper, Sally and Anne are in the room.\nSally puts the cube in box 1.\nPepper looks away.\n"
    b"Anne moves the cube to box 2.\nPepper looks back.\nWhere is the cube?\n"
)


@pytest.mark.parametrize("command", ["run", "check", "listen", "track", "shell"])
def test_as_is_one_option_of_every_command_that_answers(command):
    from tests.support.cli import tom

    result = tom(command, "--help")
    assert result.returncode == 0 and b"--as" in result.stdout and b"AGENT" in result.stdout
    refused = tom(command, "--as", "pepper", *(["-"] if command in ("run", "check") else []), stdin=b"")
    said = " ".join(refused.stderr.decode().replace("│", " ").split())
    assert refused.returncode == 2 and "'pepper' is not an agent's name" in said


def test_run_as_an_agent_answers_in_its_own_words():
    from tests.support.cli import tom

    own = tom("run", "--as", "Pepper", "-", stdin=ROBOT_STORY)
    assert own.returncode == 0
    assert b"I think the cube is in box 1, but I did not see what Anne did." in own.stdout
    told = tom("run", "-", stdin=ROBOT_STORY)
    assert b"The cube is in box 2." in told.stdout  # the narrator's, as ever


def test_listen_as_an_agent_answers_as_it_believes(tmp_path):
    from tests.support.cli import tom

    story = tmp_path / "robot.tom"
    story.write_bytes(ROBOT_STORY)
    heard = tom(
        "listen", "--as", "Pepper", "--story", str(story), "--say", "jsonl", stdin=b"where is the cube\n"
    )
    assert heard.returncode == 0, heard.stderr
    assert b'"knows": false' in heard.stdout


BOUNDS = ["--max-worlds", "77", "--timeout", "9"]


def story_arguments(command: str, tmp_path) -> list[str]:
    """The arguments by which `command` tells a one-question story written in `tmp_path`."""
    import json

    story = tmp_path / "story.tom"
    story.write_text("Ava is in the garage.\nAva puts the lime in the box.\nWhere is the lime? => box\n")
    if command == "eval":
        told = "Ava is in the garage. Ava puts the lime in the box."
        rows = tmp_path / "rows.jsonl"
        rows.write_text(json.dumps({"story": told, "question": "Where is the lime?", "answer": "box"}) + "\n")
        return ["eval", "jsonl", str(rows), "--jobs", "1"]
    if command == "draw":
        return ["draw", str(story), "-o", str(tmp_path / "story.json")]
    return [command, str(story)]


@pytest.mark.parametrize("command", ["run", "check", "eval", "draw"])
def test_every_command_that_tells_stories_passes_its_bounds_to_them(command, tmp_path, monkeypatch):
    """Guards that --max-worlds and --timeout reach every story a command tells (`tom check`,
    `tom eval` and `tom draw` had no such options, so one slow line had no bound there)."""
    from tomcli.interfaces.cli import app
    from tomcli.story.session import Limits, Session

    told: list[Limits] = []
    start = Session.__post_init__

    def recorded(session: Session) -> None:
        told.append(session.limits)
        start(session)

    monkeypatch.setattr(Session, "__post_init__", recorded)
    result = CliRunner().invoke(app, [*story_arguments(command, tmp_path), *BOUNDS])
    assert result.exit_code == 0, result.output
    assert told and set(told) == {Limits(77, 9.0)}


def test_the_bounds_are_one_definition_shared_by_every_command():
    """Guards against options defined twice: each command that tells stories has --max-worlds and
    --timeout, and each says the same of them."""
    import click

    from tomcli.interfaces.cli import app

    group = typer.main.get_command(app)
    context = click.Context(group)
    helps: dict[str, set[str | None]] = {"--max-worlds": set(), "--timeout": set()}
    for name in ["run", "check", "eval", "draw", "shell", "listen", "track"]:
        command = group.get_command(context, name)  # type: ignore[attr-defined]
        options = {option: param for param in command.params for option in param.opts}
        for option, said in helps.items():
            said.add(options[option].help)
    assert all(len(said) == 1 for said in helps.values()), helps
