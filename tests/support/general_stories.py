"""Random valid stories with watching and telling, for the general engine (tests of Why on it).

Built from hypothesis-drawn integers against a simulation of who is in the room, who is
outside and who watches whom, so every sentence is one the story accepts.
"""

from __future__ import annotations

from hypothesis import strategies as st

AGENTS = ("A", "B", "C", "D")  # D is named when it first enters, mid-story
OBJECTS = ("cube", "ball")
CONTAINERS = ("box", "bin", "jar")
SETUP = ["A, B and C are in the room.", "The cube is in the box.", "The ball is in the jar."]
TRUST = ("everyone", "nobody", "those who left after them")

step = st.tuples(st.integers(0, 7), st.integers(0, 9), st.integers(0, 9), st.integers(0, 9))
plans = st.tuples(st.integers(0, 2), st.lists(step, min_size=2, max_size=12))


def story_lines(trust: int, steps: list[tuple[int, int, int, int]]) -> list[str]:
    """The set-up, a trust policy, then events: moves, exits and entries, watches, tellings."""
    lines = [f"Agents trust {TRUST[trust]}.", *SETUP]
    inside, watching, named = {"A", "B", "C"}, set[str](), {"A", "B", "C"}
    for kind, first, second, third in steps:
        present = [a for a in AGENTS if a in inside]
        outside = [a for a in AGENTS if a not in inside and a in named]
        if kind == 3 and "D" not in named and first % 3 == 0:
            outside.append("D")
        if kind in (0, 1) and present:  # a move
            agent = present[first % len(present)]
            obj, container = OBJECTS[second % 2], CONTAINERS[third % 3]
            lines.append(f"{agent} moves the {obj} to the {container}.")
        elif kind == 2 and present:
            agent = present[first % len(present)]
            inside.discard(agent)
            watching.discard(agent)
            lines.append(f"{agent} leaves the room.")
        elif kind == 3 and outside:
            agent = outside[first % len(outside)]
            inside.add(agent)
            named.add(agent)
            watching.discard(agent)
            lines.append(f"{agent} enters the room.")
        elif kind in (4, 7) and outside and present:
            watcher, watched = outside[first % len(outside)], present[second % len(present)]
            if watcher not in watching:
                watching.add(watcher)
                how = "secretly watches {}" if third % 2 else "watches {} through the window"
                lines.append(f"{watcher} {how.format(watched)}.")
        elif kind == 5 and present:
            speaker = present[first % len(present)]
            others = [a for a in sorted(named) if a != speaker]
            obj, container = OBJECTS[second % 2], CONTAINERS[third % 3]
            if third % 2:
                listener = others[second % len(others)]
                how = TELLINGS[(first + second) % 3] if listener in inside else "writes to"
                lines.append(f"{speaker} {how} {listener} that the {obj} is in the {container}.")
            else:
                lines.append(f"{speaker} announces that the {obj} is in the {container}.")
        elif kind == 6 and watching:
            watcher = sorted(watching)[first % len(watching)]
            watching.discard(watcher)
            lines.append(f"{watcher} stops watching.")
    return lines


# A telling where the teller and the hearer are together, in each of its ways (apart, it is written).
TELLINGS = ("tells", "privately tells", "secretly tells")


CHAINS = [
    (),
    ("A",),
    ("B",),
    ("C",),
    ("D",),
    ("A", "B"),
    ("B", "A"),
    ("C", "A"),
    ("A", "D"),
    ("D", "B"),
    ("A", "C", "B"),
]
