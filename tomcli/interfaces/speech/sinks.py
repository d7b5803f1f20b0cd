"""Where answers go: the console, JSON Lines, espeak-ng, or a Pepper robot over NAOqi.

`tom run`, `tom shell` and `tom listen` take `--say console,jsonl,espeak,pepper`.  A sink
that fails (robot unreachable, espeak missing, connection dropped) is reported once; the
other sinks go on, and the failed one is tried again on later answers, so it comes back
by itself when it can.  An answer no sink could take is printed on the console instead,
and the command ends with `UNHEARD_EXIT`.  Heavy or optional imports (`qi`) happen only
when a sink opens.  The voices (espeak, Pepper) say an explanation short (`spoken`); the
text sinks print it whole.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from tomcli.story.announcements import SILENT

if TYPE_CHECKING:
    from tomcli.story.explain import Explanation

SINK_NAMES = ("console", "jsonl", "espeak", "pepper")
NAOQI_PORT = 9559
ESPEAK_ENV = "TOM_ESPEAK"  # the espeak command line, e.g. "espeak-ng -v en-us -s 140"
UNHEARD_EXIT = 3  # the exit code of a command some of whose answers no sink could take
LOGS = frozenset({"jsonl"})  # the sinks that record an announcement not made (`SILENT`) and why


class SinkFailure(Exception):
    """A sink could not say something: the message says why and what to do about it."""


class SinkSettingError(ValueError):
    """`--say` names no sink, or a sink lacks a setting it needs: a usage error of `option`."""

    def __init__(self, message: str, option: str) -> None:
        super().__init__(message)
        self.option = option


class Spoken(Protocol):
    """Anything the robot says: an answer or an announcement (a `Reply`), or an apology."""

    @property
    def question(self) -> str: ...  # what it responds to: a question, a sentence, an utterance

    @property
    def kind(self) -> str: ...

    @property
    def say(self) -> str: ...

    @property
    def because(self) -> Explanation | None: ...  # the explanation `say` ends with (`Why?`, `--explain`)

    def to_json(self) -> dict: ...


def spoken(reply: Spoken) -> str:
    """What a voice says: the reply with its explanation in the short form (the last decisive event
    and why it was missed, no line numbers), where text gives every event with its lines.  A reply's
    text ends with its explanation: a `Why?` answer is its explanation (after "No. …" for a false
    premise), and `--explain` puts it after the answer."""
    because = reply.because
    if because is None or not reply.say.endswith(because.say):
        return reply.say
    return reply.say.removesuffix(because.say) + because.spoken


class Sink(Protocol):
    """Says each reply somewhere; raises `SinkFailure` when it cannot."""

    name: str

    def speak(self, reply: Spoken) -> None: ...

    def close(self) -> None: ...


class ConsoleSink:
    """The question and the robot's answer, as plain text on standard output."""

    name = "console"

    def speak(self, reply: Spoken) -> None:
        print(f"{reply.question}\n  {reply.say}", flush=True)

    def close(self) -> None:
        """Nothing to release."""


class JsonlSink:
    """One JSON object per answer on standard output (the schema of `tom run --json`)."""

    name = "jsonl"

    def speak(self, reply: Spoken) -> None:
        print(json.dumps(reply.to_json(), ensure_ascii=False), flush=True)

    def close(self) -> None:
        """Nothing to release."""


class EspeakSink:
    """Speaks with Debian's `espeak-ng`, one subprocess per answer, waiting for it to finish (an
    explanation short: `spoken`)."""

    name = "espeak"

    def __init__(self, command: str | None = None) -> None:
        self.command = espeak_command(command)

    def speak(self, reply: Spoken) -> None:
        import shutil
        import subprocess  # here, not at the top: `tom run` starts faster without it

        program = self.command[0]
        if shutil.which(program) is None:
            raise SinkFailure(f"'{program}' is not installed (Debian/Ubuntu: apt-get install espeak-ng)")
        try:
            done = subprocess.run(
                [*self.command, "--", spoken(reply)], capture_output=True, text=True, timeout=120, check=False
            )
        except (OSError, subprocess.TimeoutExpired) as error:
            raise SinkFailure(f"'{program}' failed: {error}") from None
        # espeak-ng exits 0 even when it has no sound device; it says so on stderr.
        problems = [line for line in done.stderr.splitlines() if line.lower().startswith("error")]
        if done.returncode != 0 or problems:
            detail = (problems or done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]
            raise SinkFailure(f"'{program}' could not speak: {detail} (is there a sound device?)")

    def close(self) -> None:
        """Nothing to release: each answer is its own process."""


class PepperSink:
    """Pepper's `ALTextToSpeech.say` (or `ALAnimatedSpeech.say`) through the NAOqi library `qi`
    (an explanation short: `spoken`).

    Connects on the first answer; after a failure it waits `retry_interval` seconds before
    trying again, so an unreachable robot does not slow every answer down.
    """

    name = "pepper"

    def __init__(
        self, url: str, animated: bool = False, retry_interval: float = 5.0, timeout: float = 3.0
    ) -> None:
        self.url = robot_url(url)
        self.service_name = "ALAnimatedSpeech" if animated else "ALTextToSpeech"
        self.retry_interval = retry_interval
        self.timeout = timeout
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
        now = time.monotonic()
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


def espeak_command(command: str | None = None) -> list[str]:
    """The espeak command line (`command`, else `TOM_ESPEAK`, else `espeak-ng`), split as a shell
    would; raises `SinkSettingError` for one that is not a command line."""
    import shlex

    text = command or os.environ.get(ESPEAK_ENV) or "espeak-ng"
    try:
        words = shlex.split(text)
    except ValueError as error:  # an unclosed quotation mark
        raise SinkSettingError(f"{ESPEAK_ENV}={text!r} is not a command line: {error}", ESPEAK_ENV) from None
    if not words:
        raise SinkSettingError(f"{ESPEAK_ENV}={text!r} names no program, e.g. 'espeak-ng -s 140'", ESPEAK_ENV)
    return words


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


class Voice:
    """Every reply to every sink; a failing sink is reported once per outage, the others go on.

    A reply that no sink could take is not lost: it goes to the console, and `unheard`
    counts it, so that the command can end with `UNHEARD_EXIT` (see `exit_code`).
    """

    def __init__(self, sinks: Iterable[Sink], warn: Callable[[str], None] | None = None) -> None:
        self.sinks = list(sinks)
        self.warn = warn or _warn_on_stderr
        self.down: set[str] = set()
        self.unheard = 0

    def speak(self, replies: Iterable[Spoken]) -> None:
        for reply in replies:
            if reply.kind == SILENT:
                for sink in (s for s in self.sinks if s.name in LOGS):
                    self._speak_one(sink, reply)
                continue
            taken = [self._speak_one(sink, reply) for sink in self.sinks]
            if taken and not any(taken):
                self.unheard += 1
                ConsoleSink().speak(reply)

    def exit_code(self, failed: bool = False) -> int:
        """1 for a command that `failed`, else `UNHEARD_EXIT` if an answer reached no sink, else 0."""
        return 1 if failed else UNHEARD_EXIT if self.unheard else 0

    def _speak_one(self, sink: Sink, reply: Spoken) -> bool:
        try:
            sink.speak(reply)
        except SinkFailure as failure:
            if sink.name not in self.down:
                self.down.add(sink.name)
                others = [s.name for s in self.sinks if s.name not in self.down]
                going_on = (
                    f"answers still go to {', '.join(others)}" if others else "answers go to the console"
                )
                self.warn(f"{sink.name}: {failure}; {going_on} (will retry)")
            return False
        if sink.name in self.down:
            self.down.discard(sink.name)
            self.warn(f"{sink.name}: working again")
        return True

    def close(self) -> None:
        for sink in self.sinks:
            sink.close()

    def __enter__(self) -> Voice:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _warn_on_stderr(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr, flush=True)


def sink_names(text: str) -> list[str]:
    """`console,espeak` -> the names, checked; a refusal names the ones that exist."""
    names = [part.strip().lower() for part in text.split(",") if part.strip()]
    unknown = [n for n in names if n not in SINK_NAMES]
    if unknown or not names:
        raise SinkSettingError(
            f"unknown sink '{(unknown or [text])[0]}'; choose from {', '.join(SINK_NAMES)}", "--say"
        )
    return list(dict.fromkeys(names))


def json_instead_of_console(say: str) -> str:
    """`--json`: the JSON record takes the place of the plain text, and is always there."""
    names = ["jsonl" if name == "console" else name for name in sink_names(say)]
    return ",".join(dict.fromkeys([*names, "jsonl"]))


@dataclass(frozen=True)
class VoiceSettings:
    """Where answers go, checked (`voice_settings`): the sinks' names, the robot's address, its gestures."""

    sinks: tuple[str, ...]
    robot: str | None = None
    animated: bool = False


def voice_settings(say: str, robot: str | None = None, animated: bool = False) -> VoiceSettings:
    """`--say`, `--robot` and `--animated` checked together; raises `SinkSettingError`."""
    names = sink_names(say)
    if "pepper" in names and not robot:
        raise SinkSettingError(
            "--say pepper needs the robot's address: --robot tcp://HOST:9559 (or set TOM_ROBOT_URL)",
            "--robot",
        )
    if "espeak" in names:
        espeak_command()
    return VoiceSettings(tuple(names), robot, animated)


def open_voice(
    settings: VoiceSettings, console: Sink | None = None, warn: Callable[[str], None] | None = None
) -> Voice:
    """The sinks the settings name; `console` may be replaced (the shell draws its answers with rich)."""
    made: dict[str, Callable[[], Sink]] = {
        "console": lambda: console or ConsoleSink(),
        "jsonl": JsonlSink,
        "espeak": EspeakSink,
        "pepper": lambda: PepperSink(settings.robot or "", settings.animated),
    }
    return Voice((made[name]() for name in settings.sinks), warn)
