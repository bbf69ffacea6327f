"""Incidental pick-ups and moves: what a real TEACh driver does on the way that nobody asked for, added to the
oracle's reference actions before a gold step (`run_oracle(..., incidentals=...)`).

Three kinds, counted in TEACh's shared train split (docs/episodes.md): an object cleared out of the
receptacle the next step uses (a salt shaker out of the sink before rinsing), the next step's own object put
on a counter first (the apple before it is sliced, the plate out of the cabinet, a knife picked up and put
down unused), and an unrelated object nearby picked up and put back or elsewhere. Every move leaves the task's
goal conditions as they were (checked on the world before it is made and in the simulator after) and never
takes an object that a gold step has handled (`Incidentals.protected`), so no completed step is undone.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace
from enum import Enum
from typing import Any

from danli_plan.domain import DomainSpec
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal
from danli_plan.tasks.families import GoalStatus
from danli_plan.world import Instance, WorldState, horizontal_distance


class IncidentalKind(Enum):
    """What an incidental move does."""

    MOVE_ASIDE = "move-aside"
    """Objects cleared out of the receptacle the next step uses, onto a surface."""
    SET_DOWN = "set-down"
    """The next step's own object (the whole to slice, the dish, the slicing tool) put on a surface first."""
    LOOK = "look"
    """An unrelated object near the agent picked up and put back, or put on a surface."""


# Runs of incidental pick-ups in the 18 train instances (docs/episodes.md): 11 of never-named objects (most
# clearing a sink, a few picked up and put down), 20 of the task's own objects set down on the way.
KIND_WEIGHTS = {IncidentalKind.MOVE_ASIDE: 8, IncidentalKind.SET_DOWN: 20, IncidentalKind.LOOK: 3}
MAX_CLEARED = 3  # objects one MOVE_ASIDE clears (TEACh's clearing runs hold 2.5 on average)
NEARBY_M = 2.5  # how far from the agent a LOOK object may be
PUT_BACK = 0.5  # the share of moves that put the object back where it was (when that is a surface)
SURFACE_TRIES = 3  # surfaces tried, nearest first, before the object goes back where it was


@dataclass(frozen=True)
class IncidentalMove:
    """One incidental move as done: the object, where it was and where it went (None when it was not put
    down elsewhere), and the actions `[start, end)` of the run that did it."""

    kind: IncidentalKind
    instance: str
    source: str | None
    destination: str | None
    start: int
    end: int

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind.value, "instance": self.instance, "from": self.source, "to": self.destination,
                "actions": [self.start, self.end]}


@dataclass
class Incidentals:
    """The incidental moves of one episode: the probability per gold step, the seeded draws, the task's goal
    check (a move must leave it as it was) and the objects gold steps handled (never moved)."""

    probability: float
    rng: random.Random
    goal: Callable[[WorldState], GoalStatus]
    protected: set[str] = field(default_factory=set)
    moved: set[str] = field(default_factory=set)

    def choose(self, sim: Simulator, subgoal: Subgoal, domain: DomainSpec,
               avoid: frozenset[str] | set[str]) -> tuple[IncidentalKind, list[str]] | None:
        """Whether to move something before `subgoal`, and what: one draw per step, then a kind among those
        with a candidate (by KIND_WEIGHTS); None for no move."""
        if self.rng.random() >= self.probability or sim.holding is not None:
            return None
        world = sim.world()
        options = {kind: found for kind in IncidentalKind
                   if (found := self._candidates(kind, sim, world, subgoal, domain, avoid))}
        if not options:
            return None
        kinds = sorted(options, key=lambda k: k.value)
        kind = self.rng.choices(kinds, weights=[KIND_WEIGHTS[k] for k in kinds])[0]
        objects = options[kind]
        if kind is IncidentalKind.MOVE_ASIDE:
            return kind, objects[:MAX_CLEARED]
        return kind, [self.rng.choice(objects)]

    def destinations(self, sim: Simulator, ident: str, domain: DomainSpec) -> list[str]:
        """Where to put the object down, in order: back on the surface it came from (PUT_BACK of the time, when
        it came from one), else the nearest other surfaces it fits on."""
        world = sim.world()
        instance = world.by_id[ident]
        near = surfaces(world, instance, domain)
        parent = instance.parents[0] if instance.parents else None
        if parent in near and self.rng.random() < PUT_BACK:
            return [parent]
        return [s for s in near if s != parent and self.neutral(world, ident, s)][:SURFACE_TRIES]

    def _candidates(self, kind: IncidentalKind, sim: Simulator, world: WorldState, subgoal: Subgoal,
                    domain: DomainSpec, avoid: frozenset[str] | set[str]) -> list[str]:
        step = {i for i in (subgoal.patient, subgoal.destination) if i is not None}
        if kind is IncidentalKind.MOVE_ASIDE:
            found = [i.id for r in _step_receptacles(world, subgoal, domain) for i in _children(world, r)]
        elif kind is IncidentalKind.SET_DOWN:
            tools = set(domain.predicates[subgoal.predicate].tools) if subgoal.predicate == domain.slice_predicate else set()
            classes = tools | {c for name in step if name not in world.by_id and domain.ontology.has_class(name)
                               for c in domain.ontology.members(name)}
            found = [i for i in sorted(step) if i in world.by_id]
            found += [i.id for i in world.instances if i.class_name in classes]
        else:
            pose = world.agent.position
            found = [i.id for i in world.instances if i.id not in step and pose is not None and i.centroid is not None
                     and horizontal_distance(pose, i.centroid) <= NEARBY_M]
        return [i for i in dict.fromkeys(found) if (i not in step or kind is IncidentalKind.SET_DOWN)
                and self.movable(sim, i, domain, avoid, world)]

    def movable(self, sim: Simulator, ident: str, domain: DomainSpec, avoid: frozenset[str] | set[str],
                world: WorldState | None = None) -> bool:
        """An object that can be picked up in the open, holds nothing, no gold step handled, and whose move to
        one of the nearest other surfaces leaves the goal conditions as they are (`world`: the simulator's, when
        already at hand)."""
        world = world or sim.world()
        instance = world.by_id.get(ident)
        if instance is None:
            return False
        house = sim.house
        if (ident in self.protected | self.moved | avoid or not instance.parents
                or not domain.ontology.affords(instance.class_name, "pickupable")
                or house.children(ident) or house.enclosed(ident) or house.locked(ident)):
            return False
        others = [s for s in surfaces(world, instance, domain) if s != instance.parents[0]][:SURFACE_TRIES]
        return any(self.neutral(world, ident, s) for s in others)

    def neutral(self, world: WorldState, ident: str, destination: str) -> bool:
        """Whether moving `ident` onto `destination` leaves the task's goal conditions as they are."""
        moved = replace(world, instances=tuple(replace(i, parents=(destination,)) if i.id == ident else i
                                               for i in world.instances))
        return same_goal(self.goal(world), self.goal(moved))

    def handled(self, idents: Iterable[str]) -> None:
        """Record objects a gold step picked up: their places are the step's doing."""
        self.protected.update(idents)


def same_goal(a: GoalStatus, b: GoalStatus) -> bool:
    """Whether two goal checks count the same conditions met and missing, on the same objects."""
    return (a.satisfied, a.total, sorted(a.unsatisfied)) == (b.satisfied, b.total, sorted(b.unsatisfied))


def as_seen_from(world: WorldState, before: WorldState) -> WorldState:
    """`world` with the agent where it stood in `before`: TEACh's count breaks ties between equal objects by the
    distance to the agent, so a goal check after a walk compares with one before only from the same place."""
    return replace(world, agent=before.agent)


def surfaces(world: WorldState, instance: Instance, domain: DomainSpec) -> list[str]:
    """The free surfaces (counters, tables) the instance can be put on, nearest to it first."""
    fits = domain.ontology.classes[instance.class_name].receptacles
    found = [s for s in world.instances if s.class_name in domain.free_surfaces and s.class_name in fits and s.centroid]
    if instance.centroid is None:
        return sorted(s.id for s in found)
    return [s.id for s in sorted(found, key=lambda s: (horizontal_distance(instance.centroid, s.centroid), s.id))]  # type: ignore[arg-type]


def _step_receptacles(world: WorldState, subgoal: Subgoal, domain: DomainSpec) -> list[str]:
    """The receptacles the step puts things in: its destination, or the receptacles among its predicate's tools
    (the sink basin of a rinse, the pan of a cooking)."""
    if subgoal.destination is not None and subgoal.destination in world.by_id:
        return [subgoal.destination]
    spec = domain.predicates.get(subgoal.predicate)
    tools = set(spec.tools) if spec is not None and subgoal.predicate != domain.slice_predicate else set()
    return sorted(i.id for i in world.instances if i.class_name in tools and domain.ontology.affords(i.class_name, "receptacle"))


def _children(world: WorldState, receptacle: str) -> list[Instance]:
    return sorted((i for i in world.instances if i.parents and i.parents[0] == receptacle), key=lambda i: i.id)
