"""One EDH instance end to end: read, import, annotate, count goal conditions, plan the future subgoals.

`danli teach import|annotate|plan` and benchmarks/teach_edh.py are thin layers over `read_instance` and
`plan_instance`; `InstanceReport.to_dict` is the JSON they write.
"""

from __future__ import annotations

import json
import re
import time
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError, TeachError
from danli_plan.files import atomic_write
from danli_plan.metrics import EpisodeScore
from danli_plan.planners import DEFAULT_PLANNER, Planner
from danli_plan.planning import PlanResult, plan_subgoals
from danli_plan.subgoal import Subgoal, check_subgoal
from danli_plan.teach.annotate import Annotation, annotate_edh, triple
from danli_plan.teach.edh import EdhInstance, load_edh
from danli_plan.teach.goals import (
    GoalComponent,
    GoalCount,
    count_goal_conditions,
    episode_score,
    goal_components,
    teach_records,
)
from danli_plan.teach.importer import ImportedScene, import_edh
from danli_plan.world import WorldState
from danli_plan.world_io import save_world


@dataclass(frozen=True)
class ReadInstance:
    """An EDH instance with its imported scene, its annotation and its goal conditions at the start."""

    edh: EdhInstance
    scene: ImportedScene
    annotation: Annotation
    components: tuple[GoalComponent, ...]
    start: GoalCount
    future_subgoals: tuple[Subgoal, ...]
    """The subgoals to plan: the file's own `danli_subgoals` (an exported episode) or else the annotation's."""
    read_s: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "source": self.edh.source, "instance_id": self.edh.instance_id, "game_id": self.edh.game_id,
            "objects": len(self.scene.world.instances), "notes": list(self.scene.notes),
            "danli_subgoals": self.annotation.to_dict(), "skipped_changes": list(self.annotation.skipped),
            "goal_conditions": {
                "components": [{"object_type": c.object_type, "property": c.prop, "value": c.value, "count": c.count} for c in self.components],
                "init_total": self.start.total, "init_satisfied": self.start.satisfied,
                "expected_init_total": self.edh.expected_init_total, "expected_init_satisfied": self.edh.expected_init_satisfied,
            },
            "read_s": round(self.read_s, 4),
        }


@dataclass(frozen=True)
class SubgoalPlan:
    subgoals: tuple[Subgoal, ...]
    result: PlanResult

    def to_dict(self) -> dict[str, Any]:
        return {"subgoals": [triple(s) for s in self.subgoals], **self.result.to_dict(), "explanation": None}


def read_instance(path: Path, domain: DomainSpec, skip_unknown: bool = False) -> ReadInstance:
    """Read, validate, import and annotate one EDH file; bad input is a TeachError naming the file and field."""
    start = time.perf_counter()
    return read_edh(load_edh(path, domain.ontology, skip_unknown), domain, start)


def read_edh(edh: EdhInstance, domain: DomainSpec, started: float | None = None) -> ReadInstance:
    """Import, annotate and count an instance already read (`started`: when reading began, for `read_s`)."""
    start = time.perf_counter() if started is None else started
    scene = import_edh(edh, domain)
    annotation = annotate_edh(edh, domain)
    components = goal_components(edh.state_changes)
    count = count_goal_conditions(components, teach_records(scene.world, scene.object_ids, scene.picked_up, domain.ontology))
    future = _own_subgoals(edh, domain) if edh.danli_subgoals is not None else annotation.future
    return ReadInstance(edh, scene, annotation, components, count, future, time.perf_counter() - start)


def _own_subgoals(edh: EdhInstance, domain: DomainSpec) -> tuple[Subgoal, ...]:
    """The `danli_subgoals.future` triples of a file, checked against the domain."""
    items = (edh.danli_subgoals or {}).get("future", [])
    if not isinstance(items, list):
        raise TeachError(f"{edh.source}: danli_subgoals.future: expected a list of [patient, predicate, destination|null]")
    subgoals = []
    for n, item in enumerate(items):
        if not (isinstance(item, list) and len(item) == 3 and all(isinstance(v, str) or v is None for v in item) and item[0] and item[1]):
            raise TeachError(f"{edh.source}: danli_subgoals.future[{n}]: expected [patient, predicate, destination|null], found {item!r}")
        try:
            subgoals.append(check_subgoal(Subgoal(item[0], item[1], item[2]), domain))
        except DanliError as error:
            raise TeachError(f"{edh.source}: danli_subgoals.future[{n}]: {error}") from None
    return tuple(subgoals)


def score_run(read: ReadInstance, final: WorldState, picked_up: Iterable[str], agent_length: int, domain: DomainSpec) -> EpisodeScore:
    """TEACh's metrics of a run from the imported scene: goal conditions at the start and in `final` (the
    simulator's world at the end; `picked_up` the instances the run picked up), and the path lengths
    (the instance's `driver_actions_future` is the reference)."""
    ids, ever = read.scene.object_ids, read.scene.picked_up | frozenset(picked_up)
    start = teach_records(read.scene.world, ids, read.scene.picked_up, domain.ontology)
    return episode_score(read.components, start, teach_records(final, ids, ever, domain.ontology), len(read.edh.future), agent_length)


def save_instance(read: ReadInstance, out_dir: Path) -> tuple[Path, Path]:
    """Write `<instance>.world.json` (docs/world-state.md) and `<instance>.teach.json` (the objectId of each
    instance, the instances picked up before, the notes, the subgoals and the goal conditions) into `out_dir`."""
    stem = file_stem(read.edh.instance_id)
    world_path, info_path = out_dir / f"{stem}.world.json", out_dir / f"{stem}.teach.json"
    save_world(read.scene.world, world_path)
    info = {**read.to_dict(), "world": world_path.name, "object_ids": dict(read.scene.object_ids),
            "picked_up": sorted(read.scene.picked_up)}
    atomic_write(info_path, json.dumps(info, indent=1) + "\n")
    return world_path, info_path


def file_stem(instance_id: str) -> str:
    """A file name for an instance id (`0a7f_b1cf.edh4`), safe on every system."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", instance_id) or "instance"


def plan_instance(read: ReadInstance, domain: DomainSpec, planner: Planner | str = DEFAULT_PLANNER,
                  timeout_s: float = 60.0, each: bool = False) -> tuple[SubgoalPlan, ...]:
    """Plan the future subgoals on the imported world: all together (one plan), or with `each` one plan per
    subgoal, every one from the world at the start."""
    subgoals = read.future_subgoals
    groups = [(s,) for s in subgoals] if each else [tuple(subgoals)] if subgoals else []
    plans = []
    for group in groups:
        result, _ = plan_subgoals(domain, read.scene.world, list(group), planner, timeout_s=timeout_s)
        plans.append(SubgoalPlan(group, result))
    return tuple(plans)


@dataclass(frozen=True)
class PlannedInstance:
    """An instance read and planned: the plans of its future subgoals."""

    read: ReadInstance
    plans: tuple[SubgoalPlan, ...]

    def to_dict(self) -> dict[str, Any]:
        return {**self.read.to_dict(), "plans": [p.to_dict() for p in self.plans]}


def summarise(instances: list[dict[str, Any]], failures: list[str]) -> dict[str, Any]:
    """Figures over `PlannedInstance.to_dict()` records: objects, subgoals annotated and planned, planning times,
    goal conditions that match the files' expected values, and the failures."""
    objects = sorted(i["objects"] for i in instances)
    plans = [p for i in instances for p in i["plans"]]
    times = sorted(sum(p["times"][k] for k in ("compile_s", "plan_s", "validate_s")) for p in plans)
    goals = [i["goal_conditions"] for i in instances if i["goal_conditions"]["expected_init_total"] is not None]
    return {
        "instances": len(instances), "failed_to_read": len(failures),
        "objects": {"min": objects[0], "median": _median(objects), "max": objects[-1]} if objects else None,
        "completed_subgoals": sum(len(i["danli_subgoals"]["completed"]) for i in instances),
        "future_subgoals": sum(len(i["danli_subgoals"]["future"]) for i in instances),
        "plans": len(plans), "plans_solved": sum(p["status"] == "solved" for p in plans),
        "subgoals_planned": sum(len(p["subgoals"]) for p in plans if p["status"] == "solved"),
        "subgoals_to_plan": sum(len(p["subgoals"]) for p in plans),
        "plan_time_s": {"median": _median(times), "p95": times[int(0.95 * (len(times) - 1))], "max": times[-1]} if times else None,
        "goal_conditions_match_expected": sum((g["init_total"], g["init_satisfied"]) == (g["expected_init_total"], g["expected_init_satisfied"])
                                              for g in goals),
        "goal_conditions_checked": len(goals),
        "failures": failures + [f"{i['source']}: {p['status']}: {p['message']}" for i in instances for p in i["plans"] if p["status"] != "solved"],
    }


def _median(values: list[float]) -> float:
    n = len(values)
    return values[n // 2] if n % 2 else (values[n // 2 - 1] + values[n // 2]) / 2
