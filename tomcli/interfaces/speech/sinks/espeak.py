"""The espeak sink: Debian's `espeak-ng` says each answer (an explanation short: `spoken`)."""

from __future__ import annotations

import os

from tomcli.interfaces.speech.protocol import SinkFailure, Spoken, spoken
from tomcli.interfaces.speech.registry import SinkSettingError, VoiceSettings, sink

ESPEAK_ENV = "TOM_ESPEAK"  # the espeak command line, e.g. "espeak-ng -v en-us -s 140"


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


def _check_command(settings: VoiceSettings) -> None:
    espeak_command()


class EspeakSink:
    """Speaks with `espeak-ng`, one subprocess per answer, waiting for it to finish."""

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


@sink("espeak", order=2, check=_check_command)
def espeak_sink(settings: VoiceSettings) -> EspeakSink:
    return EspeakSink()
