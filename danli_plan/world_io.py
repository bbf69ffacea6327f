"""World-state files: JSON load, save and validation that names the JSON path of every problem.

The schema is documented in docs/world-state.md; `schema_version` guards future changes.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

from danli_plan.domain import DomainSpec, load_domain
from danli_plan.errors import WorldStateError, did_you_mean
from danli_plan.files import atomic_write, read_json
from danli_plan.ontology import Ontology
from danli_plan.world import Agent, Instance, Vector, WorldState

SCHEMA_VERSION = 1
_ID = re.compile(r"^[A-Za-z][A-Za-z0-9]*_[A-Za-z0-9_]+$")
_INSTANCE_KEYS = {"id", "class", "observed", "states", "parents", "centroid", "size", "confidence"}


class _Checker:
    """Collects the problems of one file; the first one is raised with its JSON path."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, path: str, message: str) -> WorldStateError:
        return WorldStateError(f"{self.source}: {path}: {message}")

    def typed(self, value: Any, kind: type, path: str, expected: str) -> Any:
        if not isinstance(value, kind):
            raise self.fail(path, f"expected {expected}, found {_describe(value)}")
        return value

    def vector(self, value: Any, path: str) -> Vector | None:
        if value is None:
            return None
        if not (isinstance(value, list) and len(value) == 3 and all(_is_number(v) for v in value)):
            raise self.fail(path, f"expected [x, y, z] in metres, found {_describe(value)}")
        return (float(value[0]), float(value[1]), float(value[2]))


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _describe(value: Any) -> str:
    text = json.dumps(value)
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"


def _other_kind(data: dict[str, Any]) -> str:
    """What a JSON object without `schema_version` looks like instead of a world state: the hint to give."""
    if data.get("format") == "danli-episode":
        return "this is a danli episode, not a world-state file (its world is under `world`; run it with `danli run`)"
    if "dialog_history" in data or "driver_action_history" in data:
        return "this is a TEACh EDH instance, not a world-state file; import it with `danli teach import`"
    if "subgoals" in data and "world" in data:
        return "this is a task file, not a world-state file; plan it with `danli compare`"
    return "expected a world-state file (docs/world-state.md)"


def world_from_dict(data: Any, ontology: Ontology, source: str = "<world>") -> WorldState:
    """Build and validate a WorldState from parsed JSON."""
    check = _Checker(source)
    check.typed(data, dict, "$", "a JSON object with `schema_version`, `instances` and `agent`")
    version = data.get("schema_version")
    if version is None:
        raise check.fail("schema_version", f"missing; {_other_kind(data)}")
    if version != SCHEMA_VERSION:
        raise check.fail("schema_version", f"expected {SCHEMA_VERSION}, found {version!r}")
    unknown = set(data) - {"schema_version", "domain", "instances", "agent", "comment"}
    if unknown:
        key = sorted(unknown)[0]
        raise check.fail(key, f"unknown field{did_you_mean(key, ['schema_version', 'domain', 'instances', 'agent', 'comment'])}")
    domain = check.typed(data.get("domain", "teach"), str, "domain", "a domain name")
    raw_instances = check.typed(data.get("instances"), list, "instances", "a list of instances")
    instances = tuple(_instance(item, f"instances[{n}]", ontology, check) for n, item in enumerate(raw_instances))
    positions: dict[str, int] = {}
    for n, instance in enumerate(instances):
        if instance.id in positions:
            raise check.fail(f"instances[{n}].id", f"duplicate id `{instance.id}` (first used at instances[{positions[instance.id]}]); give each "
                                                   "instance its own id")
        positions[instance.id] = n
    for n, instance in enumerate(instances):
        for k, parent in enumerate(instance.parents):
            if parent == instance.id:
                raise check.fail(f"instances[{n}].parents[{k}]", f"`{parent}` cannot be its own parent")
            if parent not in positions:
                raise check.fail(f"instances[{n}].parents[{k}]", f"no instance `{parent}`{did_you_mean(parent, positions)}")
    _check_cycles(instances, positions, check)
    agent = _agent(data.get("agent", {}), positions, instances, ontology, check)
    return WorldState(instances, agent, domain)


def _instance(item: Any, path: str, ontology: Ontology, check: _Checker) -> Instance:
    check.typed(item, dict, path, "an object with `id` and `class`")
    extra = set(item) - _INSTANCE_KEYS
    if extra:
        key = sorted(extra)[0]
        raise check.fail(f"{path}.{key}", f"unknown field{did_you_mean(key, _INSTANCE_KEYS)}")
    ident = check.typed(item.get("id"), str, f"{path}.id", "an id such as `Mug_0`")
    class_name = check.typed(item.get("class"), str, f"{path}.class", "a class name such as `Mug`")
    if not ontology.has_class(class_name):
        raise check.fail(f"{path}.class", f"unknown class `{class_name}`{did_you_mean(class_name, ontology.classes)}")
    if not _ID.match(ident) or not ident.startswith(class_name + "_"):
        raise check.fail(f"{path}.id", f"expected an id `{class_name}_<n>` (class, underscore, number), found `{ident}`")
    states = check.typed(item.get("states", {}), dict, f"{path}.states", "an object of state -> true/false")
    for name, value in states.items():
        if name not in ontology.states:
            raise check.fail(f"{path}.states.{name}", f"unknown state{did_you_mean(name, ontology.states)}")
        check.typed(value, bool, f"{path}.states.{name}", "true or false")
    parents = check.typed(item.get("parents", []), list, f"{path}.parents", "a list of instance ids")
    for k, parent in enumerate(parents):
        check.typed(parent, str, f"{path}.parents[{k}]", "an instance id")
    confidence = check.typed(item.get("confidence", {}), dict, f"{path}.confidence", "an object of state -> number in [0, 1]")
    for name, value in confidence.items():
        if name not in ontology.states:
            raise check.fail(f"{path}.confidence.{name}", f"unknown state{did_you_mean(name, ontology.states)}")
        if not _is_number(value) or not 0.0 <= value <= 1.0:
            raise check.fail(f"{path}.confidence.{name}", f"expected a number in [0, 1], found {_describe(value)}")
    return Instance(
        id=ident,
        class_name=class_name,
        observed=check.typed(item.get("observed", True), bool, f"{path}.observed", "true or false"),
        states=dict(states),
        parents=tuple(parents),
        centroid=check.vector(item.get("centroid"), f"{path}.centroid"),
        size=check.vector(item.get("size"), f"{path}.size"),
        confidence={k: float(v) for k, v in confidence.items()},
    )


def _check_cycles(instances: tuple[Instance, ...], positions: dict[str, int], check: _Checker) -> None:
    parents = {i.id: i.parents for i in instances}
    for instance in instances:
        seen, frontier = set(), list(instance.parents)
        while frontier:
            current = frontier.pop()
            if current == instance.id:
                raise check.fail(f"instances[{positions[instance.id]}].parents", f"`{instance.id}` is inside itself through its parents; parents "
                                                                                 "must form a tree")
            if current not in seen:
                seen.add(current)
                frontier.extend(parents.get(current, ()))


def _agent(data: Any, positions: dict[str, int], instances: tuple[Instance, ...], ontology: Ontology, check: _Checker) -> Agent:
    check.typed(data, dict, "agent", "an object with `position`, `heading` and `holding`")
    extra = set(data) - {"position", "heading", "holding"}
    if extra:
        key = sorted(extra)[0]
        raise check.fail(f"agent.{key}", f"unknown field{did_you_mean(key, ['position', 'heading', 'holding'])}")
    heading = data.get("heading", 0.0)
    if not _is_number(heading):
        raise check.fail("agent.heading", f"expected a number of degrees, found {_describe(heading)}")
    holding = data.get("holding")
    if holding is not None:
        check.typed(holding, str, "agent.holding", "an instance id or null")
        if holding not in positions:
            raise check.fail("agent.holding", f"no instance `{holding}`{did_you_mean(holding, positions)}")
        held = instances[positions[holding]]
        if held.parents:
            raise check.fail("agent.holding", f"`{holding}` is held but also sits in `{held.parents[0]}`; an object in hand has no parents (remove "
                                              "them or set holding to null)")
        if not ontology.affords(held.class_name, "pickupable"):
            raise check.fail("agent.holding", f"`{holding}` is a {held.class_name}, which cannot be picked up")
    return Agent(check.vector(data.get("position"), "agent.position"), float(heading), holding)


def read_world_json(path: Path) -> Any:
    """The parsed JSON of a world-state file; unreadable or malformed files are one clear error."""
    return read_json(path, WorldStateError, "world-state file")


def load_world(path: Path, ontology: Ontology) -> WorldState:
    """Read and validate a world-state file."""
    return world_from_dict(read_world_json(path), ontology, str(path))


def load_world_and_domain(path: Path, domain: str | Path | None = None) -> tuple[DomainSpec, WorldState]:
    """Read a world-state file and the domain it names (its `domain` field, unless `domain` is given).

    The field is a built-in domain's name or a folder, relative to the world-state file (`".."` for an
    example inside its domain folder).
    """
    data = read_world_json(path)
    named = data.get("domain", "teach") if isinstance(data, dict) else "teach"
    named = named if isinstance(named, str) else "teach"
    beside = path.parent / named
    spec = load_domain(domain or (beside.resolve() if (beside / "domain.pddl").is_file() else named))
    return spec, world_from_dict(data, spec.ontology, str(path))


def world_to_dict(world: WorldState) -> dict[str, Any]:
    """The JSON form; fields at their defaults are left out to keep files small and readable."""
    instances = []
    for i in world.instances:
        entry: dict[str, Any] = {"id": i.id, "class": i.class_name}
        if not i.observed:
            entry["observed"] = False
        if i.states:
            entry["states"] = dict(sorted(i.states.items()))
        if i.parents:
            entry["parents"] = list(i.parents)
        if i.centroid is not None:
            entry["centroid"] = [round(v, 3) for v in i.centroid]
        if i.size is not None:
            entry["size"] = [round(v, 3) for v in i.size]
        if i.confidence:
            entry["confidence"] = dict(sorted(i.confidence.items()))
        instances.append(entry)
    agent: dict[str, Any] = {"heading": world.agent.heading, "holding": world.agent.holding}
    if world.agent.position is not None:
        agent["position"] = [round(v, 3) for v in world.agent.position]
    return {"schema_version": SCHEMA_VERSION, "domain": world.domain, "agent": agent, "instances": instances}


def save_world(world: WorldState, path: Path) -> None:
    atomic_write(path, json.dumps(world_to_dict(world), indent=1) + "\n")
