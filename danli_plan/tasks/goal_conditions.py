"""Goal conditions counted the way TEACh counts them, over a world state.

A task is a tree of components (one kind of object with conditions, or a sub-task repeated a number of
times) and relations (heads placed in or on a tail). This module re-implements, in our own code, the
counting of TEACh's `Task_THOR.check_episode_progress` (alexa/teach, src/teach/dataset/task_THOR.py, MIT):

* a component of `count` instances counts `len(conditions) * count` conditions; satisfied are those of the
  instances that meet all of them plus, for the missing instances, the conditions met by the best
  candidates (most conditions met, then nearest the agent) among the objects that match the primary
  condition (a whole `Bread` is a candidate for `BreadSliced`);
* an `all` component counts the conditions of every object matching the primary condition, and is left out
  when it is met and has no failure descriptions (as TEACh leaves out its step list);
* a sub-task's satisfied objects are those of its anchor component; candidates of sub-tasks are not used in
  relations;
* a relation counts one condition per head instance; with tail `a` any tail candidate will do (satisfied
  heads are not capped, as in TEACh), with tail `the` the heads must share one tail object.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

Value = str | bool


@dataclass(frozen=True)
class ObjectComponent:
    """`count` objects (`a`, `all` or a number) matching `primary` and meeting `conditions`."""

    count: str
    primary: tuple[str, Value]
    conditions: tuple[tuple[str, Value], ...]
    describe: Mapping[str, str]
    shareable: bool = False


@dataclass(frozen=True)
class TaskComponent:
    """A sub-task repeated `count` times (`a` or a number)."""

    count: str
    spec: TaskSpec


@dataclass(frozen=True)
class Relation:
    """Each head component's instances (with its count) in or on the tail component's object."""

    tail: str
    tail_count: str
    heads: tuple[tuple[str, str], ...]
    describe: str


@dataclass(frozen=True)
class TaskSpec:
    """A task with its parameters filled in: components by key, relations, the anchor component."""

    name: str
    anchor: str | None
    components: tuple[tuple[str, ObjectComponent | TaskComponent], ...]
    relations: tuple[Relation, ...]


@dataclass(frozen=True)
class GoalObject:
    """What the counting needs of one instance: TEACh's `objectType`, `simbotObjectClass` (the class and
    its semantic classes), `receptacle`, the states, all receptacles it is in (transitively) and its
    floor distance to the agent."""

    id: str
    type: str
    classes: frozenset[str]
    receptacle: bool
    states: Mapping[str, bool]
    ancestors: frozenset[str]
    distance: float


@dataclass(frozen=True)
class GoalStatus:
    """Goal conditions in all and met, whether the task is done, and what is still wrong."""

    total: int
    satisfied: int
    success: bool
    unsatisfied: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, object]:
        return {"total": self.total, "satisfied": self.satisfied, "success": self.success, "unsatisfied": list(self.unsatisfied)}


@dataclass
class _Count:
    success: bool
    total: int
    satisfied: int
    satisfied_objects: list[GoalObject]
    candidates: list[GoalObject]
    problems: list[str]
    counted: bool = True


_SAME_TYPE = {frozenset({"Sink", "SinkBasin"}), frozenset({"Bathtub", "BathtubBasin"})}


def _type_matches(obj: GoalObject, wanted: Value) -> bool:
    return obj.type == wanted or frozenset({obj.type, str(wanted)}) in _SAME_TYPE


def _meets(obj: GoalObject, key: str, wanted: Value) -> bool:
    if key == "objectType":
        return _type_matches(obj, wanted)
    if key == "simbotObjectClass":
        return wanted in obj.classes
    if key == "receptacle":
        return obj.receptacle == wanted
    return bool(obj.states.get(key, False)) == wanted


def _all_conditions(component: ObjectComponent) -> tuple[tuple[str, Value], ...]:
    return (component.primary, *component.conditions)


def _problem_lines(obj: GoalObject, met: list[bool], component: ObjectComponent) -> list[str]:
    lines = []
    for (key, wanted), ok in zip(_all_conditions(component), met, strict=False):
        if not ok:
            why = component.describe.get(key, "")
            lines.append(f"{obj.id}: {key} should be {wanted}" + (f" ({why})" if why else ""))
    return lines


def _count_instances(objects: list[GoalObject], component: ObjectComponent, wanted: int) -> _Count:
    if component.shareable:
        wanted = 1
    conditions = _all_conditions(component)
    value = component.primary[1]
    satisfied: list[GoalObject] = []
    ranked: list[tuple[GoalObject, list[bool]]] = []
    success, to_check = False, wanted
    for obj in objects:
        met = [_meets(obj, k, v) for k, v in conditions]
        if all(met):
            satisfied.append(obj)
            success = success or len(satisfied) >= wanted
            continue
        if success:
            continue
        whole = isinstance(value, str) and any(
            cut in value and obj.type == value.replace(cut, "") for cut in ("Sliced", "Cracked"))
        if not (met[0] or whole):
            continue
        if all(met[1:]) and isinstance(value, str) and "Sliced" in value:
            to_check = 1  # one whole object gives many slices (TEACh's rule)
        position = next((n for n, (other, other_met) in enumerate(ranked)
                         if sum(met) > sum(other_met) or (sum(met) == sum(other_met) and obj.distance < other.distance)),
                        len(ranked))
        ranked.insert(position, (obj, met))
    problems = ranked[:max(0, to_check - len(satisfied))]
    lines = [line for obj, met in problems for line in _problem_lines(obj, met, component)]
    if not satisfied and not ranked and not success:
        lines.append(f"no {value} in the scene")
    return _Count(success, len(conditions) * wanted,
                  len(conditions) * min(wanted, len(satisfied)) + sum(sum(met) for _, met in problems),
                  satisfied, [obj for obj, _ in ranked], lines)


def _count_all(objects: list[GoalObject], component: ObjectComponent) -> _Count:
    conditions = _all_conditions(component)
    satisfied: list[GoalObject] = []
    problems: list[tuple[GoalObject, list[bool]]] = []
    for obj in objects:
        met = [_meets(obj, k, v) for k, v in conditions]
        if met[0] and all(met):
            satisfied.append(obj)
        elif met[0]:
            problems.append((obj, met))
    success = not problems
    return _Count(success, len(conditions) * (len(satisfied) + len(problems)),
                  len(conditions) * len(satisfied) + sum(sum(met) for _, met in problems),
                  satisfied, [obj for obj, _ in problems],
                  [line for obj, met in problems for line in _problem_lines(obj, met, component)],
                  counted=not success or bool(component.describe and satisfied))


def _needed(count: str, instances: int, everything: int) -> int:
    if count == "all":
        return everything
    return instances * (1 if count == "a" else int(count))


def _check_relation(relation: Relation, found: Mapping[str, list[GoalObject]], instances: int) -> _Count:
    heads = [(name, count, found.get(name, [])) for name, count in relation.heads]
    total = sum(_needed(count, instances, instances * len(objs)) for _, count, objs in heads)
    heads = [h for h in heads if h[1] != "0"]
    tails = list({o.id: o for o in found.get(relation.tail, [])}.values())
    if not tails:
        return _Count(False, total, 0, [], [], [f"no {relation.tail} for: {relation.describe}"])
    if relation.tail_count == "a":
        tail_ids = {o.id for o in tails}
        success, satisfied, lines, placed = True, 0, [], []
        for _, count, objs in heads:
            good = [o for o in objs if o.ancestors & tail_ids]
            bad = [o for o in objs if not o.ancestors & tail_ids]
            satisfied += len(good)
            placed += good
            need = len(objs) if count == "all" else _needed(count, instances, 0)
            if len(good) < need:
                success = False
                lines += [f"{o.id}: {relation.describe}" for o in bad[:need - len(good)]]
                if need - len(good) > len(bad):
                    lines.append(relation.describe)
        return _Count(success, total, satisfied, placed, [], lines)
    return _check_shared_tail(relation, heads, tails, instances, total)


def _check_shared_tail(relation: Relation, heads: list[tuple[str, str, list[GoalObject]]], tails: list[GoalObject],
                       instances: int, total: int) -> _Count:
    """Tail `the`: the best tail objects, each with every head's instances on it."""
    done: list[list[tuple[int, int, bool]]] = []
    ranked: list[tuple[list[tuple[int, int, bool]], GoalObject]] = []
    for tail in tails:
        status = []
        for _, count, objs in heads:
            need = len(objs) if count == "all" else 1 if count == "a" else int(count)
            on = sum(1 for o in objs if tail.id in o.ancestors)
            status.append((need, min(need, on), on >= need))
        if all(ok for _, _, ok in status):
            done.append(status)
            if len(done) >= instances:
                break
            continue
        heads_ok, met = sum(ok for _, _, ok in status), sum(m for _, m, _ in status)
        position = next((n for n, (other, _) in enumerate(ranked)
                         if heads_ok > sum(ok for _, _, ok in other) or met > sum(m for _, m, _ in other)), len(ranked))
        ranked.insert(position, (status, tail))
        ranked = ranked[:max(0, instances - len(done))]
    satisfied = sum(m for status in done[:instances] for _, m, _ in status)
    missing = max(0, instances - len(done))
    lines = []
    for status, tail in ranked[:missing]:
        satisfied += sum(m for _, m, _ in status)
        lines += [f"{tail.id}: {name}: {relation.describe}" for (name, _, _), (_, _, ok) in zip(heads, status, strict=False) if not ok]
    if missing and not ranked:
        lines.append(relation.describe)
    return _Count(len(done) >= instances, total, satisfied, [], [], lines)


def count_task(spec: TaskSpec, objects: list[GoalObject], instances: int = 1) -> _Count:
    """The goal conditions of `instances` copies of the task."""
    parts: list[_Count] = []
    found: dict[str, list[GoalObject]] = {}
    anchor_objects: list[GoalObject] = []
    for key, component in spec.components:
        if component.count == "0":
            continue
        if isinstance(component, TaskComponent):
            part = count_task(component.spec, objects, _needed(component.count, instances, 0))
            found[key] = part.satisfied_objects
        elif component.count == "all":
            part = _count_all(objects, component)
            found[key] = part.satisfied_objects + part.candidates
        else:
            part = _count_instances(objects, component, _needed(component.count, instances, 0))
            found[key] = part.satisfied_objects + part.candidates
        if key == spec.anchor:
            anchor_objects = part.satisfied_objects
        if part.counted:
            parts.append(part)
    for relation in spec.relations:
        parts.append(_check_relation(relation, found, instances))
    return _Count(all(p.success for p in parts), sum(p.total for p in parts), sum(p.satisfied for p in parts),
                  anchor_objects, [], [line for p in parts for line in p.problems])
