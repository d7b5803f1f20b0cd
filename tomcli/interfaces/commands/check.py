"""`tom check`: verify the expectations written in stories, and write them as JUnit XML."""

from __future__ import annotations

import sys
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer

from tomcli.errors import TomError, printable
from tomcli.interfaces.commands.options import (
    Containers,
    ContainersOption,
    MaxWorldsOption,
    StrictOption,
    TimeoutOption,
    TrustOption,
)
from tomcli.interfaces.expectations import expected_and_got
from tomcli.interfaces.junit import Case, junit_xml
from tomcli.interfaces.outputs import atomic_output, refuse_inputs_as_outputs, usage_error
from tomcli.interfaces.stories import Refusal, replay, report, story_files
from tomcli.interfaces.terminal import progress, red
from tomcli.language.ast import TrustPolicy
from tomcli.logic.engines import MAX_WORLDS
from tomcli.sources import STDIN, source_name
from tomcli.story.session import Limits, Reply


def check(
    paths: Annotated[list[str], typer.Argument(help="Story files or directories of .tom files.")],
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="List passing questions too.")] = False,
    containers: ContainersOption = Containers.closed,
    trust: TrustOption = TrustPolicy.everyone,
    strict: StrictOption = False,
    junit: Annotated[
        Path | None,
        typer.Option(
            "--junit", metavar="FILE", help="Write the results as JUnit XML, one test per expectation."
        ),
    ] = None,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
) -> None:
    """Verify the expectations (`=> answer`) written in stories."""
    for path in paths:
        if path != STDIN and Path(path).is_dir() and not any(Path(path).rglob("*.tom")):
            usage_error(f"'{path}' has no .tom files under it; nothing to check")
    files = list(story_files(paths))
    refuse_inputs_as_outputs({"--junit": junit}, files)
    cases: list[Case] = []
    with ExitStack() as outputs:
        junit_file = outputs.enter_context(atomic_output(junit, "--junit")) if junit else None
        with progress("checking", len(files)) as advance:
            for path in files:
                settings = Settings(containers is Containers.open, trust, strict, Limits(max_worlds, timeout))
                cases.extend(_check_file(path, verbose, settings))
                advance()
        failed = sum(case.failure is not None or case.error is not None for case in cases)
        print(f"{len(cases) - failed} passed, {red(f'{failed} failed') if failed else '0 failed'}")
        if junit_file is not None:
            junit_file.write(junit_xml(cases))
    raise typer.Exit(1 if failed else 0)


@dataclass(frozen=True)
class Settings:
    """How every file is told: the story-wide settings and what one line may cost."""

    open_containers: bool
    trust: TrustPolicy
    strict: bool
    limits: Limits


def _check_file(path: str, verbose: bool, settings: Settings) -> list[Case]:
    """A file's expectations checked, failures printed as they come; a file without any is warned of."""
    source = source_name(path)
    cases: list[Case] = []
    try:
        told_lines = replay(
            path, settings.open_containers, settings.trust, strict=settings.strict, limits=settings.limits
        )
        for told in told_lines:
            if isinstance(told, Refusal):
                report(told)
                cases.append(Case(source, told.error.line, f"line {told.error.line}", error=told.render()))
            elif told.passed is not None:
                cases.append(_checked(told, verbose))
    except TomError as error:
        report(error)
        return [Case(source, error.line, "read", error=error.render())]
    if not cases:
        print(f"warning: {printable(source)} has no expectations ('Question? => answer')", file=sys.stderr)
    return cases


def _checked(reply: Reply, verbose: bool) -> Case:
    where = printable(f"{reply.source}:{reply.line}")
    case = Case(reply.source, reply.line, f"line {reply.line}: {reply.question}")
    if reply.passed:
        if verbose:
            print(f"ok   {where}: {printable(reply.question)}")
        return case
    expected, got = expected_and_got(reply)
    print(f"{red('FAIL')} {where}: {printable(reply.question)}")
    print(f"  expected: {printable(expected)}")
    print(f"  got:      {printable(got)}")
    return Case(case.file, case.line, case.name, failure=f"expected: {expected}\ngot:      {got}")
