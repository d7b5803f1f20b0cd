"""`tom plan`: what the robot should say, to whom, to make a goal true (`tomcli.planning`).

The plan is printed as sentences of the story language, so that appending them to the story and
telling it again (`tom run`) gives the goal; its cost and the reason for each step follow as
comments, which a story ignores.
"""

from __future__ import annotations

import json
import re
from typing import Annotated

import typer

from tomcli.errors import TomError
from tomcli.interfaces.commands.options import (
    Containers,
    ContainersOption,
    MaxWorldsOption,
    TimeoutOption,
    TrustOption,
)
from tomcli.interfaces.outputs import usage_error
from tomcli.interfaces.stories import report, tell_lines
from tomcli.language.ast import TrustPolicy
from tomcli.logic.engines import MAX_WORLDS
from tomcli.planning import maepl, policies
from tomcli.planning.mastar import DOMAIN_STATES, DOMAIN_STEPS, Solution, read_domain, solve
from tomcli.planning.search import MAX_NODES, MAX_STEPS, ROBOT, Plan, plan
from tomcli.planning.steps import DEFAULT_COST, MEASURES
from tomcli.sources import source_name, story_lines
from tomcli.story.session import Limits, Session

GOAL_SOURCE = "--goal"  # where an error in the goal is placed


def plan_command(
    files: Annotated[
        list[str],
        typer.Argument(
            help="The story file (.tom; '-' reads standard input), with --goal; without it, "
            "planning domain files, each solved on its own: mA* (EFP, deep) or .maepl (KR 2021)."
        ),
    ],
    goal: Annotated[
        str | None,
        typer.Option(
            "--goal",
            "-g",
            metavar="GOAL",
            help="What should come true, in English ('Anne knows where the marble is.') or formal "
            "syntax ('B_Anne In(marble, box)'); clauses joined by 'and'.",
        ),
    ] = None,
    *,
    actor: Annotated[
        str,
        typer.Option(
            "--as", metavar="NAME", help="Who acts (comes in first if the story has no such agent)."
        ),
    ] = ROBOT,
    cost: Annotated[
        str,
        typer.Option(
            "--cost",
            metavar="MEASURES",
            help=f"What a plan costs, most important first, of {', '.join(MEASURES)}.",
        ),
    ] = ",".join(DEFAULT_COST),
    max_steps: Annotated[
        int | None,
        typer.Option(
            "--max-steps",
            min=0,
            metavar="N",
            help=f"The longest plan looked for ({MAX_STEPS} for a story, {DOMAIN_STEPS} for a domain).",
        ),
    ] = None,
    moves: Annotated[bool, typer.Option("--moves", help="Let the robot move objects too.")] = False,
    agents: Annotated[
        bool,
        typer.Option(
            "--agents",
            help="Let the people in the story act too: each tells only what they believe, so that "
            "every step is one its actor can take from their own perspective.",
        ),
    ] = False,
    max_states: Annotated[
        int | None,
        typer.Option(
            "--max-states",
            min=1,
            metavar="N",
            help=f"Give up past N states ({MAX_NODES:,} for a story, {DOMAIN_STATES:,} for a domain).",
        ),
    ] = None,
    json_out: Annotated[
        bool, typer.Option("--json", help="One JSON object: the plan, its cost, each step's why.")
    ] = False,
    containers: ContainersOption = Containers.closed,
    trust: TrustOption = TrustPolicy.everyone,
    max_worlds: MaxWorldsOption = MAX_WORLDS,
    timeout: TimeoutOption = None,
) -> None:
    """Find the cheapest things to say (or do) that make GOAL true after the story; or solve
    planning domains."""
    if goal is None:
        if any(path == "-" or path.endswith(".tom") for path in files):
            usage_error("a story is planned for with --goal GOAL: what should come true after it")
        raise typer.Exit(_domains(files, max_steps, max_states, json_out))
    if len(files) != 1:
        usage_error("a story is planned for one file at a time: give one story file with --goal")
    story = files[0]
    measures = [m.strip() for m in cost.split(",") if m.strip()]
    if not measures or any(m not in MEASURES for m in measures):
        usage_error(f"--cost takes measures among {', '.join(MEASURES)}, most important first, not '{cost}'")
    if not re.fullmatch(r"[A-Z][\w'-]*", actor):
        usage_error(f"--as takes an agent's name, a capitalised word ('Robot', 'Anne'), not '{actor}'")
    source = source_name(story)
    session = Session(
        source, open_containers=containers is Containers.open, trust=trust, limits=Limits(max_worlds, timeout)
    )
    try:
        for _reply in tell_lines(session, source, story_lines(story)):
            pass  # the story's own questions are `tom run`'s business
        found = _planned(
            session,
            goal,
            actor,
            cost,
            MAX_STEPS if max_steps is None else max_steps,
            moves,
            max_states,
            agents,
        )
    except TomError as error:
        report(error)
        raise typer.Exit(1) from None
    if json_out:
        print(json.dumps(found.to_json(source), ensure_ascii=False))
    else:
        print(found.render())
    raise typer.Exit(0 if found.solved else 1)


def _planned(
    session: Session,
    goal: str,
    actor: str,
    cost: str,
    max_steps: int,
    moves: bool,
    max_states: int | None,
    agents: bool,
) -> Plan:
    """The plan, with an error in the goal placed in it."""
    try:
        return plan(
            session,
            goal,
            robot=actor,
            cost=[m.strip() for m in cost.split(",") if m.strip()],
            max_steps=max_steps,
            moves=moves,
            max_nodes=MAX_NODES if max_states is None else max_states,
            agents=agents,
        )
    except TomError as error:
        raise (error.at(GOAL_SOURCE, 1, goal) if error.source is None else error) from None


def _domains(files: list[str], max_steps: int | None, max_states: int | None, json_out: bool) -> int:
    """Solve each domain file in turn (a `.maepl` one as the KR 2021 planner writes them, any other
    as mA*); exit 1 if any is unsolved or cannot be read."""
    failed = False
    for path in files:
        try:
            found, note = _solved(path, max_steps, max_states)
        except TomError as error:
            report(error)
            failed = True
            continue
        failed = failed or not found.solved
        if json_out:
            record = found.to_json() | ({} if note is None else {"announcements": note})
            print(json.dumps(record, ensure_ascii=False), flush=True)
            continue
        if note is not None:
            print(f"{found.source}: {note}")
        if isinstance(found, policies.Policy) and found.solved and found.branches:
            assert found.policy is not None
            replayed = "replayed on every branch" if found.replayed else "NOT replayed"
            took = f"{found.seconds:.2f} s, {found.explored} states, {replayed}"
            print(
                f"{found.source}: a policy that branches, at most {found.policy.height} actions, "
                f"worst-case cost {found.cost} ({took})"
            )
            print("\n".join(f"  {line}" for line in found.policy.lines()), flush=True)
        elif found.solved:
            replayed = "replayed" if found.replayed else "NOT replayed"
            took = f"{found.seconds:.2f} s, {found.explored} states, {replayed}"
            costs = "" if found.cost is None else f", cost {found.cost}"
            print(f"{found.source}: {len(found.plan)} actions{costs} ({took})")
            print(f"  {' '.join(found.plan) or '(nothing to do)'}", flush=True)
        else:
            print(f"{found.source}: no plan ({found.limit}; {found.seconds:.2f} s)", flush=True)
    return 1 if failed else 0


def _solved(
    path: str, max_steps: int | None, max_states: int | None
) -> tuple[Solution | policies.Policy, str | None]:
    """A `.maepl` problem's cheapest implicitly coordinated policy (it branches where it must), or an
    mA* domain's shortest plan; and how the file's announcements were read, where it enables them
    (part of that reading is tomcli's own, so the output says it)."""
    text, source = "\n".join(story_lines(path)), source_name(path)
    if path.endswith(".maepl"):
        problem = maepl.read_problem(text, source)
        return policies.solve(problem, max_states or policies.POLICY_STATES), maepl.reading(problem)
    domain = read_domain(text, source)
    return solve(domain, DOMAIN_STEPS if max_steps is None else max_steps, max_states or DOMAIN_STATES), None
