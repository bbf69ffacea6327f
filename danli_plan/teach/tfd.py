"""An EDH instance seen as a TfD game (Two-agent task From Dialog): the game's initial state, the whole
dialog of the session, no action history, and the goal the whole session reaches.

Everything comes from the file, in the EDH layout again, so that the importer, the annotator and the scene
builder read it as they read any instance:

- `init_state_diff` is the diff between the game's start and the instance's start, so at the game's start
  every boolean state a record lists had the other value, every object stood where its objectId says
  (positions, boxes and parents the history changed are dropped, and parents inferred again), slices the
  history cut did not exist yet, and TEACh's own `simbot*` properties were not set;
- `final_state_diff` (the game's start against the end of the instance) gives the goal: it becomes
  `state_changes`;
- the dialog is every utterance TEACh logs in `interactions` (the history's dialog when it logs none); the
  driver's actions are `driver_action_history` followed by `driver_actions_future`, the reference path.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from danli_plan.errors import TeachError
from danli_plan.teach.edh import is_true, parse_object_id
from danli_plan.teach.importer import CHANGING_STATES

TEXT_ACTION = 100
"""TEACh's action id of an utterance."""
ROLES = {0: "Commander", 1: "Driver"}
_UNCHANGED = ("distance", "visible", "obstructed", "objectType")


def tfd_view(data: Mapping[str, Any], source: str) -> dict[str, Any]:
    """The EDH-layout dict of the game behind an EDH instance, from its start (module docstring)."""
    if data.get("danli_instance_ids") is not None:
        raise TeachError(f"{source}: danli_instance_ids: this EDH file was exported by danli, and its init_state_diff "
                         "is the state at the start, not a diff; run TfD on the episode file it was exported from")
    final = data.get("final_state_diff")
    if not isinstance(final, dict) or not isinstance(final.get("objects"), dict):
        raise TeachError(f"{source}: final_state_diff: missing or not an object with `objects`; TfD needs the diff "
                         "between the game's start and the end of the instance (TEACh's EDH files have it)")
    state = data.get("init_state_diff")
    objects = state.get("objects", {}) if isinstance(state, dict) else {}
    if not isinstance(objects, dict):
        raise TeachError(f"{source}: init_state_diff.objects: expected an object of objectId -> record")
    history = list(data.get("driver_action_history") or [])
    return {
        **{k: v for k, v in data.items() if k not in ("interactions", "final_state_diff")},
        "instance_id": f"{data.get('instance_id', source)}",
        "dialog_history": whole_dialog(data),
        "driver_action_history": [],
        "driver_actions_future": history + list(data.get("driver_actions_future") or []),
        "init_state_diff": {"agents": {}, "objects": game_start_objects(objects)},
        "state_changes": {"agents": {}, "objects": final["objects"]},
        "interactions": list(data.get("interactions") or []),
        "pred_start_idx": 0,
        "expected_init_goal_conditions_total": None,
        "expected_init_goal_conditions_satisfied": None,
    }


def game_start_objects(objects: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """The records at the game's start: what the history changed turned back, slices it cut left out."""
    sliced = {oid for oid, r in objects.items() if isinstance(r, dict) and is_true(r.get("isSliced"))}
    start: dict[str, dict[str, Any]] = {}
    for oid, record in objects.items():
        parsed = parse_object_id(oid)
        if not isinstance(record, dict) or (parsed is not None and parsed.is_part and parsed.base in sliced):
            continue
        kept = {k: v for k, v in record.items() if k in _UNCHANGED}
        kept.update({k: not is_true(v) for k, v in record.items() if k in CHANGING_STATES and isinstance(v, (bool, int))})
        start[oid] = kept
    return start


def whole_dialog(data: Mapping[str, Any]) -> list[list[str]]:
    """Every utterance of the session TEACh logs in `interactions`, as [role, text]; the history's dialog
    when the file logs none."""
    turns = []
    for item in data.get("interactions") or ():
        if isinstance(item, dict) and item.get("action_id") == TEXT_ACTION and item.get("agent_id") in ROLES:
            text = item.get("corrected_utterance") or item.get("utterance")
            if isinstance(text, str) and text:
                turns.append([ROLES[item["agent_id"]], text])
    return turns or [list(turn) for turn in data.get("dialog_history") or ()]
