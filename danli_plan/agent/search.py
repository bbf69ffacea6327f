"""Search for an object nobody has seen: first open the largest closed openables (landmarks the dialog
names come first), then explore toward one of the five farthest known objects, as DANLI did."""

from __future__ import annotations

import math
import random

from danli_plan.agent.actor import Actor
from danli_plan.agent.motion import Motion
from danli_plan.domain import DomainSpec
from danli_plan.world import Instance, horizontal_distance

SEARCH_STEPS = 120
"""Primitive actions one search may take before it gives up."""
FARTHEST = 5


def search(actor: Actor, motion: Motion, classes: frozenset[str], known: set[str], landmarks: tuple[str, ...],
           rng: random.Random, domain: DomainSpec) -> str | None:
    """The id of an instance of `classes` not in `known` once one is seen, or None when the search gives up."""
    memory = actor.memory
    start = actor.steps
    visited: set[str] = set()
    while actor.steps - start < SEARCH_STEPS:
        found = _found(actor, classes, known)
        if found is not None:
            return found
        target = _next_container(actor, landmarks, visited, domain)
        if target is not None:
            visited.add(target.id)
            if (motion.goto(actor, target) is None and _is_closed(target) and motion.face(actor, target)
                    and actor.act(motion.click(actor, "Open", target.id), about=target.id).success):
                memory.touch(target.id)
                memory.set_state(target.id, "isOpen", True)
            continue
        far = _farthest(actor, visited)
        if not far:
            motion.look_around(actor)
            return _found(actor, classes, known)
        goal = rng.choice(far)
        visited.add(goal.id)
        motion.goto(actor, goal)
        motion.look_around(actor)
    return _found(actor, classes, known)


def _found(actor: Actor, classes: frozenset[str], known: set[str]) -> str | None:
    fresh = [i for i in actor.memory.of_class(classes) if i.id not in known]
    if not fresh:
        return None
    pose = actor.memory.pose
    return min(fresh, key=lambda i: horizontal_distance((pose.x, 0, pose.z), i.centroid) if i.centroid else math.inf).id


def _is_closed(instance: Instance) -> bool:
    return "isOpen" in instance.states and not instance.states["isOpen"]


def _volume(instance: Instance) -> float:
    return math.prod(instance.size) if instance.size else 0.0


def _next_container(actor: Actor, landmarks: tuple[str, ...], visited: set[str], domain: DomainSpec) -> Instance | None:
    """The next place to look into: a named landmark, else the largest closed openable not opened yet."""
    memory = actor.memory
    unvisited = [i for i in memory.instances.values() if i.id not in visited and i.id not in memory.excluded]
    named = [i for i in unvisited if i.class_name in landmarks]
    if named:
        return named[0]
    affords = domain.ontology.affords
    closed = [i for i in unvisited if affords(i.class_name, "openable") and affords(i.class_name, "receptacle") and _is_closed(i)
              and not i.states.get("isToggled")]
    return max(closed, key=_volume) if closed else None


def _farthest(actor: Actor, visited: set[str]) -> list[Instance]:
    """The five known instances farthest from the agent that the search has not gone to yet."""
    pose = actor.memory.pose
    placed = [i for i in actor.memory.instances.values() if i.centroid is not None and i.id not in visited and not i.parents]
    placed.sort(key=lambda i: -horizontal_distance((pose.x, 0, pose.z), i.centroid))  # type: ignore[arg-type]
    return placed[:FARTHEST]
