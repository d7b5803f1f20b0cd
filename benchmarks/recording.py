"""Plausible world-model recordings: hands and cubes moving along smooth paths at 50 Hz,
with tracking noise and dropped frames, for the paper's tasks (Sections 6.1 and 6.2).

The scene is the paper's table: boxes with their openings up, a cube on the table,
people standing behind it.  A hand moves between waypoints with eased motion; a cube in
a hand follows it; a cube below a box's rim is hidden.  Every position is jittered, and
detections drop out for a few frames (shorter than the triggers' `lost_after`); one
person is lost for longer (a flicker the event layer must absorb) and one frame arrives
out of order.  Seeded, so a recording is the same every time it is made:

    python benchmarks/recording.py scenarios/
"""

from __future__ import annotations

import json
import random
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

Point = tuple[float, float, float]

TABLE_CUBE: Point = (0.0, 0.40, 0.78)
BOX_OPENINGS: dict[str, Point] = {"box 1": (-0.30, 0.50, 0.85), "box 2": (0.30, 0.50, 0.85)}
DOOR: Point = (-2.0, 1.6, 0.0)
CARRY = (0.0, 0.0, -0.03)  # a held cube, relative to the hand
IN_BOX_DEPTH = 0.08  # a cube put in a box rests this far below the opening
HIDDEN_BELOW = 0.02  # a cube this far below a box's opening is out of sight


def _add(a: Point, b: Point) -> Point:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def _between(a: Point, b: Point, f: float) -> Point:
    return (a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f)


def _ease(f: float) -> float:
    """Smoothstep: hands speed up and slow down."""
    return f * f * (3 - 2 * f)


@dataclass
class Body:
    """A person the cameras track: where they stand, their head and their hand."""

    spot: Point
    position: Point
    hand: Point
    present: bool = False

    @property
    def rest(self) -> Point:
        return _add(self.position, (0.0, -0.20, 1.00))

    @property
    def head(self) -> Point:
        return _add(self.position, (0.0, 0.0, 1.60))


def _move_hand(body: Body, start: Point, end: Point, f: float) -> None:
    """One step of a reach: the hand a fraction f of the way."""
    body.hand = _between(start, end, f)


@dataclass
class Scene:
    """Acts a task out and records what the world model would see, frame by frame."""

    seed: int
    rate: float = 50.0
    noise: float = 0.004  # metres, standard deviation of every coordinate
    drop: float = 0.02  # chance a detection starts dropping out in a frame
    frame_drop: float = 0.01  # chance a whole frame is lost
    lines: list[str] = field(default_factory=list)
    bodies: dict[str, Body] = field(default_factory=dict)
    cubes: dict[str, Point] = field(default_factory=lambda: {"red cube": TABLE_CUBE})
    held: dict[str, str] = field(default_factory=dict)  # cube -> person
    t: float = 0.0
    _frames: list[str] = field(default_factory=list)
    _dropping: dict[str, int] = field(default_factory=dict)  # entity -> frames still missing
    _lost: set[str] = field(default_factory=set)

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)

    # ------------------------------------------------------------------ the story
    def declare(self, people: list[str]) -> None:
        self._line(
            {
                "t": 0.0,
                "event": "entities",
                "agents": people,
                "objects": sorted(self.cubes),
                "containers": sorted(BOX_OPENINGS),
            }
        )
        for number, name in enumerate(people):
            spot = (-0.5 + number * 1.0 / max(1, len(people) - 1), 1.0, 0.0)
            self.bodies[name] = Body(spot, DOOR, _add(DOOR, (0.0, -0.20, 1.00)))

    def enter(self, person: str) -> None:
        body = self.bodies[person]
        body.present = True
        self._walk(body, DOOR, body.spot)

    def leave(self, person: str) -> None:
        body = self.bodies[person]
        self._walk(body, body.spot, DOOR)
        body.present = False
        self.wait(0.3)

    def move(self, person: str, cube: str, box: str) -> None:
        """Take the cube from wherever it is (the table or a box) and put it into `box`."""
        hand = self.bodies[person]
        grab = _add(self.cubes[cube], (0.0, 0.0, -CARRY[2]))
        opening = BOX_OPENINGS[box]
        self._reach_to(hand, [_add(grab, (0.0, 0.0, 0.15)), grab], [0.7, 0.3])
        self.held[cube] = person
        self._reach_to(
            hand,
            [
                _add(grab, (0.0, 0.0, 0.20)),
                _add(opening, (0.0, 0.0, 0.12)),
                _add(opening, (0.0, 0.0, -IN_BOX_DEPTH - CARRY[2])),
            ],
            [0.3, 0.8, 0.3],
        )
        del self.held[cube]
        self._reach_to(hand, [_add(opening, (0.0, 0.0, 0.15)), hand.rest], [0.3, 0.6])

    def reach(self, person: str, box: str) -> None:
        """Reach out towards a box (Section 6.3's intention), then withdraw."""
        hand = self.bodies[person]
        self._reach_to(hand, [_add(BOX_OPENINGS[box], (0.0, 0.0, 0.05))], [0.8])
        self.wait(0.3)
        self._reach_to(hand, [hand.rest], [0.6])

    def ask(self, text: str, expect: str | None = None) -> None:
        expectation = {"expect": expect} if expect else {}
        self._line({"t": round(self.t, 3), "event": "ask", "text": text, **expectation})

    def ask_all(self, questions: dict[str, str]) -> None:
        """Questions asked together, each with the answer the paper gives."""
        for text, expect in questions.items():
            self.ask(text, expect)

    def wait(self, seconds: float) -> None:
        self._animate(seconds, lambda f: None)

    def flicker(self, person: str, seconds: float) -> None:
        """The tracker loses a person standing still for longer than a dropped frame."""
        self._lost.add(person)
        self.wait(seconds)
        self._lost.discard(person)

    def late_frame(self) -> None:
        """The network delivers an old frame after newer ones."""
        self.lines.append(self._frames[-3])

    # ------------------------------------------------------------------ motion
    def _walk(self, body: Body, start: Point, end: Point) -> None:
        def step(f: float) -> None:
            body.position = _between(start, end, f)
            body.hand = body.rest

        self._animate(1.0, step)

    def _reach_to(self, body: Body, waypoints: list[Point], durations: list[float]) -> None:
        for target, seconds in zip(waypoints, durations, strict=True):
            self._animate(seconds, partial(_move_hand, body, body.hand, target))

    def _animate(self, seconds: float, update: Callable[[float], None]) -> None:
        steps = max(1, round(seconds * self.rate))
        for k in range(1, steps + 1):
            update(_ease(k / steps))
            for cube, person in self.held.items():
                self.cubes[cube] = _add(self.bodies[person].hand, CARRY)
            self.t += 1 / self.rate
            self._frame()

    # ------------------------------------------------------------------ what the cameras see
    def _frame(self) -> None:
        seen: dict[str, object] = {}
        for name, body in self.bodies.items():
            if body.present and self._detected(name):
                seen[name] = {"head": self._jitter(body.head), "hand": self._jitter(body.hand)}
        for cube, where in self.cubes.items():
            if not self._hidden(where) and self._detected(cube):
                seen[cube] = self._jitter(where)
        for box, opening in BOX_OPENINGS.items():
            if self._detected(box):
                seen[box] = self._jitter(opening)
        text = json.dumps({"t": round(self.t, 3), "entities": seen}, separators=(",", ":"))
        self._frames.append(text)
        if self.rng.random() >= self.frame_drop:
            self.lines.append(text)

    def _detected(self, name: str) -> bool:
        if name in self._lost:
            return False
        if name in self._dropping:  # a drop-out lasts a few frames, then the entity is seen again
            self._dropping[name] -= 1
            if self._dropping[name] < 0:
                del self._dropping[name]
            return name not in self._dropping
        if self.rng.random() < self.drop:
            self._dropping[name] = self.rng.randint(0, 3)
            return False
        return True

    def _hidden(self, cube: Point) -> bool:
        return any(
            abs(cube[0] - x) < 0.08 and abs(cube[1] - y) < 0.08 and cube[2] < z - HIDDEN_BELOW
            for x, y, z in BOX_OPENINGS.values()
        )

    def _jitter(self, p: Point) -> list[float]:
        return [round(v + self.rng.gauss(0.0, self.noise), 3) for v in p]

    def _line(self, record: dict) -> None:
        self.lines.append(json.dumps(record, ensure_ascii=False))


# ---------------------------------------------------------------- the paper's tasks


def sally_anne(seed: int = 1) -> Scene:
    """Figure 3: Sally puts the cube in box 1 and leaves; Anne moves it to box 2."""
    scene = Scene(seed)
    scene.declare(["sally", "anne"])
    scene.wait(0.5)
    scene.enter("sally")
    scene.enter("anne")
    scene.move("sally", "red cube", "box 1")
    scene.leave("sally")
    scene.flicker("anne", 0.3)
    scene.wait(0.5)
    scene.move("anne", "red cube", "box 2")
    scene.late_frame()
    scene.wait(1.0)
    scene.ask_all(
        {
            "Where is the red cube?": "box 2",
            "Where does Sally believe the red cube is?": "box 1",
            "Where will Sally look for the red cube?": "box 1",
            "Where does Anne believe the red cube is?": "box 2",
            "Where does Anne believe that Sally believes the red cube is?": "box 1",
            "Does Sally see Anne?": "no",
        }
    )
    scene.enter("sally")
    scene.reach("sally", "box 1")  # the robot: "If you are looking for the red cube, it is now in box 2."
    scene.wait(1.0)
    return scene


def second_order(seed: int = 2) -> Scene:
    """Section 6.2, from an empty room (its footnote 3): C first puts the cube in box 1."""
    scene = Scene(seed)
    scene.declare(["a", "b", "c"])
    scene.wait(0.5)
    for person in ("a", "b", "c"):
        scene.enter(person)
    scene.move("c", "red cube", "box 1")
    scene.leave("a")
    scene.move("b", "red cube", "box 2")
    scene.leave("b")
    scene.flicker("c", 0.35)
    scene.move("c", "red cube", "box 1")
    scene.enter("a")
    scene.move("a", "red cube", "box 2")
    scene.late_frame()
    scene.leave("a")
    scene.wait(1.0)
    scene.ask_all(
        {
            "Where is the red cube?": "box 2",
            "Where does A believe the red cube is?": "box 2",
            "Where does B believe the red cube is?": "box 2",
            "Where does A believe that B believes the red cube is?": "box 1",  # the second-order false belief
            "Where does B believe that A believes the red cube is?": "box 1",
            "Where does C believe that A believes the red cube is?": "box 2",
            "B_A B_B In(red cube, x)": "box 1",
        }
    )
    return scene


# The recordings `main` writes, each made with its own default seed.
RECORDINGS: dict[str, Callable[[], Scene]] = {"sally_anne": sally_anne, "second_order": second_order}


def main(argv: list[str]) -> None:
    folder = Path(argv[0] if argv else "scenarios")
    folder.mkdir(parents=True, exist_ok=True)
    for name, make in RECORDINGS.items():
        path = folder / f"{name}.frames.jsonl"
        scene = make()
        path.write_text("\n".join(scene.lines) + "\n", encoding="utf-8")
        print(f"wrote {path}: {len(scene.lines)} lines, {scene.t:.1f} s at {scene.rate:g} Hz")


if __name__ == "__main__":
    main(sys.argv[1:])
