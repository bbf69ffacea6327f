"""Problems to compare planners on: world state + subgoals, or a PDDL domain/problem pair."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from danli_plan.errors import DanliError, WorldStateError
from danli_plan.files import read_json


@dataclass(frozen=True)
class SubgoalTask:
    """Subgoals on a world state (the JSON dict), compiled with the domain the world names."""

    name: str
    world: dict[str, Any]
    subgoals: tuple[str, ...]
    domain: str = "teach"
    prune: bool = True


@dataclass(frozen=True)
class PddlTask:
    name: str
    domain_path: Path
    problem_path: Path


Task = SubgoalTask | PddlTask


def load_tasks(specs: list[str], goals: list[str]) -> tuple[list[Task], list[str]]:
    """Tasks from command-line specs, and one error line per spec that cannot be read (the rest still run).

    A spec is a task file (`{"world": "kitchen.json" or {...}, "subgoals": [...], "name": ...}`), a world-state
    file (with `goals`), `domain.pddl:problem.pddl`, or a folder holding `domain.pddl` and problem files.
    """
    tasks: list[Task] = []
    errors: list[str] = []
    for spec in specs:
        try:
            tasks.extend(_load(spec, goals))
        except DanliError as error:
            errors.append(str(error))
    return tasks, errors


def _load(spec: str, goals: list[str]) -> list[Task]:
    if ":" in spec and not Path(spec).exists():
        domain, problem = spec.split(":", 1)
        return [_pddl_task(Path(problem).stem, _exists(Path(domain)), _exists(Path(problem)))]
    path = _exists(Path(spec))
    if path.is_dir():
        domain_file = _exists(path / "domain.pddl")
        problems = sorted(p for p in path.glob("*.pddl") if p.name != "domain.pddl")
        if not problems:
            raise DanliError(f"{path}: no problem files next to domain.pddl; expected e.g. {path}/p01.pddl")
        return [_pddl_task(f"{path.name}/{p.stem}", domain_file, p) for p in problems]
    data = read_json(path, DanliError, "task file")
    if not isinstance(data, dict):
        raise DanliError(f"{path}: expected a task file or a world-state file (a JSON object), found {type(data).__name__}")
    if "instances" in data:
        if not goals:
            raise DanliError(f"{path}: a world-state file needs --goal (or write a task file with `world` and `subgoals`)")
        return [SubgoalTask(path.stem, data, tuple(goals), _domain_of(data, path))]
    world = data.get("world")
    if isinstance(world, str):
        world_path = _exists(path.parent / world)
        world = read_json(world_path, WorldStateError, "world-state file")
    subgoals = data.get("subgoals")
    if not isinstance(world, dict) or not isinstance(subgoals, list) or not all(isinstance(s, str) for s in subgoals):
        raise DanliError(f"{path}: expected a task file {{\"world\": <file or world state>, \"subgoals\": [\"Mug isClean\", ...]}}")
    return [SubgoalTask(str(data.get("name", path.stem)), world, tuple(subgoals), _domain_of(world, path))]


def _pddl_task(name: str, domain: Path, problem: Path) -> PddlTask:
    """A PDDL pair checked here, so that an unreadable or malformed file is a line of its own, not a record."""
    from danli_plan.planning import read_pddl_pair

    read_pddl_pair(domain, problem)
    return PddlTask(name, domain, problem)


def _domain_of(world: dict[str, Any], path: Path) -> str:
    named = world.get("domain", "teach")
    beside = path.parent / str(named)
    return str(beside.resolve()) if (beside / "domain.pddl").is_file() else str(named)


def _exists(path: Path) -> Path:
    if not path.exists():
        raise DanliError(f"{path}: no such file or folder")
    return path
