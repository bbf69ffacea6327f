"""Search for an object nobody has seen: first look closer at the instances of the class whose states the
agent has not seen yet (small things seen from afar), then open the closed openables the class may be placed
in, and look into the open ones nobody looked into (landmarks the dialog names come first), then explore
toward one of the five farthest known objects, as DANLI did; a container the agent could not reach or open is
tried once more after an exploration. Containers go by the chance of finding the object per action spent: the
learned prior's chance of the container's class (`location_prior.py`; without one, every class alike), shared
among the known containers of that class by volume, over the walk to it plus an opening's cost (a near cabinet
before a far one of the same size, a drawer before the fridge for a fork). What counts as found is an instance
the plan did not know, or one whose states differ from what the plan assumed (a state the plan did not know it
planned as false: a mug seen dirty from nearby is news, one seen clean is not)."""

from __future__ import annotations

import math
import random
from collections import Counter
from collections.abc import Callable, Mapping

from danli_plan.agent.actor import Actor
from danli_plan.agent.landmarks import Landmarks, landmarks_for, prior_for
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.motion import Motion
from danli_plan.agent.perception import FramePerception
from danli_plan.domain import DomainSpec
from danli_plan.navigation import floor_distance
from danli_plan.world import Instance, horizontal_distance

SEARCH_STEPS = 120
"""Primitive actions one search may take before it gives up."""
FARTHEST = 5
LOOK_IN_M = 1.0
"""With frames, a low container opened from farther than this on the floor is looked into from a step closer."""
LOW_M = 1.0
"""A container whose box's top is under this (under the counter) shows its floor only from near."""
FRAGMENT_M = 0.15
"""A container whose box is under this on every side is a fragment (a drawer's edge seen from afar, 1 to 14 cm): no
place to look into, and its Face fails from every viewpoint; the drawer or cabinet it belongs to is a candidate."""
OPENING_M = 1.0
"""An opening (facing the container, looking up or down, Open) costs about as many actions as a metre's walk."""


Known = Mapping[str, Mapping[str, bool]]
"""Id -> the states the agent believed when it planned."""


def search(actor: Actor, motion: Motion, classes: frozenset[str], known: Known, landmarks: Landmarks,
           rng: random.Random, domain: DomainSpec) -> str | None:
    """The id of an instance of `classes` (or of their slices: the potato the plan would slice was sliced
    already) that is new to `known` (or whose states changed) once one is seen, or None when the search gives up."""
    memory = actor.memory
    start = actor.steps
    visited: set[str] = set()
    failed: Counter[str] = Counter()
    """Containers the agent could not reach or open: tried once more after an exploration (the map grew)."""
    roamed: set[str] = set()
    """The far instances the search explored toward (kept apart: a container that failed stays to be tried)."""
    explored = False
    wanted = classes | {domain.slices[c].slice for c in classes if c in domain.slices}

    def spotted() -> bool:
        return _found(actor, wanted, known, domain) is not None

    while actor.steps - start < SEARCH_STEPS:
        found = _found(actor, wanted, known, domain)
        if found is not None:
            return found
        unsure = _unsure(actor, classes, visited, domain)
        if unsure is not None:
            visited.add(unsure.id)
            if motion.goto(actor, unsure) is None:
                motion.face(actor, unsure)
            continue
        given_up = {ident for ident, n in failed.items() if n >= (2 if explored else 1)}
        target = _next_container(actor, classes, landmarks_for(landmarks, classes), prior_for(landmarks, classes), visited | given_up, domain)
        if target is not None:
            reached = motion.goto(actor, target, until=spotted) is None
            if spotted():
                continue  # seen on the way there
            target = memory.instances.get(target.id, target)  # as the walk showed it: its state may be known only now
            shut = _unopened(target, domain)
            look = shut or _ajar(target, memory, domain)
            faced = reached and look and motion.face(actor, target)
            if faced:
                memory.looked_into.add(target.id)  # faced from near: open already (an Open that fails), its inside shows
            if not reached or (look and not faced) or (shut and not _open(actor, motion, target.id)):
                failed[target.id] += 1
                continue
            visited.add(target.id)
            if shut:
                memory.touch(target.id)
                memory.set_state(target.id, "isOpen", True)
            if look and _frames(actor) and _found(actor, wanted, known, domain) is None and _far(actor, target):
                motion.step_closer(actor, target.id, elsewhere=False)  # its floor, not shown from afar, shows from there
            continue
        goal = explore(actor, motion, rng, visited | roamed, until=spotted)
        if goal is None:
            return _found(actor, wanted, known, domain)
        roamed.add(goal)
        explored = True
    return _found(actor, wanted, known, domain)


def explore(actor: Actor, motion: Motion, rng: random.Random, avoid: frozenset[str] | set[str] = frozenset(),
            until: Callable[[], bool] | None = None) -> str | None:
    """Walk to one of the five known instances farthest from the agent (none of `avoid`) and look around there,
    as DANLI explored; without one, look around here; a search's `until` (what it looks for is seen) ends the walk
    and the look-around. The instance walked to, or None."""
    far = _farthest(actor, set(avoid))
    if not far:
        motion.look_around(actor)
        return None
    goal = rng.choice(far)
    motion.goto(actor, goal, until=until)
    if until is None or not until():
        motion.look_around(actor)
    return goal.id


def _found(actor: Actor, classes: frozenset[str], known: Known, domain: DomainSpec) -> str | None:
    """The nearest instance of the classes that the plan did not know, or whose states differ from what the
    plan assumed: a state it did not list was planned as false, so only a state seen true is news."""
    defaults = domain.ontology.default_states

    def news(instance: Instance) -> bool:
        before = known.get(instance.id)
        if before is None:
            return True
        base = defaults(instance.class_name) if instance.class_name in domain.ontology.classes else {}
        return {**base, **before} != {**base, **instance.states}

    fresh = [i for i in actor.memory.of_class(classes) if news(i)]
    if not fresh:
        return None
    pose = actor.memory.pose
    return min(fresh, key=lambda i: horizontal_distance((pose.x, 0, pose.z), i.centroid) if i.centroid else math.inf).id


def _open(actor: Actor, motion: Motion, ident: str) -> bool:
    """Open the container in view; when the first try fails (too far: a box seen through noisy depth reaches nearer
    than the thing), step closer and try once more, as the recovery tree does for a plan's interaction, unless the
    frame of the failure shows it open (open already: a second failure would only count against the subgoal)."""
    if actor.act(motion.click(actor, "Open", ident), about=ident).success:
        return True
    instance = actor.memory.instances.get(ident)
    if instance is None or instance.states.get("isOpen", False):
        return False
    motion.step_closer(actor, ident)
    return actor.act(motion.click(actor, "Open", ident), about=ident).success


def _frames(actor: Actor) -> bool:
    return isinstance(actor.perception, FramePerception)


def _far(actor: Actor, instance: Instance) -> bool:
    """Whether the container is low (its box's top under LOW_M: the cabinets under the counter) and the agent stands
    farther than LOOK_IN_M from its box on the floor; the inside of one on the wall shows better from afar."""
    pose = actor.memory.pose
    if instance.centroid is None or instance.centroid[1] + (instance.size or (0.0, 0.0, 0.0))[1] / 2 > LOW_M:
        return False
    return floor_distance(pose.x, pose.z, instance) > LOOK_IN_M


def _container(instance: Instance, domain: DomainSpec) -> bool:
    """Whether the instance is a receptacle that opens (a cabinet, a drawer, the fridge): a place to look into."""
    ontology = domain.ontology
    return (instance.class_name in ontology.classes and ontology.affords(instance.class_name, "openable")
            and ontology.affords(instance.class_name, "receptacle"))


def _unopened(instance: Instance, domain: DomainSpec) -> bool:
    """Whether the instance is a container not known to be open: closed, or its state unseen (a perception from
    frames estimates none for a drawer seen edge-on from across the room: it is opened like a closed one)."""
    return _container(instance, domain) and not instance.states.get("isOpen", False)


def _ajar(instance: Instance, memory: WorldMemory, domain: DomainSpec) -> bool:
    """Whether the instance is a container seen open that nobody looked into: not opened by the agent's own action
    (a drawer left open from the start, its inside seen from across the room or not at all), nor looked into by a
    search before."""
    return (_container(instance, domain) and instance.states.get("isOpen", False)
            and (instance.id, "isOpen") not in memory.certain and instance.id not in memory.looked_into)


def _fragment(instance: Instance) -> bool:
    return instance.size is not None and max(instance.size) < FRAGMENT_M


def _volume(instance: Instance) -> float:
    return math.prod(instance.size) if instance.size else 0.0


def _unsure(actor: Actor, classes: frozenset[str], visited: set[str], domain: DomainSpec) -> Instance | None:
    """The nearest instance of the classes, not gone to yet, with a state its class affords that the agent does
    not know (a perception from frames estimates no states for what covers a few pixels, and one frame's estimate
    is not known): a closer look may show it."""
    ontology = domain.ontology
    unsure = [i for i in actor.memory.of_class(classes) if i.id not in visited and i.centroid is not None
              and any(not actor.memory.knows(i.id, s) for s in ontology.default_states(i.class_name))]
    return actor.memory.nearest(unsure) if unsure else None


def _next_container(actor: Actor, classes: frozenset[str], landmarks: tuple[str, ...], prior: Mapping[str, float],
                    visited: set[str], domain: DomainSpec) -> Instance | None:
    """The next place to look into (none for a class that cannot be picked up): a landmark the dialog named
    for the classes, else the closed openable not opened yet (or the open one nobody looked into; no fragment),
    of those the ontology lets one of the classes be placed in (any, for a class it gives no receptacles), with
    the most chance per action it costs to reach and open: the prior's chance of its class (1 for every class
    without a prior) times its share of the volume of the known instances of its class."""
    memory = actor.memory
    ontology = domain.ontology
    if not any(c in ontology.classes and ontology.affords(c, "pickupable") for c in classes):
        return None  # furniture is not inside anything: explore instead
    unvisited = [i for i in memory.instances.values() if i.id not in visited and i.id not in memory.excluded]
    holders = {r for c in classes if c in ontology.classes for r in ontology.classes[c].receptacles}
    named = _landmark(actor, landmarks, holders, unvisited)
    if named is not None:
        return named
    closed = [i for i in unvisited if (_unopened(i, domain) or _ajar(i, memory, domain)) and not i.states.get("isToggled")
              and (not holders or i.class_name in holders) and not _fragment(i)]
    here = (memory.pose.x, 0.0, memory.pose.z)
    volumes: dict[str, float] = {}
    for instance in memory.instances.values():
        volumes[instance.class_name] = volumes.get(instance.class_name, 0.0) + _volume(instance)

    def worth(instance: Instance) -> float:
        walk = horizontal_distance(here, instance.centroid) if instance.centroid else math.inf
        if not prior:
            return _volume(instance) / (walk + OPENING_M)
        share = _volume(instance) / volumes[instance.class_name] if volumes[instance.class_name] > 0 else 0.0
        return prior.get(instance.class_name, 0.0) * share / (walk + OPENING_M)
    return max(closed, key=worth) if closed else None


def _landmark(actor: Actor, landmarks: tuple[str, ...], holders: set[str], unvisited: list[Instance]) -> Instance | None:
    """An unvisited instance of the first named receptacle class the object may be in: the one nearest an
    instance of a class named after it (`in the cabinet near the fridge`), else the nearest to the agent."""
    for rank, cls in enumerate(landmarks):
        if holders and cls not in holders:
            continue
        candidates = [i for i in unvisited if i.class_name == cls and i.centroid is not None]
        if not candidates:
            continue
        anchors = [i.centroid for i in actor.memory.instances.values() if i.class_name in landmarks[rank + 1:] and i.centroid]
        if not anchors:
            return actor.memory.nearest(candidates)
        return min(candidates, key=lambda i: min(horizontal_distance(i.centroid, a) for a in anchors))  # type: ignore[arg-type]
    return None


def _farthest(actor: Actor, visited: set[str]) -> list[Instance]:
    """The five known instances farthest from the agent that the search has not gone to yet."""
    pose = actor.memory.pose
    placed = [i for i in actor.memory.instances.values() if i.centroid is not None and i.id not in visited and not i.parents]
    placed.sort(key=lambda i: -horizontal_distance((pose.x, 0, pose.z), i.centroid))  # type: ignore[arg-type]
    return placed[:FARTHEST]
