"""`tom eval`'s reading of benchmark files: every file's outcomes, printed or written as they come."""

from __future__ import annotations

import sys

from tomcli.errors import TomError
from tomcli.interfaces.evaluate.disagreements import Disagreements
from tomcli.interfaces.evaluate.evaluator import Evaluator, Outcome
from tomcli.interfaces.evaluate.parallel import answered
from tomcli.interfaces.formats import Example, Format
from tomcli.interfaces.stories import report
from tomcli.interfaces.terminal import progress
from tomcli.json_lines import json_line

SHOWN_REFUSALS = 5  # refusals shown with their error as they happen; `--json` has them all


class Records:
    """`--json`'s records on standard output.  A reader that stops reading (`… | head -2`) stops
    only them: scoring and the files being written go on, and the command's last flush of
    standard output reports the closed pipe once they are done."""

    def __init__(self) -> None:
        self.stopped = False

    def print(self, outcome: Outcome) -> None:
        if self.stopped:
            return
        try:
            print(json_line(outcome.to_json()))
        except BrokenPipeError:
            self.stopped = True


def score_files(
    chosen: Format,
    files: list[str],
    evaluator: Evaluator,
    jobs: int,
    json_out: bool,
    written: Disagreements | None,
) -> tuple[list[Outcome], list[str]]:
    """Every file's outcomes, printed or written as asked, the first few refusals shown; and the
    files that could not be read (each reported, the others read on)."""
    outcomes: list[Outcome] = []
    unreadable: list[str] = []
    shown: set[str] = set()
    records = Records()
    with progress("answering", None) as advance:
        for path in files:
            examples: list[Example] = []
            unread: TomError | None = None
            try:
                examples.extend(chosen.read(path))
            except TomError as error:
                unreadable.append(path)
                unread = error
            for outcome in answered(evaluator, examples, jobs):
                outcomes.append(outcome)
                show_refusal(outcome, shown)
                if json_out:
                    records.print(outcome)
                if written is not None and not outcome.passed:
                    written.write(outcome)
                advance()
            if unread is not None:
                report(unread)
    if len(shown) > SHOWN_REFUSALS:
        print(
            f"… {len(shown) - SHOWN_REFUSALS} more refusals not shown (--json lists them all)",
            file=sys.stderr,
        )
    return outcomes, unreadable


def show_refusal(outcome: Outcome, shown: set[str]) -> None:
    """The first few distinct refusals on stderr, as they come; the rest only counted."""
    error = outcome.error
    if error is None or error in shown:
        return
    shown.add(error)
    if len(shown) <= SHOWN_REFUSALS:
        print(error, file=sys.stderr)
