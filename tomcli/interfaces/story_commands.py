"""`tom run` and `tom check`: tell story files, and answer their questions or verify their
expectations.  The commands scripts call most, so this module imports no other command."""

from __future__ import annotations

import sys
from contextlib import ExitStack
from pathlib import Path
from typing import Annotated

import typer
from click.core import ParameterSource

from tomcli.errors import TomError
from tomcli.interfaces.junit import Case, junit_xml
from tomcli.interfaces.options import (
    AnimatedOption,
    Containers,
    ContainersOption,
    MaxWorldsOption,
    RobotOption,
    SayOption,
    StrictOption,
    TimeoutOption,
    TrustOption,
    checked_voice,
)
from tomcli.interfaces.outputs import atomic_output, refuse_inputs_as_outputs, usage_error
from tomcli.interfaces.sinks import json_instead_of_console, open_voice, sink_names
from tomcli.interfaces.stories import Refusal, replay, report, story_files
from tomcli.interfaces.terminal import progress, red
from tomcli.language.ast import Said, TrustPolicy
from tomcli.logic.engines import MAX_WORLDS
from tomcli.sources import STDIN, source_name
from tomcli.story.render import show
from tomcli.story.session import Limits, Reply


def run(
    context: typer.Context,
    files: Annotated[list[str], typer.Argument(help="Story files (.tom); '-' reads standard input.")],
    json_out: Annotated[bool, typer.Option("--json", help="One JSON object per question, per line.")] = False,
    say: SayOption = "console",
    robot: RobotOption = None,
    animated: AnimatedOption = False,
    containers: ContainersOption = Containers.closed,
    trust: TrustOption = TrustPolicy.everyone,
    strict: StrictOption = False,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
    explain: Annotated[
        bool,
        typer.Option(
            "--explain",
            help="Follow each answer with why: the events each agent saw and missed (JSON: 'because').",
        ),
    ] = False,
) -> None:
    """Tell each story and answer its questions."""
    given = context.get_parameter_source("say") is not ParameterSource.DEFAULT
    if json_out and given and "console" in sink_names(say):
        print("warning: --json prints JSON records in place of the console's answers", file=sys.stderr)
    failed = False
    with open_voice(
        checked_voice(json_instead_of_console(say) if json_out else say, robot, animated)
    ) as voice:
        for path in files:
            try:
                told_lines = replay(
                    path,
                    containers is Containers.open,
                    trust,
                    log_silence=True,
                    strict=strict,
                    limits=Limits(max_worlds, timeout),
                    explain=explain,
                )
                for told in told_lines:
                    if isinstance(told, Refusal):
                        report(told)
                        failed = True
                    else:
                        voice.speak([told])
            except TomError as error:
                report(error)
                failed = True
    raise typer.Exit(voice.exit_code(failed))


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
                cases.extend(_check_file(path, verbose, containers is Containers.open, trust, strict))
                advance()
        failed = sum(case.failure is not None or case.error is not None for case in cases)
        print(f"{len(cases) - failed} passed, {red(f'{failed} failed') if failed else '0 failed'}")
        if junit_file is not None:
            junit_file.write(junit_xml(cases))
    raise typer.Exit(1 if failed else 0)


def _check_file(
    path: str, verbose: bool, open_containers: bool, trust: TrustPolicy, strict: bool
) -> list[Case]:
    """A file's expectations checked, failures printed as they come; a file without any is warned of."""
    source = source_name(path)
    cases: list[Case] = []
    try:
        for told in replay(path, open_containers, trust, strict=strict):
            if isinstance(told, Refusal):
                report(told)
                cases.append(Case(source, told.error.line, f"line {told.error.line}", error=told.render()))
            elif told.passed is not None:
                cases.append(_checked(told, verbose))
    except TomError as error:
        report(error)
        return [Case(source, error.line, "read", error=error.render())]
    if not cases:
        print(f"warning: {source} has no expectations ('Question? => answer')", file=sys.stderr)
    return cases


def _checked(reply: Reply, verbose: bool) -> Case:
    where = f"{reply.source}:{reply.line}"
    case = Case(reply.source, reply.line, f"line {reply.line}: {reply.question}")
    if reply.passed:
        if verbose:
            print(f"ok   {where}: {reply.question}")
        return case
    if isinstance(reply.expected, Said):
        expected, got = f'"{reply.expected.text}"', f'"{reply.answer.say}"'
    else:
        expected, got = show(reply.expected), f"{show(reply.answer.value)} ({reply.answer.say})"  # type: ignore[arg-type]
    print(f"{red('FAIL')} {where}: {reply.question}")
    print(f"  expected: {expected}")
    print(f"  got:      {got}")
    return Case(case.file, case.line, case.name, failure=f"expected: {expected}\ngot:      {got}")
