"""TEACh task families (`Coffee`, `N Slices Of X In Y`, ...) as data, tasks with parameters, and the
goal-condition check of a task on a world state.

The families live in the domain folder's `tasks.json` (encoded from TEACh's task definitions; see that
file's `source`). A `Task` is a family name with its parameters (`{"N": 2, "X": "Tomato", "preposition":
"on", "Y": "Plate"}`); `check_goal(task, world)` counts its goal conditions as TEACh does
(danli_plan.tasks.goal_conditions).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import DanliError, did_you_mean
from danli_plan.files import read_json
from danli_plan.tasks.goal_conditions import (
    GoalObject,
    GoalStatus,
    ObjectComponent,
    Relation,
    TaskComponent,
    TaskSpec,
    count_task,
)
from danli_plan.world import WorldState, horizontal_distance

__all__ = ["FAMILIES", "GoalStatus", "Task", "TaskError", "check_goal", "goal_objects", "task_definitions"]

# The twelve task families of TEACh's benchmark (the other definitions are their parts).
FAMILIES = ("Water Plant", "Coffee", "Plate Of Toast", "Boil X", "N Slices Of X In Y", "N Cooked Slices Of X In Y",
            "Clean All X", "Put All X On Y", "Put All X In One Y", "Sandwich", "Salad", "Breakfast")


class TaskError(DanliError):
    """An unknown task family, missing or extra parameters, or a malformed task definitions file."""


ParamValue = str | int


@dataclass(frozen=True)
class Definition:
    """One task definition as written in `tasks.json` (placeholders not yet filled)."""

    name: str
    task_id: int
    params: tuple[str, ...]
    anchor: str | None
    description: str
    components: Mapping[str, Mapping[str, Any]]
    relations: tuple[Mapping[str, Any], ...]


@dataclass(frozen=True)
class Task:
    """A task family with its parameters, e.g. `Task("N Slices Of X In Y", {"N": 2, "X": "Apple", ...})`."""

    name: str
    params: Mapping[str, ParamValue] = field(default_factory=dict)

    @property
    def task_id(self) -> int:
        return definition(self.name).task_id

    @property
    def description(self) -> str:
        return _fill(definition(self.name).description, self.params)

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "task_id": self.task_id, "params": dict(self.params)}

    def __str__(self) -> str:
        return self.description


@lru_cache(maxsize=4)
def task_definitions(domain: str | Path = "teach") -> dict[str, Definition]:
    """The task definitions of a domain folder's `tasks.json`, by name."""
    path = load_domain(domain).folder / "tasks.json"
    data = read_json(path, TaskError, "task definitions", "a domain folder with tasks needs tasks.json")
    tasks = data.get("tasks") if isinstance(data, dict) else None
    if not isinstance(tasks, dict):
        raise TaskError(f"{path}: tasks: expected an object of task name -> definition")
    result = {}
    for name, entry in tasks.items():
        try:
            result[name] = Definition(name, int(entry["task_id"]), tuple(entry["params"]), entry["anchor"],
                                      entry["description"], entry["components"], tuple(entry["relations"]))
        except (KeyError, TypeError, ValueError) as error:
            raise TaskError(f"{path}: tasks.{name}: malformed definition ({error!r})") from None
    for name, entry in result.items():
        for key, component in entry.components.items():
            if "task" in component and component["task"] not in result:
                raise TaskError(f"{path}: tasks.{name}.components.{key}.task: unknown task `{component['task']}`"
                                f"{did_you_mean(component['task'], result)}")
    return result


def definition(name: str) -> Definition:
    """The definition of a task by name; a TaskError with a hint for an unknown one."""
    known = task_definitions()
    if name not in known:
        raise TaskError(f"task `{name}`: unknown task; expected one of {', '.join(FAMILIES)}{did_you_mean(name, known)}")
    return known[name]


def check_params(task: Task, where: str = "task") -> None:
    """A TaskError unless the task has exactly its family's parameters."""
    wanted = definition(task.name).params
    missing = [p for p in wanted if p not in task.params]
    extra = [p for p in task.params if p not in wanted]
    if missing or extra:
        raise TaskError(f"{where}.params: `{task.name}` takes {', '.join(wanted) or 'no parameters'}; "
                        + (f"missing {', '.join(missing)}" if missing else f"unexpected {', '.join(extra)}"))


def _fill(text: str, params: Mapping[str, ParamValue]) -> str:
    return text.format(**{k: str(v) for k, v in params.items()})


def task_spec(task: Task) -> TaskSpec:
    """The task's definition with its parameters filled in, sub-tasks resolved."""
    check_params(task)
    return _spec(task.name, {k: str(v) for k, v in task.params.items()})


def _spec(name: str, params: Mapping[str, str]) -> TaskSpec:
    entry = definition(name)
    components: list[tuple[str, ObjectComponent | TaskComponent]] = []
    for raw_key, raw in entry.components.items():
        key, count = _fill(raw_key, params), _fill(str(raw["count"]), params)
        if "task" in raw:
            sub = {k: _fill(str(v), params) for k, v in raw["params"].items()}
            components.append((key, TaskComponent(count, _spec(raw["task"], sub))))
        else:
            (primary_key, primary_value), = raw["match"].items()
            conditions = tuple((k, _value(v, params)) for k, v in raw["conditions"].items())
            describe = {k: _fill(v, params) for k, v in raw.get("describe", {}).items()}
            components.append((key, ObjectComponent(count, (primary_key, _value(primary_value, params)), conditions,
                                                    describe, bool(raw.get("shareable", False)))))
    relations = tuple(Relation(_fill(r["tail"], params), r["tail_count"],
                               tuple((_fill(h, params), _fill(c, params)) for h, c in r["heads"]),
                               _fill(r["describe"], params)) for r in entry.relations)
    anchor = _fill(entry.anchor, params) if entry.anchor else None
    return TaskSpec(name, anchor, tuple(components), relations)


def _value(value: Any, params: Mapping[str, str]) -> str | bool:
    return _fill(value, params) if isinstance(value, str) else bool(value)


def goal_objects(world: WorldState, domain: DomainSpec) -> list[GoalObject]:
    """The world's instances as the goal check sees them (classes, receptacle, ancestors, distance)."""
    ontology = domain.ontology
    origin = world.agent.position
    result = []
    for instance in world.instances:
        cls = ontology.classes.get(instance.class_name)
        semantic = cls.semantic_classes if cls else ()
        distance = horizontal_distance(origin, instance.centroid) if origin and instance.centroid else 0.0
        result.append(GoalObject(instance.id, instance.class_name, frozenset({instance.class_name, *semantic}),
                                 bool(cls and "receptacle" in cls.affordances), instance.states,
                                 frozenset(world.ancestors(instance.id)), distance))
    return result


def check_goal(task: Task, world: WorldState, domain: DomainSpec | None = None) -> GoalStatus:
    """TEACh's goal-condition count of the task on the world: total, satisfied, success, what is missing."""
    spec = domain or load_domain(world.domain)
    counted = count_task(task_spec(task), goal_objects(world, spec))
    return GoalStatus(counted.total, counted.satisfied, counted.success, tuple(counted.problems))
