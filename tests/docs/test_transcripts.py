"""Every `$ …` transcript of the README and of the docs site, run as written and compared with the
output it shows, so that a page that lies fails.

Each example runs from the root of one scratch copy of the project that every page shares, so
the files an example writes (`docs/*.svg`, `val.txt`) land there, and a file a page shows with
`$ cat FILE` is made from what it shows.  A plain `tom ARGS` (fed by a `printf` or `< FILE`,
piped into a filter such as `sed -n 3,4p`) runs inside the test process (`tests.support.cli`),
its feed and filter in bash, since what it prints is what is checked, not the start-up of an
interpreter; every other example (a redirection of its own, the benchmark files, a robot) runs
whole in bash with this venv's `tom` first on PATH, as typed.
The shown output is the terminal's: standard output and standard error together.  In it, a line
`...` (or `…`) stands for any lines, a `…` within a line for any text, and in a benchmark's
output a timing for any number.  The examples that evaluate whole benchmark splits read small
samples of them (`tests.support.samples`), their tables checked by shape, any counts; under the
`thorough` Hypothesis profile they read the whole files and every number is checked.
"""

from __future__ import annotations

import contextlib
import os
import re
import shlex
import shutil
import subprocess
import sys
from collections.abc import Iterator, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from importlib.util import find_spec
from pathlib import Path

import pytest

from tests.support.cli import tom
from tests.support.samples import WHOLE_BENCHMARKS, sampled_copy

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
PAGES = (README, *sorted((ROOT / "docs").rglob("*.md")))  # the README and every page of the site
SHARED = ROOT.parent / "shared"  # the benchmark data the pages read as ../shared/data/…
ELISION = ("...", "…")
TIMING = re.compile(r"\s*\d[\d,.]*(?=\s*(?:ms\b|s\b|frames/s|x real time))")  # `51.4 ms`, `150x real time`
SLOW = ("tom eval ", "benchmarks/perception.py")  # seconds each: whole benchmark files
NUMBER = re.compile(r"\s*\d[\d,.]*")  # in a sample's table, any count or percentage
QUICK = "benchmarks/perception.py"  # takes `--quick`: every stream a tenth as long
SHELL = set("();<>|&")  # a token of these alone is the shell's: a redirection, `&&`, `;`
UNSET = ("COLUMNS", "LINES", "FORCE_COLOR", "NO_COLOR", "TOM_ROBOT_URL", "TOM_ESPEAK")  # would change output


@dataclass(frozen=True)
class Example:
    """A `$ command` line of a fenced block, and the lines up to the next command or the fence."""

    page: Path
    line: int
    command: str
    shown: tuple[str, ...]

    @property
    def timed(self) -> bool:
        """A benchmark prints timings, which differ from run to run."""
        return "benchmarks/" in self.command

    @property
    def sampled(self) -> bool:
        """It reads a sample of a benchmark split, or runs a benchmark `--quick`, and shows the
        whole run's numbers."""
        return not WHOLE_BENCHMARKS and ("../shared/data/" in self.command or QUICK in self.command)

    @property
    def slow(self) -> bool:
        return any(word in self.command for word in SLOW)

    @property
    def in_process(self) -> tuple[list[str], list[str], list[str]] | None:
        """`(feed, tom's arguments, filter)` of a `[FEED |] tom ARGS [< FILE] [| FILTER]` example
        (`< FILE` read as the feed `cat FILE`), to run `tom` inside the test process; None for any
        other shape, and for the slow and speaking ones, which run as processes."""
        if self.slow or "--say" in self.command:
            return None
        lexer = shlex.shlex(self.command, posix=True, punctuation_chars=True)
        lexer.whitespace_split = True
        stages: list[list[str]] = [[]]
        for token in lexer:
            stages.append([]) if token == "|" else stages[-1].append(token)
        at = next((n for n, stage in enumerate(stages) if stage[:1] == ["tom"]), None)
        if at is None or at > 1 or len(stages) > at + 2:
            return None
        feed, args, after = stages[:at], stages[at][1:], stages[at + 1 :]
        if not feed and args[-2:-1] == ["<"]:
            feed, args = [["cat", args[-1]]], args[:-2]
        if any(set(token) <= SHELL for stage in (*feed, args, *after) for token in stage):
            return None  # a redirection of its own, `&&`, `;`: the shell's to run
        return (feed[0] if feed else []), args, (after[0] if after else [])

    @property
    def shown_file(self) -> str | None:
        """The file a `$ cat FILE` example shows, for the examples after it to use."""
        match = re.fullmatch(r"cat (\S+)", self.command)
        return match[1] if match else None

    @property
    def where(self) -> str:
        """`docs/guide/why.md:12`: the page and line, as an editor opens them."""
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def transcripts(page: Path) -> list[Example]:
    """The `$ ` lines of fenced blocks, each with the lines it shows."""
    found: list[tuple[int, str, list[str]]] = []
    fenced = showing = False
    for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), start=1):
        if line.startswith("```"):
            fenced, showing = not fenced, False
        elif fenced and line.startswith("$ "):
            found.append((number, line[2:], []))
            showing = True
        elif showing:
            found[-1][2].append(line.rstrip())
    return [Example(page, number, command, tuple(shown)) for number, command, shown in found]


EXAMPLES = [example for page in PAGES for example in transcripts(page)]


def missing(example: Example) -> str | None:
    """What this machine lacks to run the example, if anything."""
    for path in re.findall(r"\.\./shared/\S+", example.command):
        if not (SHARED / path.removeprefix("../shared/")).exists():
            return f"needs {path}: benchmark data, not part of this repository (see its licence notes)"
    if re.search(r"-o \S+\.(svg|png)\b", example.command) and shutil.which("dot") is None:
        return "needs Graphviz's dot: apt-get install graphviz"
    sinks = re.search(r"--say (\S+)", example.command)
    if sinks and "espeak" in sinks[1].split(",") and shutil.which("espeak-ng") is None:
        return "needs espeak-ng: apt-get install espeak-ng"
    if sinks and "pepper" in sinks[1].split(",") and find_spec("qi") is None:
        return "needs NAOqi's qi library: pip install 'tomcli[pepper]'"
    return None


def line_pattern(shown: str, timed: bool, sampled: bool = False) -> re.Pattern[str]:
    """A shown line as a regular expression: `…` is any text; in a benchmark, timings any number;
    in a sample, every number."""

    def literal(text: str) -> str:
        numbers = NUMBER if sampled else TIMING if timed else None
        return r"\s*[\d.,]+".join(map(re.escape, numbers.split(text))) if numbers else re.escape(text)

    return re.compile(".*".join(map(literal, shown.split("…"))))


def matches(shown: Sequence[str], got: Sequence[str], timed: bool, sampled: bool = False) -> bool:
    """Whether `got` is what the README shows, elisions standing for any lines (in order)."""
    parts: list[list[re.Pattern[str]]] = [[]]
    for line in shown:
        if line.strip() in ELISION:
            parts.append([])
        else:
            parts[-1].append(line_pattern(line, timed, sampled))

    def fits(part: list[re.Pattern[str]], start: int) -> bool:
        return all(pattern.fullmatch(got[start + k]) for k, pattern in enumerate(part))

    if len(parts) == 1:
        return len(got) == len(parts[0]) and fits(parts[0], 0)
    head, *middle, tail = parts
    end = len(got) - len(tail)
    if end < len(head) or not fits(head, 0) or not fits(tail, end):
        return False
    position = len(head)
    for part in middle:
        position = next((p for p in range(position, end - len(part) + 1) if fits(part, p)), -1)
        if position < 0:
            return False
        position += len(part)
    return True


@pytest.fixture(scope="module")
def project(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A scratch project: inputs linked from the real one, `docs/` empty, `../shared` beside it."""
    top = tmp_path_factory.mktemp("transcripts")
    project = top / "project"
    project.mkdir()
    for name in ("scenarios", "benchmarks"):
        (project / name).symlink_to(ROOT / name)
    (project / "docs").mkdir()
    if SHARED.is_dir() and WHOLE_BENCHMARKS:
        (top / "shared").symlink_to(SHARED)
    elif SHARED.is_dir():
        sampled_copy(SHARED, top / "shared")
    for example in EXAMPLES:
        if example.shown_file is not None:
            (project / example.shown_file).write_text("\n".join(example.shown) + "\n", encoding="utf-8")
    return project


@pytest.fixture(scope="module")
def outputs(request: pytest.FixtureRequest, project: Path) -> Iterator[dict[Example, Future[list[str]]]]:
    """Every example this session selects that runs as a process, started at once (slow ones
    first) and run side by side while the others run in the test process."""
    calls = [getattr(item, "callspec", None) for item in request.session.items]
    selected = [
        call.params["example"] for call in calls if call and isinstance(call.params.get("example"), Example)
    ]
    processes = [e for e in selected if missing(e) is None and e.in_process is None]
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        yield {e: pool.submit(run, e, project) for e in sorted(processes, key=lambda e: not e.slow)}


def run_in_process(example: Example, cwd: Path) -> list[str]:
    """What `[FEED |] tom ARGS [| FILTER]` prints to a terminal, `tom` run in this process from
    `cwd`: its standard error as written, then its standard output through the filter (the
    filter's output reaches the terminal once `tom` has finished writing to it)."""
    shape = example.in_process
    assert shape is not None
    feed, args, after = shape
    bash = bash_environment()
    stdin = subprocess.run(["bash", "-c", shlex.join(feed)], cwd=cwd, env=bash, capture_output=True).stdout
    env: dict[str, str | None] = dict.fromkeys(UNSET)
    env |= {"XDG_STATE_HOME": str(cwd / ".state")}  # the shell's history, not the user's
    with contextlib.chdir(cwd):
        done = tom(*args, stdin=stdin if feed else None, env=env)
    if not after:
        return terminal_lines(done.output.decode())
    filtered = subprocess.run(
        ["bash", "-c", shlex.join(after)], cwd=cwd, env=bash, input=done.stdout, capture_output=True
    )
    return terminal_lines((done.stderr + filtered.stdout).decode())


def bash_environment() -> dict[str, str]:
    """This process's environment but for the variables that would change what a command prints."""
    return {key: value for key, value in os.environ.items() if key not in UNSET}


def terminal_lines(text: str) -> list[str]:
    return [line.rstrip() for line in text.splitlines()]


def run(example: Example, cwd: Path) -> list[str]:
    """The lines the command prints to a terminal, stdout and stderr in the order written."""
    command = re.sub(r"(?<!\S)\.venv/bin/python\b", shlex.quote(sys.executable), example.command)
    if example.sampled:
        command = command.replace(QUICK, f"{QUICK} --quick")
    env = bash_environment()
    env |= {
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}",
        "XDG_STATE_HOME": str(cwd / ".state"),  # the shell's history, not the user's
        "PYTHONIOENCODING": "utf-8",
    }
    done = subprocess.run(
        ["bash", "-c", command],
        cwd=cwd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        encoding="utf-8",
        timeout=300,
    )
    return terminal_lines(done.stdout)


@pytest.mark.parametrize("page", PAGES, ids=[str(page.relative_to(ROOT)) for page in PAGES])
def test_every_dollar_line_of_a_page_is_an_example(page: Path):
    lines = page.read_text(encoding="utf-8").splitlines()
    dollar_lines = [number for number, line in enumerate(lines, start=1) if line.startswith("$ ")]
    assert [example.line for example in EXAMPLES if example.page == page] == dollar_lines


def test_the_pages_hold_the_examples():
    assert len(EXAMPLES) >= 20
    assert len({example.shown_file for example in EXAMPLES if example.shown_file}) == sum(
        1 for example in EXAMPLES if example.shown_file
    ), "two pages `cat` the same file: in the one scratch project, the later would overwrite the earlier"


@pytest.mark.parametrize(
    ("shown", "got", "same"),
    [
        (["a", "b"], ["a", "b"], True),
        (["a", "b"], ["a", "b", "c"], False),
        (["a", "...", "c"], ["a", "b", "b", "c"], True),
        (["a", "…", "c"], ["a", "c"], True),
        (["a", "...", "c"], ["a", "b"], False),
        (["...", "b", "...", "d"], ["a", "b", "c", "d"], True),
        (["...", "c", "...", "b"], ["a", "b", "c", "d"], False),
        (["a", "..."], ["a", "x", "y"], True),
        (["x", "..."], ["a", "x"], False),
        (["a -> …"], ["a -> anything at all"], True),
        (["a -> …"], ["b -> a"], False),
    ],
)
def test_elisions_stand_for_lines_in_order(shown, got, same):
    assert matches(shown, got, timed=False) is same


def test_timings_are_any_number_only_in_benchmarks():
    shown = ["  10 tellings     7 worlds  story     51.4 ms  (2.14 ms a line)  -> …"]
    got = ["  10 tellings     7 worlds  story    104.0 ms  (0.9 ms a line)  -> Ann believes it."]
    assert matches(shown, got, timed=True)
    assert not matches(shown, got, timed=False)
    assert not matches(shown, [got[0].replace("7 worlds", "9 worlds")], timed=True)


def test_a_sample_s_table_matches_by_shape_any_counts():
    shown = ["question type   passed    total  accuracy", "reality            999      999    100.0%"]
    got = ["question type   passed    total  accuracy", "reality             50       50    100.0%"]
    assert matches(shown, got, timed=False, sampled=True)
    assert not matches(shown, got, timed=False)
    assert not matches(shown, [got[0], got[1].replace("reality", "memory ")], timed=False, sampled=True)


@pytest.mark.parametrize(
    ("command", "shape"),
    [
        ("tom run a.tom", ([], ["run", "a.tom"], [])),
        ("tom run a.tom | sed -n 3,4p", ([], ["run", "a.tom"], ["sed", "-n", "3,4p"])),
        ("printf 'a\\nb' | tom check -", (["printf", "a\\nb"], ["check", "-"], [])),
        ("tom listen < heard.txt", (["cat", "heard.txt"], ["listen"], [])),
        (
            'tom plan d.tom --goal "A -> B | C"  # a comment',
            ([], ["plan", "d.tom", "--goal", "A -> B | C"], []),
        ),
        ("tom run a.tom 2>&1 >/dev/null", None),
        ("tom run a.tom | sort | head -1", None),
        ("tom run a.tom && cat x", None),
        ("cat a.tom", None),
        ("tom eval tomi ../shared/data/tomi/x.txt", None),
        ("tom run --say console a.tom", None),
    ],
)
def test_a_plain_tom_pipeline_runs_in_process_and_any_other_shape_in_bash(command, shape):
    assert Example(README, 1, command, ()).in_process == shape


@pytest.mark.parametrize(
    "example",
    [pytest.param(e, marks=[pytest.mark.slow] if e.slow else [], id=e.where) for e in EXAMPLES],
)
def test_transcript(example: Example, outputs: dict[Example, Future[list[str]]], project: Path):
    reason = missing(example)
    if reason:
        pytest.skip(reason)
    got = run_in_process(example, project) if example.in_process else outputs[example].result()
    if not matches(example.shown, got, example.timed, example.sampled):
        pytest.fail(
            f"{example.where}: `$ {example.command}` printed\n"
            + "\n".join(got)
            + "\n---- but the page shows ----\n"
            + "\n".join(example.shown),
            pytrace=False,
        )
