"""A stand-in for espeak-ng that writes down what it is asked to say, for tests of the speech sinks.

`EspeakSink` runs `COMMAND -- TEXT`; this command appends TEXT as one line to a file, so a test
reads back exactly what a voice would have said (the real espeak-ng tests only check its sound).
"""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

RECORDER = "import sys; open(sys.argv[1], 'a', encoding='utf-8').write(sys.argv[-1] + '\\n')"


def recording_espeak(folder: Path) -> tuple[str, Path]:
    """An espeak command line (for `EspeakSink` or `TOM_ESPEAK`), and the file it writes to."""
    said = folder / "said.txt"
    return shlex.join([sys.executable, "-c", RECORDER, str(said)]), said


def said_lines(said: Path) -> list[str]:
    return said.read_text(encoding="utf-8").splitlines() if said.exists() else []
