"""What an instance's recorded world state says about its objects when the instance begins (`init_state_diff`):
each object's class, the receptacles it stands in, whether it is dirty, whether it holds water.

TEACh records a diff (only what changed since the game began), generated segments the whole state: a fact the
record lacks is unknown (None, or no receptacle), and the rules that read these facts (`danli_plan.agent.
next_steps`) do nothing without them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.ontology import Ontology
from danli_plan.teach.edh import is_true, parse_object_id
from danli_plan.teach.goals import BASINS


@dataclass(frozen=True)
class SceneObject:
    """One object of the scene: its class, the classes of the receptacles it stands in (a sink's basin for a
    sink; none when unknown or held), whether it is dirty or filled with water (None when unrecorded), and its
    objectId (empty when unknown)."""

    class_name: str
    inside: tuple[str, ...] = ()
    dirty: bool | None = None
    water: bool | None = None
    oid: str = ""


def scene_objects(instance: Mapping[str, Any], ontology: Ontology) -> tuple[SceneObject, ...]:
    """The objects of an instance's `init_state_diff` whose class the ontology knows, in the record's order
    (none when the instance has no such record)."""
    state = instance.get("init_state_diff")
    records = state.get("objects") if isinstance(state, Mapping) else None
    if not isinstance(records, Mapping):
        return ()
    found: list[SceneObject] = []
    for oid, record in records.items():
        name = _class(oid, record)
        if name is None or not ontology.has_class(name) or not isinstance(record, Mapping):
            continue
        parents = record.get("parentReceptacles")
        inside = tuple(c for p in parents if isinstance(p, str) for c in [_class(p)] if c) if isinstance(parents, list) else ()
        dirty = is_true(record["isDirty"]) if "isDirty" in record else None
        water = (is_true(record["isFilledWithLiquid"]) and not is_true(record.get("simbotIsFilledWithCoffee"))
                 if "isFilledWithLiquid" in record else None)
        found.append(SceneObject(name, inside, dirty, water, oid))
    return tuple(found)


def in_sink(thing: SceneObject, domain: DomainSpec) -> bool:
    """Whether the object stands in a sink or its basin (a cleaning tool of the domain's `isClean`)."""
    return bool(set(domain.predicates["isClean"].tools) & set(thing.inside))


def in_closed(thing: SceneObject, ontology: Ontology) -> bool:
    """Whether the object stands in something that opens (a cabinet, the fridge): it is taken out to be used."""
    return any(ontology.has_class(r) and ontology.affords(r, "openable") for r in thing.inside)


def standing_on(scene: Sequence[SceneObject], name: str, surfaces: Sequence[str], ontology: Ontology) -> bool:
    """Whether an object of the class stands on one of the surfaces, in nothing that opens."""
    return any(t.class_name == name and set(t.inside) & set(surfaces) and not in_closed(t, ontology) for t in scene)


def _class(oid: Any, record: Any = None) -> str | None:
    """An object's class: its record's `objectType`, else the class its objectId names (a sink's basin for a sink)."""
    kind = record.get("objectType") if isinstance(record, Mapping) else None
    if isinstance(kind, str):
        return BASINS.get(kind, kind)
    parsed = parse_object_id(oid) if isinstance(oid, str) else None
    return None if parsed is None else BASINS.get(parsed.class_name, parsed.class_name)
