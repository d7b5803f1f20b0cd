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
    AsOption,
    Containers,
    ContainersOption,
    JsonOption,
    MaxWorldsOption,
    StrictOption,
    TimeoutOption,
    TrustOption,
)
from tomcli.interfaces.expectations import expected_and_got
from tomcli.interfaces.junit import Case, junit_xml
from tomcli.interfaces.outputs import atomic_output, refuse_inputs_as_outputs, usage_error
from tomcli.interfaces.stories import REFUSED, Refusal, Unanswered, replay, report, story_files
from tomcli.interfaces.terminal import progress, red
from tomcli.json_lines import json_line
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
    json_out: JsonOption = False,
    as_agent: AsOption = None,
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
                settings = Settings(
                    containers is Containers.open, trust, strict, Limits(max_worlds, timeout), as_agent
                )
                cases.extend(_check_file(path, verbose, settings, json_out))
                advance()
        failed = sum(case.failure is not None or case.error is not None for case in cases)
        counts = f"{len(cases) - failed} passed, {red(f'{failed} failed') if failed else '0 failed'}"
        print(counts, file=sys.stderr if json_out else sys.stdout)  # (stdout holds only JSON records)
        if junit_file is not None:
            junit_file.write(junit_xml(cases))
    raise typer.Exit(1 if failed else 0)


@dataclass(frozen=True)
class Settings:
    """How every file is told: the story-wide settings, what one line may cost, whose answers."""

    open_containers: bool
    trust: TrustPolicy
    strict: bool
    limits: Limits
    as_agent: str | None


def _check_file(path: str, verbose: bool, settings: Settings, json_out: bool) -> list[Case]:
    """A file's expectations checked, failures printed as they come (with `json_out`, every
    expectation and refused line as a JSON record); a file without any is warned of."""
    source = source_name(path)
    cases: list[Case] = []
    try:
        told_lines = replay(
            path,
            settings.open_containers,
            settings.trust,
            strict=settings.strict,
            limits=settings.limits,
            as_agent=settings.as_agent,
        )
        for told in told_lines:
            if isinstance(told, Refusal):
                report(told)
                _print_records(json_out, [record.to_json() for record in told.records()])
                cases.append(Case(source, told.error.line, f"line {told.error.line}", error=told.render()))
            elif told.passed is not None:
                _print_records(json_out, [told.to_json()])
                cases.append(_checked(told, verbose and not json_out, quiet=json_out))
    except TomError as error:
        report(error)
        _print_records(json_out, [Unanswered(source, error.line or 1, "", error.message, REFUSED).to_json()])
        return [Case(source, error.line, "read", error=error.render())]
    if not cases:
        print(f"warning: {printable(source)} has no expectations ('Question? => answer')", file=sys.stderr)
    return cases


def _print_records(json_out: bool, records: list[dict]) -> None:
    for record in records if json_out else []:
        print(json_line(record), flush=True)


def _checked(reply: Reply, verbose: bool, quiet: bool = False) -> Case:
    """The expectation's case, printed if it failed (or with `verbose`), unless `quiet`."""
    where = printable(f"{reply.source}:{reply.line}")
    case = Case(reply.source, reply.line, f"line {reply.line}: {reply.question}")
    if reply.passed:
        if verbose:
            print(f"ok   {where}: {printable(reply.question)}")
        return case
    expected, got = expected_and_got(reply)
    if not quiet:
        print(f"{red('FAIL')} {where}: {printable(reply.question)}")
        print(f"  expected: {printable(expected)}")
        print(f"  got:      {printable(got)}")
    return Case(case.file, case.line, case.name, failure=f"expected: {expected}\ngot:      {got}")
