"""An EDH instance as a scene of the built-in simulator: the imported world state completed where the file
is silent, with a summary of what was inferred and how.

- positions: the record's bounding box or `position`, else the one its objectId encodes;
- sizes: the record's bounding box, else the class's default box (danli_plan.teach.geometry);
- parents: the record's, else the history's last Place, else the nearest compatible receptacle below
  (danli_plan.teach.placement); a pickupable object that fits nothing is reported;
- states: the importer's (the diff, and the opposite of what `state_changes` changes), then what the
  history opened, switched or sliced where the diff does not say;
- the room: a rectangle around every object's box; the agent at its logged pose (or, when that is not
  free floor, on the free cell nearest it).

The world is the scene at `pred_start_idx`: the diff records the state after the history, and the history
fills in what it leaves out. The goal conditions are counted again on the completed world.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.errors import TeachError
from danli_plan.floor_plan import CELL
from danli_plan.ontology import Ontology
from danli_plan.sim.scene import Scene, SceneSpecError, scene_from_world
from danli_plan.teach.edh import is_true, parse_object_id
from danli_plan.teach.geometry import Box, Source, class_boxes, inside, record_box
from danli_plan.teach.goals import GoalCount, count_goal_conditions, teach_records
from danli_plan.teach.history import HistoryEffects, history_effects
from danli_plan.teach.importer import ImportedScene
from danli_plan.teach.pipeline import ReadInstance
from danli_plan.teach.placement import (
    ParentGuess,
    ParentSource,
    Placed,
    children_of,
    infer_parent,
)
from danli_plan.world import Agent, WorldState

ROOM_MARGIN = 0.5
"""Metres of floor around the objects' extent."""
POSE_TOLERANCE = 1.0
"""Metres the logged pose may lie outside the objects' extent before it is called outside the room."""


@dataclass(frozen=True)
class SceneSummary:
    """What was given and what was inferred for one instance, in counts, with the objects that fit nothing."""

    objects: int
    positions: Mapping[str, int]
    """Source -> count: `record` (bounding box), `position`, `object id`."""
    parents: Mapping[str, int]
    """ParentSource -> count, over every instance not held."""
    unplaced: tuple[str, ...]
    """objectIds of pickupable objects that fit no receptacle (left where their id puts them, no parent)."""
    states_from_history: int
    agent: str
    """How the agent's start was found: `logged pose`, `moved Xm to free floor`, `unknown: room centre`."""
    init: GoalCount
    expected_init: tuple[int | None, int | None]
    warnings: tuple[str, ...] = ()

    @property
    def matches_expected(self) -> bool | None:
        if self.expected_init[0] is None:
            return None
        return (self.init.total, self.init.satisfied) == self.expected_init

    def to_dict(self) -> dict[str, Any]:
        return {"objects": self.objects, "positions": dict(self.positions), "parents": dict(self.parents),
                "unplaced": list(self.unplaced), "states_from_history": self.states_from_history, "agent": self.agent,
                "init_goal_conditions": [self.init.total, self.init.satisfied],
                "expected_init_goal_conditions": list(self.expected_init), "matches_expected": self.matches_expected,
                "warnings": list(self.warnings)}


@dataclass(frozen=True)
class EdhScene:
    """A runnable scene for an EDH instance; `read.scene` holds the completed world and the objectIds."""

    read: ReadInstance
    scene: Scene
    summary: SceneSummary

    @property
    def object_ids(self) -> Mapping[str, str]:
        """Instance id -> TEACh objectId."""
        return self.read.scene.object_ids


def build_scene(read: ReadInstance, domain: DomainSpec) -> EdhScene:
    """Complete the imported world of `read` and lay it out as a simulator scene (module docstring)."""
    edh, imported = read.edh, read.scene
    if not imported.world.instances:
        raise TeachError(f"{edh.source}: init_state_diff.objects: no objects; a scene needs the objects of the instance")
    warnings: list[str] = []
    oids = dict(imported.object_ids)
    effects = history_effects(edh, imported.by_object_id)
    warnings += [f"driver_action_history[{n}]: {name} on {oid}, which is not an object of the instance; ignored"
                 for n, name, oid in effects.missing]
    boxes, sources = _boxes(imported, edh.objects, domain)
    holding = _holding(imported, effects, edh.objects, warnings)
    parents, parent_sources = _parents(imported, boxes, effects, holding, domain, edh.objects)
    states, from_history = _states(imported, effects, edh.objects, domain.ontology, warnings)
    boxes = _inside_parents(boxes, parents, parent_sources, imported, domain.ontology.placement.holds_inside)
    instances = tuple(replace(i, parents=_parent_tuple(parents.get(i.id)), centroid=boxes[i.id].centre,
                              size=boxes[i.id].size, states=states[i.id]) for i in imported.world.instances)
    unplaced = tuple(oids[i] for i, how in parent_sources.items() if how is ParentSource.NONE)
    if unplaced:
        shown = ", ".join(unplaced[:4]) + (" ..." if len(unplaced) > 4 else "")
        warnings.append(f"{len(unplaced)} objects fit no receptacle and keep no parent: {shown}")
    world = WorldState(instances, Agent(imported.world.agent.position, imported.world.agent.heading, holding), imported.world.domain)
    world, agent_note = _place_agent(world, boxes, edh.source, warnings)
    try:
        scene = scene_from_world(world, edh.instance_id, ROOM_MARGIN)
    except SceneSpecError as error:
        raise TeachError(f"{edh.source}: init_state_diff.objects: {error}") from None
    agent_note = _agent_moved(world, scene, agent_note)
    picked = imported.picked_up | frozenset(imported.by_object_id[o] for o in effects.picked)
    completed = ImportedScene(scene.world, imported.object_ids, picked, imported.notes)
    count = count_goal_conditions(read.components, teach_records(scene.world, oids, picked, domain.ontology))
    summary = SceneSummary(
        objects=len(instances), positions=dict(Counter(s.value for s in sources.values())),
        parents={s.value: n for s in ParentSource if (n := sum(1 for v in parent_sources.values() if v is s))},
        unplaced=unplaced, states_from_history=from_history, agent=agent_note, init=count,
        expected_init=(edh.expected_init_total, edh.expected_init_satisfied), warnings=tuple(warnings))
    return EdhScene(replace(read, scene=completed, start=count), scene, summary)


def _boxes(imported: ImportedScene, records: Mapping[str, Mapping[str, Any]], domain: DomainSpec) -> tuple[dict[str, Box], dict[str, Source]]:
    defaults = class_boxes(domain)
    boxes: dict[str, Box] = {}
    sources: dict[str, Source] = {}
    for instance in imported.world.instances:
        oid = imported.object_ids[instance.id]
        parsed = parse_object_id(oid)
        encoded = parsed.position if parsed is not None else instance.centroid or (0.0, 0.0, 0.0)
        boxes[instance.id], sources[instance.id] = record_box(records.get(oid, {}), encoded, defaults[instance.class_name])
    return boxes, sources


def _inside_parents(boxes: Mapping[str, Box], parents: Mapping[str, str | None], sources: Mapping[str, ParentSource],
                    imported: ImportedScene, inside_classes: frozenset[str]) -> dict[str, Box]:
    """Objects put inside a container by inference moved into its box, so that they hide behind its door."""
    classes = {i.id: i.class_name for i in imported.world.instances}
    moved = dict(boxes)
    for ident, parent in parents.items():
        if parent is None or sources.get(ident) not in (ParentSource.FOOTPRINT, ParentSource.CONTAINER) or classes[parent] not in inside_classes:
            continue
        moved[ident] = inside(boxes[ident], boxes[parent])
    return moved


def _holding(imported: ImportedScene, effects: HistoryEffects, records: Mapping[str, Mapping[str, Any]], warnings: list[str]) -> str | None:
    """The record's held object, else the one the history ends holding (when its record does not deny it)."""
    holding = imported.world.agent.holding
    if holding is None and effects.held is not None:
        if "isPickedUp" in records.get(effects.held, {}):
            warnings.append(f"the history ends holding {effects.held}, whose record says it is not held; not held")
        else:
            holding = imported.by_object_id[effects.held]
    return holding


def _parents(imported: ImportedScene, boxes: Mapping[str, Box], effects: HistoryEffects, holding: str | None,
             domain: DomainSpec, records: Mapping[str, Mapping[str, Any]]) -> tuple[dict[str, str | None], dict[str, ParentSource]]:
    ontology = domain.ontology
    by_oid = imported.by_object_id
    parents: dict[str, str | None] = {}
    sources: dict[str, ParentSource] = {}
    for instance in imported.world.instances:
        oid = imported.object_ids[instance.id]
        if instance.id == holding:
            continue
        parsed = parse_object_id(oid)
        if instance.parents:
            parents[instance.id], sources[instance.id] = instance.parents[0], ParentSource.GIVEN
        elif parsed is not None and parsed.is_part and domain.whole_of(instance.class_name) is None and parsed.base in by_oid:
            parents[instance.id], sources[instance.id] = by_oid[parsed.base], ParentSource.PART
        elif oid in effects.placed and "parentReceptacles" not in records.get(oid, {}):
            parents[instance.id], sources[instance.id] = by_oid[effects.placed[oid]], ParentSource.HISTORY
    receptacles = [Placed(i.id, i.class_name, boxes[i.id]) for i in imported.world.instances
                   if ontology.affords(i.class_name, "receptacle") and i.id != holding]
    for instance in imported.world.instances:
        if instance.id == holding or instance.id in sources:
            continue
        if not ontology.affords(instance.class_name, "pickupable"):
            continue
        guess: ParentGuess = infer_parent(Placed(instance.id, instance.class_name, boxes[instance.id]), receptacles, ontology,
                                          ontology.placement.holds_inside, children_of(parents, instance.id))
        parents[instance.id], sources[instance.id] = guess.parent, guess.source
    return parents, sources


def _states(imported: ImportedScene, effects: HistoryEffects, records: Mapping[str, Mapping[str, Any]],
            ontology: Ontology, warnings: list[str]) -> tuple[dict[str, dict[str, bool]], int]:
    """The importer's states, with the history's effects where the record does not give the state."""
    states = {i.id: {**ontology.default_states(i.class_name), **i.states} for i in imported.world.instances}
    added = 0
    for oid, changes in effects.states.items():
        ident = imported.by_object_id[oid]
        for name, value in changes.items():
            record = records.get(oid, {})
            if name in record:
                if is_true(record[name]) != value:
                    warnings.append(f"{oid}: the history leaves {name} {value}, the record says {record[name]}; the record wins")
                continue
            if states[ident].get(name) != value:
                states[ident][name] = value
                added += 1
    return states, added


def _place_agent(world: WorldState, boxes: Mapping[str, Box], source: str, warnings: list[str]) -> tuple[WorldState, str]:
    """The logged pose, checked against the room the objects span; a pose far outside it is dropped."""
    position = world.agent.position
    if position is None:
        warnings.append("agent pose unknown (no driver pose in interactions): starts on the free cell nearest the room's centre")
        return world, "unknown: room centre"
    lo = [min(b.lo[k] for b in boxes.values()) for k in (0, 2)]
    hi = [max(b.hi[k] for b in boxes.values()) for k in (0, 2)]
    outside = max(lo[0] - position[0], position[0] - hi[0], lo[1] - position[2], position[2] - hi[1])
    if outside > POSE_TOLERANCE:
        inside = (min(max(position[0], lo[0]), hi[0]), position[1], min(max(position[2], lo[1]), hi[1]))
        warnings.append(f"interactions: the driver's logged pose ({position[0]:.2f}, {position[2]:.2f}) lies {outside:.2f} m outside "
                        "the room the objects span; the agent starts at the nearest point inside")
        return replace(world, agent=replace(world.agent, position=inside)), "outside the room: moved inside"
    return world, "logged pose"


def _agent_moved(world: WorldState, scene: Scene, note: str) -> str:
    before, after = world.agent.position, scene.world.agent.position
    if before is None or after is None or note != "logged pose":
        return note
    moved = math.dist((before[0], before[2]), (after[0], after[2]))
    return note if moved < CELL / 2 else f"moved {moved:.2f} m to free floor"


def _parent_tuple(parent: str | None) -> tuple[str, ...]:
    return (parent,) if parent else ()
