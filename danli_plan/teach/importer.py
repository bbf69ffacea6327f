"""Import an EDH instance as a world state: AI2-THOR objects become `Class_n` instances, the mapping is kept.

What a record gives is used (class, states, parents, position and size from the bounding box, held object);
what it does not give is taken from the objectId (class and the scene position, which is where an object
that never moved still is) and listed in `notes`: `init_state_diff` is a diff, so most objects carry no
states or parents, and objects that nothing changed may be missing altogether.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.errors import TeachError
from danli_plan.teach.actions import BY_ID
from danli_plan.teach.edh import EdhInstance, ObjectId, Vector, is_true, parse_object_id
from danli_plan.world import Agent, Instance, WorldState

STATE_FIELDS = ("isToggled", "isBroken", "isFilledWithLiquid", "isDirty", "isUsedUp", "isCooked", "isOpen", "isSliced",
                "simbotIsBoiled", "simbotIsFilledWithWater", "simbotIsFilledWithCoffee")
"""Record fields that are states of the world model under the same name (TEACh writes 1/0 or true/false)."""
CHANGING_STATES = ("isToggled", "isBroken", "isFilledWithLiquid", "isDirty", "isUsedUp", "isCooked", "isOpen", "isSliced")
"""AI2-THOR states every object has: when `state_changes` gives one a new value, the start had the other one."""


@dataclass(frozen=True)
class ImportedScene:
    """A world state made from an EDH instance, the objectId of every instance, and what was approximated."""

    world: WorldState
    object_ids: Mapping[str, str]
    """Instance id -> AI2-THOR objectId."""
    picked_up: frozenset[str]
    """Instances TEACh marks `simbotPickedUp` (picked up at some time before the instance starts)."""
    notes: tuple[str, ...]

    def instance_of(self, oid: str) -> str | None:
        return self.by_object_id.get(oid)

    @property
    def by_object_id(self) -> dict[str, str]:
        return {oid: ident for ident, oid in self.object_ids.items()}


def import_edh(edh: EdhInstance, domain: DomainSpec) -> ImportedScene:
    """The world state at the start of the instance (after the history)."""
    ontology = domain.ontology
    notes: list[str] = list(edh.skipped)
    records = dict(edh.objects)
    classes = dict(edh.classes)
    added = _referenced_scene_objects(edh, records, classes, domain)
    if added:
        notes.append(f"{len(added)} objects named by state_changes, parents or actions are missing from init_state_diff "
                     f"(it is a diff); imported from their objectIds: {', '.join(sorted(added)[:6])}{' ...' if len(added) > 6 else ''}")
    ids = _instance_ids(edh, records, classes)
    by_oid = {oid: ident for ident, oid in ids.items()}
    bare = [oid for oid, r in records.items() if not set(r) - {"distance", "visible", "obstructed", "temperature"}]
    if bare:
        notes.append(f"{len(bare)} of {len(records)} objects are listed without changed properties: class and position "
                     "come from the objectId, states are assumed false (AI2-THOR's defaults) and parents unknown")
    holding: str | None = None
    instances = []
    parent_notes: list[str] = []
    inferred = 0
    for oid, record in records.items():
        ident = by_oid[oid]
        class_name = classes[oid]
        if is_true(record.get("isPickedUp")):
            if holding is None and ontology.affords(class_name, "pickupable"):
                holding = ident
            else:
                notes.append(f"{oid}: marked isPickedUp but the agent already holds {holding}; imported as not held")
        parents = () if holding == ident else _parents(oid, record, by_oid, parent_notes)
        states = _states(record, class_name, domain)
        for name, value in edh.state_changes.get(oid, {}).items():
            if name in CHANGING_STATES and name not in states and isinstance(value, bool):
                states[name] = not value
                inferred += 1
        instances.append(Instance(
            id=ident, class_name=class_name, states=states, parents=parents,
            centroid=_centroid(oid, record), size=_size(record)))
    if inferred:
        notes.append(f"{inferred} states taken as the opposite of their value in state_changes (they change later in the session)")
    notes.extend(parent_notes)
    instances = _break_cycles(instances, notes)
    unsized = sum(1 for i in instances if i.size is None)
    if unsized:
        notes.append(f"{unsized} objects have no bounding box in the instance: size unknown")
    position, heading = agent_pose(edh)
    if position is None:
        notes.append("agent pose unknown: the instance records no driver pose")
    picked = _picked_up(edh, records, by_oid)
    world = WorldState(tuple(sorted(instances, key=lambda i: _natural(i.id))), Agent(position, heading, holding), domain.name)
    return ImportedScene(world, {i: ids[i] for i in sorted(ids, key=_natural)}, picked, tuple(notes))


def agent_pose(edh: EdhInstance) -> tuple[Vector | None, float]:
    """The driver's position and heading when the instance starts: `init_state_diff.agents["1"]` when it is
    given (exported episodes), else the poses TEACh logs in `interactions`.

    TEACh's pose is (z, -x, y, roll, pitch, yaw) in AI2-THOR's axes, yaw = -(AI2-THOR's rotation y); the
    heading returned is AI2-THOR's rotation y (0 faces +z, 90 faces +x). Without a pose before the start,
    the first motion after it is undone.
    """
    given = edh.agents.get("1")
    if given is not None and given.get("position") is not None:
        position = given["position"]
        return (float(position["x"]), float(position["y"]), float(position["z"])), float((given.get("rotation") or {}).get("y", 0.0)) % 360
    start = edh.pred_start_idx if edh.pred_start_idx is not None else len(edh.interactions)
    logged = [(n, i) for n, i in enumerate(edh.interactions) if i.get("agent_id") == 1 and i.get("pose") is not None]
    before = [i for n, i in logged if n < start]
    if before:
        return _from_teach_pose(before[-1]["pose"])
    after = [i for n, i in logged if n >= start]
    if not after:
        return None, 0.0
    first = after[0]
    delta = BY_ID.get(first.get("action_id", -1))
    pose = list(first["pose"])
    if first.get("success", 1) and delta is not None and len(delta.pose_delta) == 6:
        forward, left, up, _, pitch, yaw = delta.pose_delta
        pose[5] -= yaw
        pose[4] -= pitch
        theta = math.radians(pose[5])
        pose[0] -= forward * math.cos(theta) - left * math.sin(theta)
        pose[1] -= forward * math.sin(theta) + left * math.cos(theta)
        pose[2] -= up
    return _from_teach_pose(pose)


def _from_teach_pose(pose: list[float]) -> tuple[Vector, float]:
    return (-pose[1], pose[2], pose[0]), round(-pose[5]) % 360


def _picked_up(edh: EdhInstance, records: Mapping[str, Any], by_oid: Mapping[str, str]) -> frozenset[str]:
    """Instances TEACh marks `simbotPickedUp`: so marked in their record, picked up in the history, or sliced
    from an object that was (slices inherit the whole's TEACh properties, which the diff does not repeat)."""
    wholes = {oid for oid, r in records.items() if is_true(r.get("simbotPickedUp"))}
    wholes.update(a.oid for a in edh.history if a.name == "Pickup" and a.oid)
    picked = set()
    for oid in records:
        parsed = parse_object_id(oid)
        if oid in wholes or (parsed is not None and parsed.base in wholes):
            picked.add(by_oid[oid])
    return frozenset(picked)


def _referenced_scene_objects(edh: EdhInstance, records: dict[str, Any], classes: dict[str, str], domain: DomainSpec) -> list[str]:
    """Scene objects that the instance names but `init_state_diff` leaves out; added with empty records.
    Slices that do not exist yet at the start (their whole object is not sliced) are not added."""
    named: list[str] = []
    for record in [*edh.objects.values(), *edh.state_changes.values()]:
        named.extend(p for p in record.get("parentReceptacles") or () if isinstance(p, str))
        if isinstance(record.get("simbotLastParentReceptacle"), str):
            named.append(record["simbotLastParentReceptacle"])
    named.extend(edh.state_changes)
    named.extend(a.oid for a in (*edh.history, *edh.future) if a.oid)
    added = []
    for oid in named:
        parsed = parse_object_id(oid)
        if parsed is None or oid in records or not domain.ontology.has_class(parsed.class_name):
            continue
        if parsed.is_part and domain.whole_of(parsed.class_name) is not None:
            continue
        records[oid] = {}
        classes[oid] = parsed.class_name
        added.append(oid)
    return added


def _instance_ids(edh: EdhInstance, records: Mapping[str, Any], classes: Mapping[str, str]) -> dict[str, str]:
    """Instance id -> objectId: the ids an exported episode recorded, else `Class_n` numbered per class in
    objectId order (so every instance of one game numbers its objects alike)."""
    given = dict(edh.danli_instance_ids or {})
    ids: dict[str, str] = {}
    for oid, ident in given.items():
        if not ident.startswith(classes[oid] + "_") or ident in ids:
            raise TeachError(f'{edh.source}: danli_instance_ids["{oid}"]: expected a unique id `{classes[oid]}_<n>`, found `{ident}`')
        ids[ident] = oid
    counters: dict[str, int] = {}
    for oid in sorted((o for o in records if o not in given), key=_natural):
        class_name = classes[oid]
        while f"{class_name}_{counters.get(class_name, 0)}" in ids:
            counters[class_name] = counters.get(class_name, 0) + 1
        ids[f"{class_name}_{counters.get(class_name, 0)}"] = oid
        counters[class_name] = counters.get(class_name, 0) + 1
    return ids


def _states(record: Mapping[str, Any], class_name: str, domain: DomainSpec) -> dict[str, bool]:
    states = {name: is_true(record[name]) for name in STATE_FIELDS if name in record and name in domain.ontology.states}
    if "isCooked" not in states and "simbotIsCooked" in record:
        states["isCooked"] = is_true(record["simbotIsCooked"])
    if record.get("sliceable") is False and "isSliced" not in states and class_name in domain.slices:
        states["isSliced"] = True  # a bread heel: the class of a whole loaf, but it cannot be sliced again
    return states


def _parents(oid: str, record: Mapping[str, Any], by_oid: Mapping[str, str], notes: list[str]) -> tuple[str, ...]:
    """The receptacle directly holding the object: `simbotLastParentReceptacle` when it is among AI2-THOR's
    `parentReceptacles` (which lists every receptacle around it), else the innermost of those that is not the floor."""
    listed = [p for p in record.get("parentReceptacles") or () if isinstance(p, str) and p != oid]
    last = record.get("simbotLastParentReceptacle")
    if isinstance(last, str) and last != oid and (last in listed or "parentReceptacles" not in record):
        listed = [last]
    known = [p for p in listed if p in by_oid]
    for p in listed:
        if p not in by_oid:
            notes.append(f"{oid}: parent {p} is not an object of the instance; left out")
    inner = [p for p in known if not p.startswith("Floor|")] or known
    return (by_oid[inner[0]],) if inner else ()


def _break_cycles(instances: list[Instance], notes: list[str]) -> list[Instance]:
    """Drop a parent link that would put an instance inside itself (TEACh's records have a few)."""
    parents = {i.id: i.parents for i in instances}
    result = []
    for instance in instances:
        seen, frontier = set(), list(instance.parents)
        while frontier:
            current = frontier.pop()
            if current == instance.id:
                notes.append(f"{instance.id}: parent {instance.parents[0]} would put it inside itself; left out")
                parents[instance.id] = ()
                instance = Instance(instance.id, instance.class_name, instance.observed, instance.states, (), instance.centroid, instance.size)
                break
            if current not in seen:
                seen.add(current)
                frontier.extend(parents.get(current, ()))
        result.append(instance)
    return result


def _centroid(oid: str, record: Mapping[str, Any]) -> Vector:
    box = record.get("axisAlignedBoundingBox")
    for point in (box.get("center") if isinstance(box, dict) else None, record.get("position")):
        if isinstance(point, dict) and all(isinstance(point.get(k), (int, float)) for k in "xyz"):
            return (float(point["x"]), float(point["y"]), float(point["z"]))
    parsed = parse_object_id(oid)
    assert isinstance(parsed, ObjectId)
    return parsed.position


def _size(record: Mapping[str, Any]) -> Vector | None:
    box = record.get("axisAlignedBoundingBox")
    size = box.get("size") if isinstance(box, dict) else None
    if isinstance(size, dict) and all(isinstance(size.get(k), (int, float)) for k in "xyz"):
        return (float(size["x"]), float(size["y"]), float(size["z"]))
    return None



def _natural(text: str) -> list[Any]:
    """Sort key that puts `Mug_2` before `Mug_10`."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]
