"""Episode files: a scene, a task, a Commander-Driver dialog, the driver's actions so far and the oracle's
reference actions, and the gold DANLI subgoals; JSON load (validated, errors name the file and field) and save.

The layout follows TEACh's EDH instances where they have a key (`dialog_history`, `driver_action_history`,
`driver_actions_future`, `expected_init_goal_conditions_*`); docs/episodes.md describes every field.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from danli_plan.domain import load_domain
from danli_plan.environment import TEACH_ACTIONS
from danli_plan.errors import DanliError, WorldStateError, did_you_mean
from danli_plan.files import atomic_write, read_json
from danli_plan.floor_plan import FloorPlan, FloorPlanError
from danli_plan.subgoal import Subgoal, check_subgoal
from danli_plan.tasks.families import FAMILIES, Task, check_params, definition
from danli_plan.world import WorldState
from danli_plan.world_io import world_from_dict, world_to_dict

FORMAT = "danli-episode"
VERSION = 1
ROLES = ("Commander", "Driver")
SPLITS = ("seen", "unseen")
_KEYS = ("format", "version", "instance_id", "game_id", "split", "seed", "task", "floor_plan", "world",
         "dialog_history", "driver_action_history", "driver_actions_future", "danli_subgoals",
         "expected_init_goal_conditions_total", "expected_init_goal_conditions_satisfied")


class EpisodeError(DanliError):
    """An episode file that does not follow the format; the message names the file and the field."""


@dataclass(frozen=True)
class ActionRecord:
    """One driver action as TEACh records it: the action name, the instance it addressed (`oid`) and the
    point (x, y) in [0, 1] of the egocentric view that was clicked (None for navigation)."""

    action_name: str
    oid: str | None = None
    x: float | None = None
    y: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"action_name": self.action_name, "oid": self.oid, "x": self.x, "y": self.y}


@dataclass(frozen=True)
class Episode:
    """One episode; `world` is the true state at the start, after `driver_action_history`."""

    instance_id: str
    game_id: str
    split: str
    seed: int
    task: Task
    floor_plan: FloorPlan
    world: WorldState
    dialog_history: tuple[tuple[str, str], ...]
    driver_action_history: tuple[ActionRecord, ...] = ()
    driver_actions_future: tuple[ActionRecord, ...] = ()
    completed_subgoals: tuple[Subgoal, ...] = ()
    future_subgoals: tuple[Subgoal, ...] = ()
    init_goal_conditions_total: int = 0
    init_goal_conditions_satisfied: int = 0
    extras: Mapping[str, Any] = field(default_factory=dict)


def _subgoal_list(subgoals: tuple[Subgoal, ...]) -> list[list[str | None]]:
    return [[s.patient, s.predicate, s.destination] for s in subgoals]


def episode_to_dict(episode: Episode) -> dict[str, Any]:
    """The JSON form (docs/episodes.md)."""
    return {
        "format": FORMAT, "version": VERSION,
        "instance_id": episode.instance_id, "game_id": episode.game_id, "split": episode.split, "seed": episode.seed,
        "task": episode.task.to_dict(),
        "floor_plan": episode.floor_plan.to_dict(),
        "world": world_to_dict(episode.world),
        "dialog_history": [list(turn) for turn in episode.dialog_history],
        "driver_action_history": [a.to_dict() for a in episode.driver_action_history],
        "driver_actions_future": [a.to_dict() for a in episode.driver_actions_future],
        "danli_subgoals": {"completed": _subgoal_list(episode.completed_subgoals),
                           "future": _subgoal_list(episode.future_subgoals)},
        "expected_init_goal_conditions_total": episode.init_goal_conditions_total,
        "expected_init_goal_conditions_satisfied": episode.init_goal_conditions_satisfied,
        **({"extras": dict(episode.extras)} if episode.extras else {}),
    }


def save_episode(episode: Episode, path: Path) -> None:
    """Write the episode file in one rename (never half-written)."""
    atomic_write(path, json.dumps(episode_to_dict(episode), indent=1) + "\n")


class _Fields:
    """Typed access to the fields of one file; a wrong one is an EpisodeError naming file and field."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, where: str, message: str) -> EpisodeError:
        return EpisodeError(f"{self.source}: {where}: {message}")

    def get(self, data: Mapping[str, Any], key: str, kind: type | tuple[type, ...], expected: str, where: str = "") -> Any:
        path = f"{where}.{key}" if where else key
        if key not in data:
            raise self.fail(path, f"missing; expected {expected}")
        value = data[key]
        if not isinstance(value, kind) or (isinstance(value, bool) and bool not in (kind if isinstance(kind, tuple) else (kind,))):
            raise self.fail(path, f"expected {expected}, found {_describe(value)}")
        return value


def _describe(value: Any) -> str:
    text = json.dumps(value)
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"


def episode_from_dict(data: Any, source: str = "<episode>") -> Episode:
    """Build and validate an Episode from parsed JSON."""
    f = _Fields(source)
    if not isinstance(data, dict):
        raise f.fail("$", f"expected a JSON object with `format`: \"{FORMAT}\", found {_describe(data)}")
    if data.get("format") != FORMAT:
        raise f.fail("format", f"expected \"{FORMAT}\", found {_describe(data.get('format'))}; is this an episode file? "
                               "(TEACh EDH files, with `instance_id`, `init_state_diff`, ..., are read too)")
    if data.get("version") != VERSION:
        raise f.fail("version", f"expected {VERSION}, found {_describe(data.get('version'))}")
    unknown = sorted(set(data) - set(_KEYS) - {"extras"})
    if unknown:
        raise f.fail(unknown[0], f"unknown field{did_you_mean(unknown[0], _KEYS)}")
    split = f.get(data, "split", str, "`seen` or `unseen`")
    if split not in SPLITS:
        raise f.fail("split", f"expected `seen` or `unseen`, found `{split}`{did_you_mean(split, SPLITS)}")
    task = _task(f.get(data, "task", dict, "an object with `name`, `task_id` and `params`"), f)
    try:
        world = world_from_dict(f.get(data, "world", dict, "a world-state object (docs/world-state.md)"),
                                load_domain("teach").ontology, f"{source}: world")
    except WorldStateError as error:
        raise EpisodeError(str(error)) from None
    counts = [f.get(data, key, int, "a whole number") for key in
              ("expected_init_goal_conditions_total", "expected_init_goal_conditions_satisfied")]
    for key, value in zip(("expected_init_goal_conditions_total", "expected_init_goal_conditions_satisfied"), counts, strict=False):
        if value < 0:
            raise f.fail(key, f"expected a count >= 0, found {value}")
    try:
        floor_plan = FloorPlan.from_dict(f.get(data, "floor_plan", dict, "a floor-plan object (docs/simulator.md)"), f"{source}: floor_plan")
    except FloorPlanError as error:
        raise EpisodeError(str(error)) from None
    completed, future = _subgoals(f.get(data, "danli_subgoals", dict, "an object with `completed` and `future`"), f)
    extras = data.get("extras", {})
    if not isinstance(extras, dict):
        raise f.fail("extras", f"expected an object, found {_describe(extras)}")
    return Episode(
        instance_id=f.get(data, "instance_id", str, "an id such as `seen_0007`"),
        game_id=f.get(data, "game_id", str, "a game id"),
        split=split,
        seed=f.get(data, "seed", int, "an integer seed"),
        task=task,
        floor_plan=floor_plan,
        world=world,
        dialog_history=_dialog(f.get(data, "dialog_history", list, "a list of [role, utterance]"), f),
        driver_action_history=_actions(f.get(data, "driver_action_history", list, "a list of action records"),
                                       "driver_action_history", world, f),
        driver_actions_future=_actions(f.get(data, "driver_actions_future", list, "a list of action records"),
                                       "driver_actions_future", world, f),
        completed_subgoals=completed,
        future_subgoals=future,
        init_goal_conditions_total=counts[0],
        init_goal_conditions_satisfied=counts[1],
        extras=extras,
    )


def _task(data: dict[str, Any], f: _Fields) -> Task:
    name = f.get(data, "name", str, "a task family such as `Coffee`", "task")
    try:
        expected_id = definition(name).task_id
    except DanliError:
        raise f.fail("task.name", f"unknown task `{name}`{did_you_mean(name, FAMILIES)}") from None
    task_id = f.get(data, "task_id", int, "TEACh's task id", "task")
    if task_id != expected_id:
        raise f.fail("task.task_id", f"`{name}` is task {expected_id}, found {task_id}")
    params = f.get(data, "params", dict, "an object of parameter -> value", "task")
    for key, value in params.items():
        if not isinstance(value, (str, int)) or isinstance(value, bool):
            raise f.fail(f"task.params.{key}", f"expected a class name or a number, found {_describe(value)}")
    task = Task(name, dict(params))
    try:
        check_params(task, f"{f.source}: task")
    except DanliError as error:
        raise EpisodeError(str(error)) from None
    return task


def _dialog(turns: list[Any], f: _Fields) -> tuple[tuple[str, str], ...]:
    result = []
    for n, turn in enumerate(turns):
        if not (isinstance(turn, list) and len(turn) == 2 and all(isinstance(t, str) for t in turn)):
            raise f.fail(f"dialog_history[{n}]", f"expected [role, utterance], found {_describe(turn)}")
        if turn[0] not in ROLES:
            raise f.fail(f"dialog_history[{n}][0]", f"expected `Commander` or `Driver`, found `{turn[0]}`{did_you_mean(turn[0], ROLES)}")
        result.append((turn[0], turn[1]))
    return tuple(result)


def _actions(records: list[Any], key: str, world: WorldState, f: _Fields) -> tuple[ActionRecord, ...]:
    result = []
    for n, record in enumerate(records):
        where = f"{key}[{n}]"
        if not isinstance(record, dict):
            raise f.fail(where, f"expected an object with `action_name`, `oid`, `x`, `y`, found {_describe(record)}")
        name = f.get(record, "action_name", str, "a TEACh action name", where)
        if name not in TEACH_ACTIONS:
            raise f.fail(f"{where}.action_name", f"unknown action `{name}`{did_you_mean(name, TEACH_ACTIONS)}")
        oid = record.get("oid")
        if oid is not None and not isinstance(oid, str):
            raise f.fail(f"{where}.oid", f"expected an instance id or null, found {_describe(oid)}")
        point = []
        for axis in ("x", "y"):
            value = record.get(axis)
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 <= value <= 1.0):
                raise f.fail(f"{where}.{axis}", f"expected a number in [0, 1] or null, found {_describe(value)}")
            point.append(None if value is None else float(value))
        result.append(ActionRecord(name, oid, point[0], point[1]))
    return tuple(result)


def _subgoals(data: dict[str, Any], f: _Fields) -> tuple[tuple[Subgoal, ...], tuple[Subgoal, ...]]:
    domain = load_domain("teach")
    lists = []
    for key in ("completed", "future"):
        items = f.get(data, key, list, "a list of [patient, predicate, destination or null]", "danli_subgoals")
        parsed = []
        for n, item in enumerate(items):
            where = f"danli_subgoals.{key}[{n}]"
            if not (isinstance(item, list) and len(item) == 3 and isinstance(item[0], str) and isinstance(item[1], str)
                    and (item[2] is None or isinstance(item[2], str))):
                raise f.fail(where, f"expected [patient, predicate, destination or null], found {_describe(item)}")
            try:
                parsed.append(check_subgoal(Subgoal(item[0], item[1], item[2]), domain))
            except DanliError as error:
                raise f.fail(where, str(error)) from None
        lists.append(tuple(parsed))
    return lists[0], lists[1]


def load_episode(path: Path) -> Episode:
    """Read and validate an episode file."""
    return episode_from_dict(read_json(path, EpisodeError, "episode file"), str(path))
