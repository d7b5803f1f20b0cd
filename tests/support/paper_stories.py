"""Random stories in the paper's language (enter, leave, put, move, pick up), as text lines."""

from __future__ import annotations

from hypothesis import strategies as st

AGENTS = ("A", "B", "C")
OBJECTS = ("red cube", "ball")
CONTAINERS = ("box 1", "box 2", "box 3")  # box 3 is in the hall in room stories


@st.composite
def paper_stories(draw) -> list[str]:
    """A valid story in the paper's fragment: entering, leaving, putting, moving, removing."""
    present = set(draw(st.sets(st.sampled_from(AGENTS))))
    lines = (
        [
            f"{', '.join(sorted(present))} are in the room.".replace(", ", " and ")
            if len(present) == 2
            else f"{', '.join(sorted(present))} is in the room."
        ]
        if present
        else []
    )
    where: dict[str, str | None] = {}
    for _ in range(draw(st.integers(1, 9))):
        agent = draw(st.sampled_from(AGENTS))
        if agent not in present:
            lines.append(f"{agent} enters the room.")
            present.add(agent)
            continue
        kind = draw(st.sampled_from(["leave", "put", "move", "remove"]))
        obj = draw(st.sampled_from(OBJECTS))
        container = draw(st.sampled_from(CONTAINERS))
        if kind == "leave":
            lines.append(f"{agent} leaves the room.")
            present.discard(agent)
        elif kind == "put" and where.get(obj) is None:
            lines.append(f"{agent} puts the {obj} in {container}.")
            where[obj] = container
        elif kind == "remove" and where.get(obj):
            lines.append(f"{agent} takes the {obj} out of {where[obj]}.")
            where[obj] = None
        elif obj in where:
            lines.append(f"{agent} moves the {obj} to {container}.")
            where[obj] = container
    return lines
