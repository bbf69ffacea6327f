"""The symbolic world model: object instances with physical states and parents, and the agent."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property

Vector = tuple[float, float, float]


def ancestors(ident: str, parents_of: Callable[[str], Iterable[str]]) -> list[str]:
    """Every receptacle that holds `ident` at any depth, nearest first along each chain; ids that
    `parents_of` does not know end a chain. One walk for every table of parents (worlds, scene builders)."""
    result: list[str] = []
    frontier = list(parents_of(ident))
    while frontier:
        current = frontier.pop()
        if current not in result:
            result.append(current)
            frontier.extend(parents_of(current))
    return result


@dataclass(frozen=True)
class Instance:
    """One object instance (`Mug_0`): its class, what is known of it, and where it sits."""

    id: str
    class_name: str
    observed: bool = True
    states: Mapping[str, bool] = field(default_factory=dict)
    parents: tuple[str, ...] = ()
    centroid: Vector | None = None
    size: Vector | None = None
    confidence: Mapping[str, float] = field(default_factory=dict)

    def state(self, name: str) -> bool:
        return bool(self.states.get(name, False))


@dataclass(frozen=True)
class Agent:
    """The agent's pose (metres, y up; heading in degrees) and the instance it holds."""

    position: Vector | None = None
    heading: float = 0.0
    holding: str | None = None


@dataclass(frozen=True)
class WorldState:
    """An object-instance table and the agent, as perception or a file describes them."""

    instances: tuple[Instance, ...]
    agent: Agent = Agent()
    domain: str = "teach"

    @cached_property
    def by_id(self) -> dict[str, Instance]:
        return {i.id: i for i in self.instances}

    @cached_property
    def children(self) -> dict[str, tuple[str, ...]]:
        """Receptacle id -> ids of the instances directly in or on it."""
        result: dict[str, list[str]] = {}
        for instance in self.instances:
            for parent in instance.parents:
                result.setdefault(parent, []).append(instance.id)
        return {k: tuple(v) for k, v in result.items()}

    def ancestors(self, ident: str) -> list[str]:
        """The receptacles that hold the instance, at any depth (ids not in the table end a chain)."""
        return ancestors(ident, lambda i: self.by_id[i].parents if i in self.by_id else ())

    def nearest_first(self, instances: Iterable[Instance]) -> list[Instance]:
        """Instances by floor distance from the agent; unknown positions last, ties in file order."""
        origin = self.agent.position
        return sorted(instances, key=lambda i: horizontal_distance(origin, i.centroid) if origin and i.centroid else float("inf"))


def horizontal_distance(a: Vector, b: Vector) -> float:
    """Distance on the floor plane (x, z), in metres."""
    return math.hypot(a[0] - b[0], a[2] - b[2])
