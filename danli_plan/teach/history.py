"""What the driver's action history did to the objects, replayed from its records: which receptacle each
object was last placed in, what it opened, switched or sliced, and what it holds at the end.

`init_state_diff` usually records these effects already; the scene builder uses the history for what the
diff leaves out and reports where the two disagree. Actions TEACh logs as failed (`interactions[].success`,
matched by `time_start`) did nothing.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from danli_plan.teach.edh import EdhInstance

STATE_EFFECTS: Mapping[str, tuple[str, bool]] = {
    "Open": ("isOpen", True), "Close": ("isOpen", False), "ToggleOn": ("isToggled", True),
    "ToggleOff": ("isToggled", False), "Slice": ("isSliced", True),
}


@dataclass(frozen=True)
class HistoryEffects:
    """The lasting effects of the history: objectId -> {state: value}, objectId -> the receptacle it was
    last placed on (objectIds), the object held at the end, and the index of every action that addressed
    an object the scene lacks."""

    states: Mapping[str, Mapping[str, bool]] = field(default_factory=dict)
    placed: Mapping[str, str] = field(default_factory=dict)
    picked: frozenset[str] = frozenset()
    held: str | None = None
    missing: tuple[tuple[int, str, str], ...] = ()
    """(action index, action name, objectId) of actions on objects that are not in the scene."""


def history_effects(edh: EdhInstance, known: Mapping[str, Any]) -> HistoryEffects:
    """Replay `driver_action_history` over the objectIds `known` (the scene's objects)."""
    failed = {float(i["time_start"]) for i in edh.interactions
              if i.get("agent_id") == 1 and i.get("success") == 0 and isinstance(i.get("time_start"), (int, float))}
    states: dict[str, dict[str, bool]] = {}
    placed: dict[str, str] = {}
    picked: set[str] = set()
    missing: list[tuple[int, str, str]] = []
    held: str | None = None
    for n, action in enumerate(edh.history):
        if action.oid is None or (action.time is not None and action.time in failed):
            continue
        if action.oid not in known:
            missing.append((n, action.name, action.oid))
            continue
        if action.name == "Pickup":
            held = action.oid
            picked.add(action.oid)
            placed.pop(action.oid, None)
        elif action.name == "Place" and held is not None:
            placed[held] = action.oid
            held = None
        elif action.name in STATE_EFFECTS:
            name, value = STATE_EFFECTS[action.name]
            states.setdefault(action.oid, {})[name] = value
    return HistoryEffects(states, placed, frozenset(picked), held, tuple(missing))
