"""The engine registry: engines by name, what each supports, and a story moving between them."""

from __future__ import annotations

import ast
import subprocess
import sys
from itertools import product
from pathlib import Path

import pytest

from tests.support.storytelling import SCENARIOS, tell
from tomcli.errors import TomError
from tomcli.logic import engines
from tomcli.logic.actions import Action, Assignment, PresenceChange, Tell, WatchAction, Witnessed
from tomcli.logic.bisimulation import contract
from tomcli.logic.engines import (
    DEFAULT_ENGINES,
    BeliefEngine,
    UnknownEngine,
    UnsupportedAction,
    create,
    factory,
    preferring,
)
from tomcli.logic.engines.explicit import ExplicitEngine
from tomcli.logic.engines.view import FastPathError
from tomcli.logic.formulas import Sees, believes_chain, in_atom
from tomcli.story.session import Session
from tomcli.story.story import Story

PACKAGE = Path(__file__).resolve().parents[2] / "tomcli"
ENGINE_CLASSES = {"ViewEngine", "ExplicitEngine", "ContractingEngine", "GeneralEngine"}
SIGHT = Action("A", frozenset({Assignment(Sees("A", "B"), False)}))
WATCH = WatchAction(Action("A", frozenset({Assignment(Sees("A", "B"), True)})), secret=True)
TELL = Tell("A", None, in_atom("cube", "box"), frozenset(), frozenset())


class NoPresence(ExplicitEngine):
    """An engine for the test of moving: the explicit one, but it takes no presence change."""

    def apply(self, action) -> None:
        if isinstance(action, PresenceChange):
            raise UnsupportedAction("no presence changes")
        super().apply(action)


@pytest.mark.parametrize("name", sorted(engines.ENGINES))
def test_every_registered_engine_implements_the_protocol(name):
    engine = create(name, ["A", "B"], [Sees("A", "B")])
    assert isinstance(engine, BeliefEngine)
    assert factory(name) is factory(name)  # imported once
    assert engine.holds(Sees("A", "B")) and not engine.holds(Sees("B", "A"))
    assert engine.constants_at("In", 0) == frozenset()


def test_unknown_names_are_refused_with_the_known_ones():
    with pytest.raises(UnknownEngine, match=r"unknown engine 'fast': the engines are view, "):
        create("fast", [], [])
    with pytest.raises(UnknownEngine):
        Story(engines=("view", "fast"))
    with pytest.raises(UnknownEngine):
        Story(engines=())


def test_preferring_puts_one_engine_first_and_keeps_the_default_order():
    assert DEFAULT_ENGINES == ("view", "general")
    assert preferring("explicit") == ("explicit", "view", "general")
    assert preferring("view") == DEFAULT_ENGINES


def accepts(name: str, *actions) -> bool:
    """Does a new engine of that name (agents A, B) apply these actions in turn?  If it refuses
    one, it must raise `UnsupportedAction` and leave its state as it was."""
    engine = create(name, ["A", "B"], [])
    try:
        for action in actions:
            engine.apply(action)
    except UnsupportedAction:
        return False
    return True


def test_each_engine_applies_the_actions_it_supports_and_refuses_the_others():
    for name in ("view", "explicit", "general"):
        assert accepts(name, SIGHT) and accepts(name, PresenceChange("A", frozenset({"A", "B"})))
        assert accepts(name, Witnessed(frozenset(), frozenset({"A"})))
    assert accepts("general", WATCH) and accepts("general", TELL)
    for name in ("view", "explicit"):
        assert not accepts(name, WATCH) and not accepts(name, TELL)


def test_the_view_engine_refuses_before_any_change():
    engine = create("view", ["A", "B"], [])
    engine.apply(PresenceChange("A", frozenset({"A", "B"})))
    with pytest.raises(FastPathError):
        engine.apply(SIGHT)
    assert engine.holds(Sees("A", "B")) and engine.time == 0  # as before the refused action
    engine.apply(PresenceChange("A", frozenset({"A"})))  # and it goes on
    assert not engine.holds(Sees("B", "A"))
    sighted = create("view", ["A", "B"], [])
    sighted.apply(SIGHT)
    with pytest.raises(FastPathError):
        sighted.apply(PresenceChange("A", frozenset({"A"})))
    sighted.apply(PresenceChange("A", frozenset()))  # Φ empty: changes nothing, and is taken
    with pytest.raises(FastPathError):
        sighted.apply(TELL)
    assert not sighted.holds(Sees("A", "B")) and sighted.time == 1
    assert issubclass(FastPathError, UnsupportedAction)


def test_a_story_moves_to_the_first_engine_that_supports_the_next_action(monkeypatch):
    monkeypatch.setitem(engines.ENGINES, "no presence", f"{__name__}:NoPresence")
    lines = ["Sally and Anne are in the room.", "Sally puts the marble in the basket."]
    session = Session("<test>", ("no presence", "view", "explicit", "general"))
    for line in lines:
        session.feed(line)
    assert session.story.engine_name == "no presence"
    session.feed("Sally leaves.")  # the view engine supports it and comes first
    assert session.story.engine_name == "view"
    session.feed("Sally secretly watches Anne.")
    assert session.story.engine_name == "general"  # neither view nor explicit watch
    session.feed("Anne moves the marble to the box.")
    reference = tell("\n".join([*lines, "Sally leaves.", "Sally secretly watches Anne."]))
    reference.feed("Anne moves the marble to the box.")
    for chain in ([], ["Sally"], ["Anne"], ["Anne", "Sally"], ["Sally", "Anne"]):
        for container in ("basket", "box"):
            formula = believes_chain(chain, in_atom("marble", container))
            assert session.story.holds(formula) == reference.story.holds(formula), formula


def test_moving_replays_the_history_on_the_new_engine(monkeypatch):
    created: list[str] = []
    real = engines.create

    def counting(name, agents, facts, together=()):
        created.append(name)
        return real(name, agents, facts, together)

    monkeypatch.setattr("tomcli.story.story.create", counting)
    session = tell((SCENARIOS / "sally_anne.tom").read_text().split("# Example 4")[0])
    assert session.story.engine_name == "view" and "general" not in created
    before = len(session.story.actions)
    session.feed("A secretly watches B.")
    assert created[-1] == "general" and session.story.engine_name == "general"
    assert len(session.story.actions) == before + 1


def test_no_engine_of_the_list_supports_the_action_is_a_tom_error():
    session = Session("<test>", ("view",))
    session.feed("Sally and Anne are in the room.")
    session.feed("Sally leaves.")
    with pytest.raises(TomError) as caught:
        session.feed("Sally secretly watches Anne.", 3)
    assert caught.value.line == 3
    assert "no engine of this story (view)" in caught.value.message
    assert session.story.engine_name == "view" and len(session.accepted) == 2


@pytest.mark.parametrize("name", ["view", "explicit", "contracting", "general"])
def test_the_explicit_state_answers_as_the_engine_does(name):
    session = tell((SCENARIOS / "sally_anne.tom").read_text().split("# Example 4")[0], name)
    engine = session.story.engine
    state = contract(engine.explicit_state()).state
    agents = list(session.story.world.agents)
    containers = sorted(session.story.world.containers)
    for depth in range(3):
        for chain in product(agents, repeat=depth):
            for atom in [in_atom("red cube", c) for c in containers] + [Sees("A", "B"), Sees("B", "A")]:
                formula = believes_chain(chain, atom)
                assert state.holds(formula) == engine.holds(formula), formula


HEAVY = [
    "engines.general",
    "engines.general.engine",
    "engines.general.edge_conditioned",
    "plausibility",
    "bisimulation",
]
START_UP = f"""
import sys
from tomcli.story.session import Session
session = Session()
for line in ["Sally and Anne are in the room.", "Sally leaves.", "Does Sally see Anne?"]:
    session.feed(line)
print([name for name in {HEAVY!r} if "tomcli.logic." + name in sys.modules])
"""


def test_start_up_does_not_import_the_general_engine():
    run = subprocess.run([sys.executable, "-c", START_UP], capture_output=True, text=True, timeout=60)
    assert run.stdout.strip() == "[]", run.stderr


def test_no_module_outside_the_engines_names_an_engine_class():
    """Engines are chosen by name through the registry (their own package may name them)."""
    found = []
    for path in PACKAGE.rglob("*.py"):
        if path.parent.name == "engines":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            names = [alias.name for alias in node.names] if isinstance(node, ast.ImportFrom) else []
            names += [node.id] if isinstance(node, ast.Name) else []
            names += [node.attr] if isinstance(node, ast.Attribute) else []
            found += [f"{path.relative_to(PACKAGE)}:{node.lineno}: {n}" for n in names if n in ENGINE_CLASSES]
    assert found == []
