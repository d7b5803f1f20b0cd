"""The Pepper sink over the real NAOqi transport: a qi session stands in for the robot.

The test process listens with `listenStandalone("tcp://127.0.0.1:0")` and registers a
fake `ALTextToSpeech` that records what it is asked to say; `tom run --say pepper`
runs as a separate process against that address.  No robot, and no mock of qi.
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import threading

import pytest

from tests.support.storytelling import SCENARIOS
from tomcli.interfaces.speech.protocol import SinkFailure, spoken
from tomcli.interfaces.speech.sinks.pepper import PepperSink
from tomcli.interfaces.speech.voice import UNHEARD_EXIT, Voice
from tomcli.story.session import Session

qi = pytest.importorskip("qi", reason="the NAOqi library: pip install 'tomcli[pepper]'")
qi.logging.setLevel(qi.logging.SILENT)


class RecordingSpeech:
    """What Pepper's speech service would say, kept in a list."""

    def __init__(self) -> None:
        self.said: list[str] = []
        self.lock = threading.Lock()

    @qi.bind(qi.Void, [qi.String])
    def say(self, text: str) -> None:
        with self.lock:
            self.said.append(text)


class FakeRobot:
    """A standalone qi session serving speech services, as NAOqi does on the robot."""

    def __init__(self, url: str = "tcp://127.0.0.1:0") -> None:
        self.session = qi.Session()
        self.session.listenStandalone(url)
        self.url = self.session.endpoints()[0]
        self.speech = RecordingSpeech()
        self.animated = RecordingSpeech()
        self.session.registerService("ALTextToSpeech", self.speech)
        self.session.registerService("ALAnimatedSpeech", self.animated)

    def close(self) -> None:
        self.session.close()


@pytest.fixture
def robot():
    fake = FakeRobot()
    yield fake
    fake.close()


def tom(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "tomcli", *args], capture_output=True, text=True, timeout=60, env=env
    )


def expected_sayings(path) -> list[str]:
    session = Session(str(path))
    return [reply.say for line in path.read_text().splitlines() for reply in session.feed(line)]


def test_tom_run_speaks_every_answer_through_alt_text_to_speech(robot):
    story = SCENARIOS / "sally_anne.tom"
    result = tom("run", "--say", "console,pepper", "--robot", robot.url, str(story))
    assert result.returncode == 0, result.stderr
    assert robot.speech.said == expected_sayings(story)
    assert "A believes the red cube is in box 1." in robot.speech.said
    assert robot.animated.said == []
    assert "warning" not in result.stderr


def test_animated_speech_and_the_robot_url_from_the_environment(robot, tmp_path):
    story = tmp_path / "short.tom"
    story.write_text("A enters.\nA puts the cube in box 1.\nWhere is the cube?\n")
    env = {**os.environ, "TOM_ROBOT_URL": robot.url}
    result = tom("run", "--say", "pepper", "--animated", str(story), env=env)
    assert result.returncode == 0, result.stderr
    assert robot.animated.said == ["The cube is in box 1."]
    assert robot.speech.said == []


def test_announcements_are_spoken_only_for_a_false_belief(robot, tmp_path):
    story = tmp_path / "helpful.tom"
    story.write_text(
        "Sally and Anne are in the room.\nSally puts the red cube in box 1.\n"
        "Anne: I have come to pick up the red cube.\nAnne reaches for box 1.\n"
        "Sally leaves the room.\nAnne moves the red cube to box 2.\nSally enters the room.\n"
        "Sally: I have come to pick up the red cube.\nSally reaches for box 1.\n"
    )
    result = tom("run", "--say", "pepper", "--robot", robot.url, str(story))
    assert result.returncode == 0, result.stderr
    assert robot.speech.said == [
        "The red cube is in box 2.",
        "If you are looking for the red cube, it is now in box 2.",
    ]


def test_pepper_says_each_explanation_short(robot):
    story = SCENARIOS / "sally_anne_why.tom"
    result = tom("run", "--say", "console,pepper", "--robot", robot.url, str(story))
    assert result.returncode == 0, result.stderr
    session = Session(str(story))
    replies = [reply for line in story.read_text().splitlines() for reply in session.feed(line)]
    assert robot.speech.said == [spoken(reply) for reply in replies]
    assert "A did not see B move the red cube to box 2: A had left the room." in robot.speech.said
    assert robot.speech.said[-1] == "You did not see B move the red cube to box 2: you had left the room."
    assert all("(line" not in said for said in robot.speech.said)
    assert "(line 7)" in result.stdout  # the console keeps the long form


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def test_an_unreachable_robot_warns_once_and_the_console_goes_on():
    url = f"tcp://127.0.0.1:{_free_port()}"
    result = tom("run", "--say", "console,pepper", "--robot", url, str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == 0
    assert result.stderr.count("warning: pepper:") == 1
    assert url in result.stderr and "answers still go to console" in result.stderr
    assert result.stdout.count("\n  ") == len(expected_sayings(SCENARIOS / "sally_anne.tom"))


def test_when_the_only_sink_fails_the_answers_go_to_the_console_and_the_exit_code_says_so():
    url = f"tcp://127.0.0.1:{_free_port()}"
    result = tom("run", "--say", "pepper", "--robot", url, str(SCENARIOS / "sally_anne.tom"))
    assert result.returncode == UNHEARD_EXIT == 3
    assert "answers go to the console (will retry)" in result.stderr
    assert result.stdout.count("\n  ") == len(expected_sayings(SCENARIOS / "sally_anne.tom"))


def test_the_sink_reconnects_when_the_robot_comes_back(robot):
    warnings: list[str] = []
    sink = PepperSink(robot.url, retry_interval=0.0, clock=lambda: 0.0)
    voice = Voice([sink], warnings.append)
    session = Session("<test>")
    session.feed("A enters. A puts the cube in box 1.")
    (where,) = session.feed("Where is the cube?")
    voice.speak([where])
    url = robot.url
    robot.close()
    voice.speak([where])  # dropped mid-story
    voice.speak([where])  # still gone: no second warning
    assert len(warnings) == 1 and "pepper" in warnings[0]
    back = FakeRobot(url)
    try:
        voice.speak([where])
        assert back.speech.said == ["The cube is in box 1."]
        assert warnings[-1] == "pepper: working again"
    finally:
        voice.close()
        back.close()
    assert robot.speech.said == ["The cube is in box 1."]


def test_after_a_failure_the_sink_waits_its_retry_interval_before_trying_again(robot):
    """The clock is the test's: no waiting, and no reading of the real time."""
    now = [100.0]
    sink = PepperSink(
        f"tcp://127.0.0.1:{_free_port()}", retry_interval=5.0, timeout=1.0, clock=lambda: now[0]
    )
    session = Session("<test>")
    (where,) = session.feed("A enters. A puts the cube in box 1. Where is the cube?")
    with pytest.raises(SinkFailure, match="cannot reach the robot"):
        sink.speak(where)
    now[0] = 104.9
    with pytest.raises(SinkFailure, match="still no robot"):
        sink.speak(where)
    sink.url = robot.url  # the robot is there at last
    now[0] = 105.0
    sink.speak(where)
    sink.close()
    assert robot.speech.said == ["The cube is in box 1."]
