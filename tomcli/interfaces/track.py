"""`tom track`: a robot's perception stream (events, or frames of 3-D positions) in, answers
and announcements out.  A noisy stream never stops it: each problem is one warning line
on standard error, and the count comes at the end.
"""

from __future__ import annotations

import sys
from typing import Annotated

import typer

from tomcli.interfaces.options import AnimatedOption, RobotOption, SayOption, checked_voice
from tomcli.interfaces.sinks import open_voice

Stream = Annotated[
    str | None, typer.Argument(metavar="[FILE|-]", help="JSON Lines events (default '-': standard input).")
]
Frames = Annotated[
    str | None,
    typer.Option(
        "--frames", metavar="FILE|-", help="Read frames of 3-D positions instead, via the triggers."
    ),
]
Debounce = Annotated[float, typer.Option(min=0, help="Seconds an entity may be lost yet not have left.")]
Window = Annotated[
    float, typer.Option(min=0, help="Seconds of stream time within which late events are put back in order.")
]
Radius = Annotated[
    float, typer.Option(min=0, help="Metres: a cube's bounding sphere (a hand in it takes it).")
]
Opening = Annotated[
    str,
    typer.Option(
        metavar="X,Y,Z", help="Metres: the bounding box at a box's opening (one number for a cube)."
    ),
]
Reach = Annotated[float, typer.Option(min=0, help="Metres: an empty hand this near a box reaches for it.")]
LostAfter = Annotated[float, typer.Option(min=0, help="Seconds unseen before tracking is lost (--frames).")]
Check = Annotated[
    bool,
    typer.Option(
        "--check", help="Verify the stream's `expect` fields: 'N passed, N failed', exit 1 on a failure."
    ),
]
Quiet = Annotated[bool, typer.Option("--quiet", "-q", help="Count the warnings without printing each.")]


def track(
    stream: Stream = None,
    frames: Frames = None,
    debounce: Debounce = 0.5,
    window: Window = 0.3,
    radius: Radius = 0.06,
    opening: Opening = "0.2,0.2,0.2",
    reach: Reach = 0.15,
    lost_after: LostAfter = 0.2,
    check: Check = False,
    quiet: Quiet = False,
    say: SayOption = "console",
    robot: RobotOption = None,
    animated: AnimatedOption = False,
) -> None:
    """Follow a perception stream: events (Section 5.1) or 3-D frames through triggers (Section 4)."""
    from tomcli.errors import TomError
    from tomcli.interfaces.stories import report
    from tomcli.perception.events import Notice, stream_lines
    from tomcli.perception.pipeline import Tracker
    from tomcli.perception.triggers import Geometry
    from tomcli.sources import STDIN, source_name

    if stream is not None and frames is not None:
        raise typer.BadParameter("give either an event stream or --frames, not both", param_hint="'--frames'")
    path = frames if frames is not None else stream or STDIN
    source = source_name(path)
    geometry = Geometry(radius, _box_size(opening), reach, lost_after)

    def warn(notice: Notice) -> None:
        if not quiet:
            print(notice.render(), file=sys.stderr, flush=True)

    with open_voice(checked_voice(say, robot, animated)) as voice:
        tracker = Tracker(
            source, lambda reply: voice.speak([reply]), warn, frames is not None, geometry, window, debounce
        )
        try:
            for number, text in stream_lines(path, idle=min(window, debounce) / 2 or 0.05):
                if text is None:
                    tracker.idle()
                else:
                    tracker.feed(number, text)
        except TomError as error:
            report(error)
            raise typer.Exit(1) from None
        except KeyboardInterrupt:
            print("interrupted: applying what was held back", file=sys.stderr)
        tracker.finish()
    checks = tracker.bridge.checks
    seen = f"{tracker.triggers.frames} frames, " if frames is not None else ""
    events = tracker.bridge.events
    print(
        f"{source}: {seen}{events} event{'' if events == 1 else 's'}, {tracker.warnings} "
        f"warning{'' if tracker.warnings == 1 else 's'}",
        file=sys.stderr,
    )
    if check:
        for failed in (c for c in checks if not c.passed):
            print(f"FAIL {failed.event.source}:{failed.event.line}: {failed.event.describe()}")
            print(f"  expected: {failed.expected}\n  got:      {failed.got}")
        failures = sum(not c.passed for c in checks)
        print(f"{len(checks) - failures} passed, {failures} failed")
        raise typer.Exit(1 if failures else 0)


def _box_size(text: str) -> tuple[float, float, float]:
    """`0.2,0.2,0.12` (or `0.2` for a cube) as metres."""
    try:
        sizes = [float(part) for part in text.split(",")]
    except ValueError:
        sizes = []
    if len(sizes) == 1:
        sizes *= 3
    if len(sizes) != 3 or min(sizes) <= 0:
        raise typer.BadParameter(
            f"'{text}': give three sizes in metres, like 0.2,0.2,0.12", param_hint="'--opening'"
        )
    return (sizes[0], sizes[1], sizes[2])
