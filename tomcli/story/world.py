"""The world as told: the names a story has used and their sorts, rooms, who is present,
and where each object really is.  No engine and no beliefs: those are `Story`'s."""

from __future__ import annotations

from dataclasses import dataclass, field

from tomcli.errors import TomError, pointing_at
from tomcli.language import ast
from tomcli.story.names import NameTable
from tomcli.story.rooms import Rooms


@dataclass
class World:
    """Reality as the story has told it so far."""

    open_containers: bool = False  # entering a room shows what its containers hold
    agents: NameTable = field(default_factory=NameTable)
    things: NameTable = field(default_factory=NameTable)  # objects, containers and rooms share one namespace
    objects: set[str] = field(default_factory=set)
    containers: set[str] = field(default_factory=set)
    present: set[str] = field(default_factory=set)
    location: dict[str, str] = field(default_factory=dict)  # reality: object -> container
    first_location: dict[str, str] = field(default_factory=dict)  # memory: where each object was first
    rooms: Rooms = field(default_factory=Rooms)

    def resolve_agent(self, name: ast.Name) -> str:
        """An agent a question names: it must have been mentioned."""
        agent = self.agents.get(name.text)
        if agent is None:
            raise _unknown(name, "agent", self.agents)
        return agent

    def resolve_thing(self, name: ast.Name) -> str:
        """An object or container a question names: it must have been mentioned."""
        thing = self.things.get(name.text)
        if thing is None:
            raise _unknown(name, "object or container", self.things)
        return thing


def _unknown(name: ast.Name, kind: str, table: NameTable) -> TomError:
    close = table.closest(name.text)
    known = sorted(table)
    if close:
        hint = f"did you mean '{close}'?"
    elif known:
        shown = ", ".join(known[:8]) + (", …" if len(known) > 8 else "")
        hint = f"the story has mentioned: {shown}"
    else:
        hint = f"no {kind} has been mentioned yet"
    return pointing_at(
        f"no {kind} called '{name.text}' in the story",
        name,
        hint=hint,
        near=name.text,
        expected=f"{'an' if kind[0] in 'aeiou' else 'a'} {kind} the story has mentioned",
    )
