"""Goal conditions of an EDH instance, built from `state_changes` and counted exactly as TEACh counts them.

After TEACh's `create_task_thor_from_state_diff` and `Task_THOR.check_component_n_instances` (TEACh, MIT-0):
each changed property of each object gives a component `(objectType, property, value)`; objects with the same
key add to its count. Some properties stand in for others (`prop_overrides`): a record that changes
`simbotIsCooked` is not also checked for `isCooked`. A component needs `count` objects of its type with the
property at the value; it is worth (number of conditions) x count goal conditions, where the conditions are
`objectType` and the property. Objects that match the type but not the property earn the conditions they
meet, the best ones first. The objects checked are TEACh's records (`teach_records` makes them from a world
state), so an episode in the built-in simulator is scored as TEACh would score it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from danli_plan.metrics import EpisodeScore
from danli_plan.ontology import Ontology
from danli_plan.teach.edh import assign_object_ids, parse_object_id
from danli_plan.world import WorldState, ancestors

CHECKED_PROPERTIES = frozenset({
    "isToggled", "isBroken", "isFilledWithLiquid", "isDirty", "isUsedUp", "isCooked", "isOpen", "isPickedUp",
    "objectType", "simbotLastParentReceptacle", "simbotIsCooked", "simbotIsFilledWithWater", "simbotIsBoiled",
    "simbotIsFilledWithCoffee", "simbotPickedUp",
})
PROPERTY_OVERRIDES: Mapping[str, tuple[str, ...]] = {
    "simbotPickedUp": ("isPickedUp",),
    "simbotIsCooked": ("isCooked",),
    "simbotIsFilledWithWater": ("isFilledWithLiquid",),
    "simbotIsFilledWithCoffee": ("isFilledWithLiquid",),
    "simbotIsBoiled": ("isCooked", "simbotIsCooked"),
}
AI2THOR_STATES = ("isToggled", "isBroken", "isFilledWithLiquid", "isDirty", "isUsedUp", "isCooked", "isOpen",
                  "isPickedUp", "isSliced")
"""Properties every AI2-THOR object record carries (false when the object cannot have them)."""

Record = Mapping[str, Any]
TWINS: Mapping[str, str] = {"Sink": "SinkBasin", "SinkBasin": "Sink", "Bathtub": "BathtubBasin", "BathtubBasin": "Bathtub"}
"""TEACh's `check_object_type`: a sink and its basin (and a bathtub and its basin) stand for each other."""
BASINS: Mapping[str, str] = {"Sink": "SinkBasin", "Bathtub": "BathtubBasin"}
"""The part of a fixture that holds what is put in it."""


@dataclass(frozen=True)
class GoalComponent:
    """`count` objects of `object_type` with `prop` at `value` (for `simbotLastParentReceptacle`, the value
    names a receptacle whose class must match)."""

    object_type: str
    prop: str
    value: Any
    count: int = 1

    @property
    def conditions(self) -> dict[str, Any]:
        wanted = self.value.split("|")[0] if self.prop == "simbotLastParentReceptacle" and isinstance(self.value, str) else self.value
        return {"objectType": self.object_type, self.prop: wanted}


@dataclass(frozen=True)
class GoalCount:
    """Goal conditions in all and those met, and whether every component is met."""

    total: int
    satisfied: int
    success: bool


def goal_components(state_changes: Mapping[str, Record]) -> tuple[GoalComponent, ...]:
    """The components of the task TEACh builds from an instance's `state_changes`, in TEACh's order."""
    counts: dict[tuple[str, str, str], int] = {}
    values: dict[tuple[str, str, str], tuple[str, str, Any]] = {}
    for oid, changes in state_changes.items():
        parsed = parse_object_id(oid)
        object_type = parsed.class_name if parsed else oid.split("|")[0]
        overridden = {p for prop in changes if prop in PROPERTY_OVERRIDES for p in PROPERTY_OVERRIDES[prop]}
        for prop in sorted(set(changes) & CHECKED_PROPERTIES - overridden):
            key = (object_type, prop, repr(changes[prop]))
            counts[key] = counts.get(key, 0) + 1
            values[key] = (object_type, prop, changes[prop])
    return tuple(GoalComponent(*values[key], count=counts[key]) for key in counts)


def count_goal_conditions(components: Iterable[GoalComponent], records: list[Record]) -> GoalCount:
    """TEACh's `check_episode_progress` for the components of an EDH task, over TEACh object records."""
    counts = component_counts(components, records)
    return GoalCount(sum(c.total for _, c in counts), sum(c.satisfied for _, c in counts), all(c.success for _, c in counts))


def component_counts(components: Iterable[GoalComponent], records: list[Record]) -> list[tuple[GoalComponent, GoalCount]]:
    """Each component with its own count: its goal conditions in all, those met, and whether it is met."""
    by_id = {r["objectId"]: r for r in records}
    return [(component, GoalCount(*_check_component(component, records, by_id))) for component in components]


def _check_component(component: GoalComponent, records: list[Record], by_id: Mapping[str, Record]) -> tuple[int, int, bool]:
    conditions = component.conditions
    wanted_type = conditions["objectType"]
    needed = to_check = component.count
    met: list[Record] = []
    candidates: list[int] = []
    for record in records:
        sats = {prop: _satisfies(record, prop, value, by_id) for prop, value in conditions.items()}
        if all(sats.values()):
            met.append(record)
            continue
        if len(met) >= needed:
            continue
        base_type = wanted_type.replace("Sliced", "") if "Sliced" in wanted_type else wanted_type.replace("Cracked", "")
        if sats["objectType"] or (("Sliced" in wanted_type or "Cracked" in wanted_type) and record.get("objectType") == base_type):
            others = [v for prop, v in sats.items() if prop != "objectType"]
            if all(others) and "Sliced" in wanted_type:
                to_check = 1  # one whole object can still become all the slices needed (TEACh's rule)
            candidates.append(sum(sats.values()))
    candidates.sort(reverse=True)
    per_object = len(conditions)
    missing = max(0, to_check - len(met))
    earned = per_object * min(needed, len(met)) + sum(candidates[:min(len(candidates), missing)])
    return per_object * needed, earned, len(met) >= needed


def _satisfies(record: Record, prop: str, value: Any, by_id: Mapping[str, Record]) -> bool:
    if prop not in record:
        return False
    if prop == "objectType":
        return _same_type(record["objectType"], value)
    if prop == "simbotLastParentReceptacle" and value is not None:
        parent = by_id.get(record[prop]) if isinstance(record[prop], str) else None
        return parent is not None and (_same_type(parent["objectType"], value) or value in parent.get("simbotObjectClass", ()))
    if type(value) is int and value in (0, 1):
        return bool(record[prop]) == bool(value)
    if isinstance(record[prop], list):
        return value in record[prop]
    return bool(value == record[prop])


def _same_type(found: str, wanted: str) -> bool:
    """TEACh's `check_object_type`: a sink and its basin (and a bathtub and its basin) stand for each other."""
    return found == wanted or TWINS.get(found) == wanted


def teach_records(world: WorldState, object_ids: Mapping[str, str] | None, picked_up: Iterable[str], ontology: Ontology,
                  include_sliced: bool = True) -> list[Record]:
    """TEACh's object records for a world state: AI2-THOR's states, and TEACh's own `simbot*` properties.

    `picked_up` names the instances picked up at some time (slices of such a whole inherit it, as TEACh
    copies a whole's properties to its slices); TEACh gives those `simbotPickedUp` and
    `simbotLastParentReceptacle` (their direct parent, or null when held); a slice has the latter from the
    moment it is cut (TEACh gives it the parent of the whole it was cut from). Wholes that were sliced stay, with
    `isSliced` (TEACh's `state_changes` name a whole's last parent after it was cut), unless not
    `include_sliced` (the export's final state, whose changes it writes for the slices). Instances `object_ids` lacks (all of them without
it, or slices cut since) get ids made from positions and their whole's id.
    """
    oids = assign_object_ids([world], object_ids)
    by_oid = {oid: ident for ident, oid in oids.items()}
    ever = set(picked_up)
    records: list[Record] = []
    for instance in world.instances:
        oid = oids[instance.id]
        parsed = parse_object_id(oid)
        if not include_sliced and instance.state("isSliced") and any(o.startswith(oid + "|") for o in oids.values()):
            continue
        record: dict[str, Any] = {"objectId": oid, "objectType": instance.class_name,
                                  "simbotObjectClass": _object_classes(instance.class_name, ontology)}
        record.update({name: instance.state(name) for name in AI2THOR_STATES})
        record["isPickedUp"] = world.agent.holding == instance.id
        record["parentReceptacles"] = _ancestors(instance.id, world, oids) or None
        if instance.state("isCooked"):
            record["simbotIsCooked"] = True
        if instance.state("simbotIsBoiled"):
            record["simbotIsBoiled"] = True
        if instance.state("simbotIsFilledWithWater"):
            record.update(simbotIsFilledWithWater=1, simbotIsFilledWithCoffee=False)
        if instance.state("simbotIsFilledWithCoffee"):
            record.update(simbotIsFilledWithCoffee=True)
        whole = by_oid.get(parsed.base) if parsed is not None else None
        if instance.id in ever or whole in ever or record["isPickedUp"]:
            record["simbotPickedUp"] = 1
            record["simbotLastParentReceptacle"] = oids[instance.parents[0]] if instance.parents else None
        elif whole is not None and whole != instance.id and instance.parents:
            record["simbotLastParentReceptacle"] = oids[instance.parents[0]]  # TEACh gives a new slice its whole's parent
        records.append(record)
    return records


def _ancestors(ident: str, world: WorldState, oids: Mapping[str, str]) -> list[str]:
    """AI2-THOR's `parentReceptacles`: every receptacle around the instance, the innermost first."""
    return [oids[parent] for parent in ancestors(ident, lambda i: world.by_id[i].parents[:1])]


def _object_classes(class_name: str, ontology: Ontology) -> list[str]:
    """TEACh's `simbotObjectClass`: the class, its sink/basin twin, and its semantic classes."""
    classes = [class_name, *([TWINS[class_name]] if class_name in TWINS else [])]
    return classes + list(ontology.classes[class_name].semantic_classes if class_name in ontology.classes else ())


def episode_score(components: tuple[GoalComponent, ...], start: list[Record], end: list[Record],
                  reference_length: int, agent_length: int) -> EpisodeScore:
    """TEACh's metrics of one episode: goal conditions at the start and the end, and the path lengths."""
    before, after = count_goal_conditions(components, start), count_goal_conditions(components, end)
    return EpisodeScore(after.success, before.total, before.satisfied, after.total, after.satisfied, reference_length, agent_length)
