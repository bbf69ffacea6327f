"""Write danli episodes (docs/episodes.md) in TEACh's EDH layout, so one format trains the subgoal predictor.

The episode's world is the state at the start; the game's initial state is `extras.initial_world` when the
episode has a history; the final state comes from replaying `driver_actions_future` in the built-in
simulator. Then, as TEACh builds its files: instance ids become AI2-THOR objectIds (kept in
`danli_instance_ids`), `init_state_diff` holds a record per object (identity, position and bounding box,
parents, the states that are true or that the history changed, TEACh's `simbot*` properties),
`state_changes` the properties the future changes (TEACh's `get_state_diff_changes` over its checked
properties), and the goal-condition counts are TEACh's. `danli_subgoals` is kept as it is.
With `diff`, `init_state_diff` is TEACh's diff instead: it lists only the objects that changed since the game
began, each with only what changed (a slice cut since then, all of it), so an object, a state or a place the
history left alone is unrecorded, as in a real instance (docs/subgoal-predictor.md, Round 14).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.episode import Episode, load_episode
from danli_plan.errors import TeachError
from danli_plan.files import atomic_write
from danli_plan.sim.replay import replay
from danli_plan.teach.actions import ACTION_INDEX, BY_NAME, is_interaction
from danli_plan.teach.edh import assign_object_ids, is_true, parse_object_id
from danli_plan.teach.goals import CHECKED_PROPERTIES, count_goal_conditions, goal_components, teach_records
from danli_plan.world import Instance
from danli_plan.world_io import world_from_dict

log = logging.getLogger(__name__)
_IDENTITY = ("objectId", "name", "position", "axisAlignedBoundingBox", "parentReceptacles")
_RECORD_STATES = ("isToggled", "isBroken", "isFilledWithLiquid", "isDirty", "isUsedUp", "isCooked", "isOpen",
                  "isSliced", "isPickedUp", "simbotIsBoiled", "simbotIsFilledWithWater", "simbotIsFilledWithCoffee",
                  "simbotIsCooked", "simbotPickedUp", "simbotLastParentReceptacle")


def export_episodes(paths: Iterable[Path], out_dir: Path, domain: DomainSpec) -> list[tuple[Path, Path]]:
    """Write `out_dir/<instance>.json` for every episode file (a folder stands for its `*.json`)."""
    files = [f for p in paths for f in (sorted(p.glob("*.json")) if p.is_dir() else [p])]
    if not files:
        raise TeachError(f"{', '.join(str(p) for p in paths)}: no episode files (*.json) to export")
    written = []
    for source in files:
        edh = episode_to_edh(load_episode(source), domain)
        target = out_dir / f"{edh['instance_id']}.json"
        atomic_write(target, json.dumps(edh, indent=1) + "\n")
        written.append((source, target))
    return written


def episode_to_edh(episode: Episode, domain: DomainSpec, diff: bool = False) -> dict[str, Any]:
    """The EDH instance of an episode (a JSON-ready dict); `diff`: TEACh's `init_state_diff` (the module docstring)."""
    start = episode.world
    initial = world_from_dict(episode.extras["initial_world"], domain.ontology, f"{episode.instance_id}: extras.initial_world") \
        if episode.extras.get("initial_world") else start
    replayed = replay(episode)
    if replayed.failed_actions:
        log.warning("%s: %d of the reference actions failed on replay", episode.instance_id, replayed.failed_actions)
    final = replayed.world
    oids = assign_object_ids([initial, start, final])
    history_pickups = {a.oid for a in episode.driver_action_history if a.action_name == "Pickup" and a.oid}
    future_pickups = {a.oid for a in episode.driver_actions_future if a.action_name == "Pickup" and a.oid}
    at_game_start = teach_records(initial, oids, (), domain.ontology)
    at_start = teach_records(start, oids, history_pickups, domain.ontology)
    at_end = teach_records(final, oids, history_pickups | future_pickups, domain.ontology, include_sliced=False)
    by_oid = {oid: ident for ident, oid in oids.items()}
    game_start = {r["objectId"]: r for r in at_game_start}
    record = _changed if diff else _record
    objects = {r["objectId"]: record(r, start.by_id[by_oid[r["objectId"]]], _counterpart(r["objectId"], game_start))
               for r in at_start}
    if diff:
        objects = {oid: changed for oid, changed in objects.items() if changed}  # TEACh lists only what changed
    changes = state_changes([r for r in at_start if not _sliced_away(r, at_start)], at_end)
    count = count_goal_conditions(goal_components(changes), [r for r in at_start if not _sliced_away(r, at_start)])
    agent = start.agent
    agents = {} if agent.position is None else {"1": {
        "position": dict(zip("xyz", agent.position, strict=False)), "rotation": {"x": 0.0, "y": float(agent.heading), "z": 0.0}}}
    return {
        "instance_id": episode.instance_id,
        "game_id": episode.game_id,
        "dialog_history": [list(turn) for turn in episode.dialog_history],
        "dialog_history_cleaned": [list(turn) for turn in episode.dialog_history],
        "driver_action_history": _actions([a.to_dict() for a in episode.driver_action_history], oids, 0),
        "driver_actions_future": _actions([a.to_dict() for a in episode.driver_actions_future], oids, len(episode.driver_action_history)),
        "init_state_diff": {"agents": agents, "objects": objects},
        "state_changes": {"agents": {}, "objects": changes},
        "expected_init_goal_conditions_total": count.total,
        "expected_init_goal_conditions_satisfied": count.satisfied,
        "danli_subgoals": {"completed": [[s.patient, s.predicate, s.destination] for s in episode.completed_subgoals],
                           "future": [[s.patient, s.predicate, s.destination] for s in episode.future_subgoals]},
        "danli_instance_ids": {oids[i.id]: i.id for i in start.instances if oids[i.id] in objects},
        "danli_task": episode.task.to_dict(),
    }


def state_changes(start: Sequence[Mapping[str, Any]], end: Sequence[Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    """TEACh's `get_state_diff_changes` over its checked properties: what differs at the end from the start.
    An object new at the end (a slice) is compared with the whole it was cut from."""
    before = {r["objectId"]: r for r in start}
    changes: dict[str, dict[str, Any]] = {}
    for record in end:
        old = _counterpart(record["objectId"], before) or {}
        changed = {p: v for p, v in record.items() if p in CHECKED_PROPERTIES and (p not in old or old[p] != v)}
        if changed:
            changes[record["objectId"]] = changed
    return changes


def _record(record: Mapping[str, Any], instance: Instance, before: Mapping[str, Any] | None) -> dict[str, Any]:
    """One object of `init_state_diff`: identity, place and size, and the states that are true or changed
    since the game began (`before`: its record then, or its whole's for a new slice). A state left out is
    false, as the importer reads it."""
    result: dict[str, Any] = {"objectId": record["objectId"], "name": instance.id,
                              "parentReceptacles": record["parentReceptacles"]}
    if before is None or before["objectType"] != instance.class_name:
        result["objectType"] = instance.class_name
    if instance.centroid is not None:
        centre = dict(zip("xyz", instance.centroid, strict=False))
        result["position"] = centre
        result["axisAlignedBoundingBox"] = {"center": centre, **({"size": dict(zip("xyz", instance.size, strict=False))} if instance.size else {})}
    for prop in _RECORD_STATES:
        if prop in record and (is_true(record[prop]) or before is None or before.get(prop) != record[prop]):
            result[prop] = record[prop]
    return result


def _changed(record: Mapping[str, Any], instance: Instance, before: Mapping[str, Any] | None) -> dict[str, Any]:
    """One object of TEACh's `init_state_diff`: what differs from its record when the game began (`_record` for an
    object new since then, a slice); its place and size with its receptacles when it moved."""
    whole = _record(record, instance, before)
    if before is None or before["objectType"] != instance.class_name:
        return whole
    changed = {p: v for p, v in whole.items() if p in _RECORD_STATES and before.get(p) != v}
    if before["parentReceptacles"] != record["parentReceptacles"]:
        changed.update({p: whole[p] for p in ("parentReceptacles", "position", "axisAlignedBoundingBox") if p in whole})
    return changed


def _counterpart(oid: str, records: Mapping[str, Mapping[str, Any]]) -> Mapping[str, Any] | None:
    """The record an object is compared with: its own, or for a slice new since then its whole's (TEACh's rule)."""
    parsed = parse_object_id(oid)
    return records.get(oid) or (records.get(parsed.base) if parsed is not None else None)


def _sliced_away(record: Mapping[str, Any], records: Sequence[Mapping[str, Any]]) -> bool:
    """A whole whose slices exist: AI2-THOR no longer lists it."""
    return bool(record.get("isSliced")) and any(r["objectId"].startswith(record["objectId"] + "|") for r in records)


def _actions(records: list[dict[str, Any]], oids: Mapping[str, str], offset: int) -> list[dict[str, Any]]:
    """Action records as TEACh writes them: ids, the dense index, the objectId, and a time (one second a step)."""
    result = []
    for n, record in enumerate(records):
        name = record["action_name"]
        action = BY_NAME[name]
        result.append({"action_id": action.action_id, "action_idx": ACTION_INDEX[name],
                       "obj_interaction_action": int(is_interaction(name)), "action_name": name,
                       "time_start": float(offset + n), "oid": oids.get(record["oid"]) if record["oid"] else None,
                       "x": record["x"], "y": record["y"]})
    return result
