"""The Pepper sink: `ALTextToSpeech.say` (or `ALAnimatedSpeech.say`) through the NAOqi library `qi`,
which is imported only when the sink first connects."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from tomcli.interfaces.speech.protocol import SinkFailure, Spoken, spoken
from tomcli.interfaces.speech.registry import SinkOption, SinkSettingError, VoiceSettings, sink

NAOQI_PORT = 9559
ROBOT = SinkOption(
    "robot",
    "--robot",
    "Pepper's NAOqi address for --say pepper, e.g. tcp://pepper.local:9559.",
    metavar="URL",
    envvar="TOM_ROBOT_URL",
)
ANIMATED = SinkOption(
    "animated",
    "--animated",
    "Pepper speaks with gestures (ALAnimatedSpeech) instead of ALTextToSpeech.",
    default=False,
    kind=bool,
)


class PepperSink:
    """Says each reply on the robot (an explanation short: `spoken`).

    Connects on the first answer; after a failure it waits `retry_interval` seconds of `clock`
    before trying again, so an unreachable robot does not slow every answer down.
    """

    name = "pepper"

    def __init__(
        self,
        url: str,
        animated: bool = False,
        retry_interval: float = 5.0,
        timeout: float = 3.0,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.url = robot_url(url)
        self.service_name = "ALAnimatedSpeech" if animated else "ALTextToSpeech"
        self.retry_interval = retry_interval
        self.timeout = timeout
        self.clock = clock
        self._session: Any = None
        self._service: Any = None
        self._next_attempt = 0.0

    def speak(self, reply: Spoken) -> None:
        service = self._connected()
        try:
            service.say(spoken(reply))
        except RuntimeError as error:
            self._drop()
            raise SinkFailure(f"lost the robot at {self.url}: {error}") from None

    def close(self) -> None:
        self._drop()

    def _connected(self) -> Any:  # a qi service proxy
        if self._service is not None and self._session is not None and self._session.isConnected():
            return self._service
        self._drop()
        now = self.clock()
        if now < self._next_attempt:
            raise SinkFailure(f"still no robot at {self.url}")
        self._next_attempt = now + self.retry_interval
        qi = _import_qi()
        session = qi.Session()
        future = session.connect(self.url, _async=True)
        future.wait(int(self.timeout * 1000))
        if not future.isFinished() or future.hasError():
            reason = future.error() if future.isFinished() else f"no answer within {self.timeout:g} s"
            session.close()
            raise SinkFailure(f"cannot reach the robot at {self.url}: {reason}")
        try:
            self._service = session.service(self.service_name)
        except RuntimeError as error:
            session.close()
            raise SinkFailure(f"the robot at {self.url} has no {self.service_name}: {error}") from None
        self._session = session
        return self._service

    def _drop(self) -> None:
        if self._session is not None:
            self._session.close()
        self._session = self._service = None


def _import_qi() -> Any:
    try:
        import qi
    except ImportError:
        raise SinkFailure("the NAOqi library is not installed: pip install 'tomcli[pepper]'") from None
    qi.logging.setLevel(qi.logging.SILENT)  # its own log lines would interleave with answers
    return qi


def robot_url(text: str) -> str:
    """`pepper.local` and `tcp://pepper.local` both mean `tcp://pepper.local:9559`."""
    url = text.strip()
    if "://" not in url:
        url = "tcp://" + url
    scheme, rest = url.split("://", 1)
    host = rest.rstrip("/")
    if ":" not in host.rsplit("]", 1)[-1]:
        host += f":{NAOQI_PORT}"
    return f"{scheme}://{host}"


def _needs_robot(settings: VoiceSettings) -> None:
    if not settings.option(ROBOT.name):
        raise SinkSettingError(
            "--say pepper needs the robot's address: --robot tcp://HOST:9559 (or set TOM_ROBOT_URL)",
            ROBOT.flag,
        )


@sink("pepper", order=3, options=(ROBOT, ANIMATED), check=_needs_robot)
def pepper_sink(settings: VoiceSettings) -> PepperSink:
    return PepperSink(str(settings.option(ROBOT.name) or ""), bool(settings.option(ANIMATED.name)))
