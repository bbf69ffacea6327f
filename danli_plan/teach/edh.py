"""EDH instances (TEACh's Execution from Dialog History): reading, validation and AI2-THOR object ids.

An instance holds the dialog so far, the driver's actions so far and the reference future actions,
`init_state_diff` (the objects that changed between the game's start and the instance's start, a diff) and
`state_changes` (what the rest of the session changed: the instance's goal). Validation names the file and
the field of the first problem (`x.json: driver_action_history[3].action_name: unknown TEACh action ...`).
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from danli_plan.errors import TeachError, did_you_mean
from danli_plan.files import read_json
from danli_plan.ontology import Ontology
from danli_plan.teach.actions import BY_NAME
from danli_plan.world import Instance, WorldState

REQUIRED_KEYS = ("instance_id", "dialog_history", "driver_action_history", "driver_actions_future",
                 "init_state_diff", "state_changes")
_COORD = r"[+-]?\d+(?:\.\d+)?"
_OBJECT_ID = re.compile(rf"^([A-Za-z]+)\|({_COORD})\|({_COORD})\|({_COORD})(?:\|([A-Za-z]+)(?:_(\d+))?)?$")

Vector = tuple[float, float, float]


@dataclass(frozen=True)
class ObjectId:
    """An AI2-THOR objectId split up: `Tomato|+00.51|+00.98|+00.68|TomatoSliced_6` is a TomatoSliced made from
    the tomato whose scene position is (0.51, 0.98, 0.68)."""

    text: str
    class_name: str
    position: Vector
    base: str
    """The id of the scene object it comes from (itself unless it is a slice, a cracked egg or a sink basin)."""

    @property
    def is_part(self) -> bool:
        return self.base != self.text


def parse_object_id(text: str) -> ObjectId | None:
    """The parts of an objectId, or None when `text` is not one. The class follows TEACh's
    `get_obj_type_from_oid`: the first part, or for a five-part id the last part before its `_n`."""
    match = _OBJECT_ID.match(text)
    if match is None:
        return None
    head, x, y, z, suffix, _ = match.groups()
    base = "|".join(text.split("|")[:4])
    return ObjectId(text, suffix or head, (float(x), float(y), float(z)), base)


def format_object_id(class_name: str, position: Vector, part: str | None = None) -> str:
    """`Mug|+01.00|+00.90|-01.20`, with `|TomatoSliced_3` appended for a part of a scene object."""
    text = "|".join([class_name, *(f"{v:+06.2f}" for v in position)])
    return f"{text}|{part}" if part else text


@dataclass(frozen=True)
class ActionRecord:
    """One driver action of an EDH instance: a TEACh action name, and for interactions the object and the point."""

    name: str
    oid: str | None = None
    x: float | None = None
    y: float | None = None
    time: float | None = None


@dataclass(frozen=True)
class EdhInstance:
    """A validated EDH instance. `objects` and `state_changes` keep TEACh's records as they are."""

    source: str
    instance_id: str
    game_id: str
    dialog: tuple[tuple[str, str], ...]
    history: tuple[ActionRecord, ...]
    future: tuple[ActionRecord, ...]
    objects: Mapping[str, Mapping[str, Any]]
    state_changes: Mapping[str, Mapping[str, Any]]
    classes: Mapping[str, str]
    """objectId -> class, for every object of `objects` and `state_changes` whose class the ontology knows."""
    agents: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    """`init_state_diff.agents`: agent index -> AI2-THOR agent record (empty in the public EDH files)."""
    interactions: tuple[Mapping[str, Any], ...] = ()
    pred_start_idx: int | None = None
    expected_init_total: int | None = None
    expected_init_satisfied: int | None = None
    danli_subgoals: Mapping[str, Any] | None = None
    danli_instance_ids: Mapping[str, str] | None = None
    skipped: tuple[str, ...] = ()
    """One line per object left out because its class is unknown (with `skip_unknown`)."""
    data: Mapping[str, Any] = field(default_factory=dict, repr=False)


def load_edh(path: Path, ontology: Ontology, skip_unknown: bool = False) -> EdhInstance:
    """Read and validate an EDH instance file; the first problem is a TeachError naming the file and field."""
    return edh_from_dict(read_json(path, TeachError, "EDH instance"), ontology, str(path), skip_unknown)


def edh_from_dict(data: Any, ontology: Ontology, source: str = "<edh>", skip_unknown: bool = False) -> EdhInstance:
    """Validate parsed JSON as an EDH instance. With `skip_unknown`, objects of classes the ontology does not
    know are left out and listed in `skipped` instead of failing."""
    check = _Checker(source, ontology, skip_unknown)
    if not isinstance(data, dict):
        raise check.fail("$", f"not an EDH instance: expected a JSON object with {', '.join(f'`{k}`' for k in REQUIRED_KEYS)}, "
                              f"found {type(data).__name__}")
    if data.get("format") == "danli-episode":
        raise check.fail("format", "this is a danli episode, not an EDH instance; write it in the EDH layout with `danli teach export`")
    missing = [k for k in REQUIRED_KEYS if k not in data]
    if len(missing) == len(REQUIRED_KEYS):
        shown = ", ".join(f"`{k}`" for k in list(data)[:5]) or "none"
        raise check.fail("$", f"not an EDH instance: none of the keys {', '.join(f'`{k}`' for k in REQUIRED_KEYS)}; found keys {shown}")
    if missing:
        raise check.fail(missing[0], f"missing key; an EDH instance needs {', '.join(f'`{k}`' for k in REQUIRED_KEYS)}")
    instance_id = check.typed(data["instance_id"], str, "instance_id", "a string such as `0a7f.edh3`")
    objects = check.state_objects(data["init_state_diff"], "init_state_diff")
    changes = check.state_objects(data["state_changes"], "state_changes")
    return EdhInstance(
        source=source,
        instance_id=instance_id,
        game_id=check.typed(data.get("game_id", instance_id.split(".")[0]), str, "game_id", "a string"),
        dialog=check.dialog(data["dialog_history"]),
        history=check.actions(data["driver_action_history"], "driver_action_history"),
        future=check.actions(data["driver_actions_future"], "driver_actions_future"),
        objects=objects,
        state_changes=changes,
        classes=dict(check.classes),
        agents=check.agents(data["init_state_diff"]),
        interactions=check.interactions(data.get("interactions", [])),
        pred_start_idx=check.optional_int(data.get("pred_start_idx"), "pred_start_idx"),
        expected_init_total=check.optional_int(data.get("expected_init_goal_conditions_total"), "expected_init_goal_conditions_total"),
        expected_init_satisfied=check.optional_int(data.get("expected_init_goal_conditions_satisfied"), "expected_init_goal_conditions_satisfied"),
        danli_subgoals=check.optional_dict(data.get("danli_subgoals"), "danli_subgoals"),
        danli_instance_ids=check.instance_ids(data.get("danli_instance_ids"), objects),
        skipped=tuple(check.skipped),
        data=data,
    )


class _Checker:
    """Validates the parts of one file; `fail` builds the error with the file and the field."""

    def __init__(self, source: str, ontology: Ontology, skip_unknown: bool) -> None:
        self.source, self.ontology, self.skip_unknown = source, ontology, skip_unknown
        self.classes: dict[str, str] = {}
        self.skipped: list[str] = []

    def fail(self, path: str, message: str) -> TeachError:
        return TeachError(f"{self.source}: {path}: {message}")

    def typed(self, value: Any, kind: type | tuple[type, ...], path: str, expected: str) -> Any:
        if not isinstance(value, kind) or (isinstance(value, bool) and kind in (int, float, (int, float))):
            raise self.fail(path, f"expected {expected}, found {_describe(value)}")
        return value

    def optional_int(self, value: Any, path: str) -> int | None:
        return None if value is None else int(self.typed(value, int, path, "an integer"))

    def optional_dict(self, value: Any, path: str) -> dict[str, Any] | None:
        return None if value is None else self.typed(value, dict, path, "a JSON object")

    def state_objects(self, value: Any, path: str) -> dict[str, dict[str, Any]]:
        self.typed(value, dict, path, 'an object with `objects` ({"objectId": {property: value}})')
        objects = self.typed(value.get("objects", {}), dict, f"{path}.objects", "an object of objectId -> record")
        kept: dict[str, dict[str, Any]] = {}
        for oid, record in objects.items():
            where = f'{path}.objects["{oid}"]'
            parsed = parse_object_id(oid)
            if parsed is None:
                raise self.fail(where, "expected an AI2-THOR objectId such as `Mug|+01.00|+00.90|-01.20`")
            self.typed(record, dict, where, "an object of property -> value")
            class_name = self.typed(record.get("objectType", parsed.class_name), str, f"{where}.objectType", "a class name")
            if not self.ontology.has_class(class_name):
                message = f"unknown object type `{class_name}`{did_you_mean(class_name, self.ontology.classes)}"
                if not self.skip_unknown:
                    raise self.fail(f"{where}.objectType", message + "; pass --skip-unknown to import the other objects")
                self.skipped.append(f"{where}: {message}")
                continue
            self.classes.setdefault(oid, class_name)
            kept[oid] = record
        return kept

    def agents(self, state: dict[str, Any]) -> dict[str, dict[str, Any]]:
        agents = self.typed(state.get("agents", {}), dict, "init_state_diff.agents", "an object of agent index -> agent record")
        for key, record in agents.items():
            where = f"init_state_diff.agents.{key}"
            self.typed(record, dict, where, "an agent record with `position` and `rotation`")
            for part in ("position", "rotation"):
                value = record.get(part)
                if value is not None and not (isinstance(value, dict) and all(_is_number(value.get(k)) for k in "xyz")):
                    raise self.fail(f"{where}.{part}", f"expected {{x, y, z}} numbers, found {_describe(value)}")
        return dict(agents)

    def dialog(self, value: Any) -> tuple[tuple[str, str], ...]:
        self.typed(value, list, "dialog_history", "a list of [speaker, utterance] pairs")
        turns = []
        for n, turn in enumerate(value):
            if not (isinstance(turn, list) and len(turn) == 2 and all(isinstance(t, str) for t in turn)):
                raise self.fail(f"dialog_history[{n}]", f"expected [speaker, utterance] strings, found {_describe(turn)}")
            turns.append((turn[0], turn[1]))
        return tuple(turns)

    def actions(self, value: Any, path: str) -> tuple[ActionRecord, ...]:
        self.typed(value, list, path, "a list of action records")
        records = []
        for n, item in enumerate(value):
            where = f"{path}[{n}]"
            self.typed(item, dict, where, "an action record with `action_name`")
            name = self.typed(item.get("action_name"), str, f"{where}.action_name", "a TEACh action name")
            action = BY_NAME.get(name)
            if action is None:
                raise self.fail(f"{where}.action_name", f"unknown TEACh action `{name}`{did_you_mean(name, BY_NAME)}")
            if "action_id" in item and item["action_id"] != action.action_id:
                raise self.fail(f"{where}.action_id", f"`{name}` has TEACh action id {action.action_id}, found {_describe(item['action_id'])}")
            oid = item.get("oid")
            if oid is not None and (not isinstance(oid, str) or parse_object_id(oid) is None):
                raise self.fail(f"{where}.oid", f"expected an AI2-THOR objectId or null, found {_describe(oid)}")
            point = [item.get("x"), item.get("y")]
            for axis, v in zip("xy", point, strict=False):
                if v is not None and not (_is_number(v) and 0.0 <= v <= 1.0):
                    raise self.fail(f"{where}.{axis}", f"expected a number in [0, 1] or null, found {_describe(v)}")
            when = item.get("time_start")
            records.append(ActionRecord(name, oid, point[0], point[1], float(when) if _is_number(when) else None))
        return tuple(records)

    def interactions(self, value: Any) -> tuple[dict[str, Any], ...]:
        self.typed(value, list, "interactions", "a list of interaction records")
        for n, item in enumerate(value):
            self.typed(item, dict, f"interactions[{n}]", "an interaction record")
            pose = item.get("pose")
            if pose is not None and not (isinstance(pose, list) and len(pose) == 6 and all(_is_number(v) for v in pose)):
                raise self.fail(f"interactions[{n}].pose", f"expected 6 numbers, found {_describe(pose)}")
        return tuple(value)

    def instance_ids(self, value: Any, objects: Mapping[str, Any]) -> dict[str, str] | None:
        if value is None:
            return None
        self.typed(value, dict, "danli_instance_ids", "an object of objectId -> instance id")
        for oid, ident in value.items():
            if oid not in objects:
                raise self.fail(f'danli_instance_ids["{oid}"]', f"no such object in init_state_diff{did_you_mean(oid, objects)}")
            self.typed(ident, str, f'danli_instance_ids["{oid}"]', "an instance id such as `Mug_0`")
        return dict(value)


def is_true(value: Any) -> bool:
    """A TEACh property value that means true: `true` or `1` (TEACh writes both)."""
    return value is True or (type(value) is int and value == 1)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _describe(value: Any) -> str:
    text = json.dumps(value)
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"


_SLICE_ID = re.compile(r"^([A-Za-z]+)_from_(.+)_(\d+)$")


def assign_object_ids(worlds: Sequence[WorldState], known: Mapping[str, str] | None = None) -> dict[str, str]:
    """AI2-THOR objectIds for the instances of our world states (the first world that has an instance gives
    its position), keeping those `known` already: `Mug_0` at (1, 0.9, -1.2) is `Mug|+01.00|+00.90|-01.20`,
    the slice `TomatoSliced_from_Tomato_0_3` is `<Tomato_0's id>|TomatoSliced_2`, as AI2-THOR names slices."""
    first: dict[str, Instance] = {}
    for world in worlds:
        for instance in world.instances:
            first.setdefault(instance.id, instance)
    ids: dict[str, str] = dict(known or {})
    used: set[str] = set(ids.values())
    for ident, instance in sorted(first.items(), key=lambda kv: _SLICE_ID.match(kv[0]) is not None):
        if ident in ids:
            continue
        match = _SLICE_ID.match(ident)
        if match is not None and match.group(2) in ids:
            oid = f"{ids[match.group(2)]}|{match.group(1)}_{int(match.group(3)) - 1}"
        else:
            x, y, z = instance.centroid or (0.0, 0.0, 0.0)
            oid = format_object_id(instance.class_name, (x, y, z))
            while oid in used:
                z += 0.01
                oid = format_object_id(instance.class_name, (x, y, z))
        used.add(oid)
        ids[ident] = oid
    return ids
