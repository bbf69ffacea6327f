"""Verify before acting, with a perception from frames: before the agent commits to an instance (picks it up,
puts something into it, slices it, pours into it), the facts the commitment rests on may be thin: its class from
few frames or a close vote with a look-alike class (a bowl seen once as a pot), a state the subgoal's goal asks
of it that the frames never showed surely enough (`unknown_states`: a plate taken for dirty and about to be
rinsed). A detector's confusions and state errors are drawn per frame, so fresh frames from where the agent
stands, in reach of the thing, both add evidence and correct it: the agent takes up to LOOKS of them (a look
down and back up) until the facts are settled, and then decides again. The oracle's facts are certain: it never
verifies.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from danli_plan.agent.actor import Actor
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.motion import Motion
from danli_plan.agent.perception import ClassEvidence, Perception
from danli_plan.agent.search import Known
from danli_plan.agent.unknown_states import Assumed
from danli_plan.environment import Action
from danli_plan.navigation import LOOK_STEP

LOOKS = 4
"""Fresh frames at most that one verification takes (two looks down and back up): three frames that agree bring
a state an estimator gets right 80% of the time to the confidence a goal's states need (memory.ASSURED)."""
COMMITMENTS = frozenset({"Pickup", "Place", "Slice", "Pour"})
"""The interactions that commit to their target for the subgoal (opening a cabinet or switching a faucet does not)."""
LOOK_ALIKES = 2
"""Instances of a look-alike class with a thin class that the agent walks up to and looks at before it searches
for a class its table holds no instance of."""
CLASS_MARGIN = 2
"""Frames by which an instance's own class must lead each of its look-alike classes for its class to be sure:
a first sighting, or one frame of each, is thin (the detector confuses 8% of detections with DANLI-like noise;
two frames that agree are both wrong about one time in 150)."""


@dataclass(frozen=True)
class Doubts:
    """What is thin about one instance before the agent acts on it."""

    ident: str
    class_name: str
    states: frozenset[str]
    """The states a goal asks of it that the agent does not know (taken against the goal)."""
    thin_class: bool
    confidence: Mapping[str, float] = field(default_factory=dict)
    """The confidence in each doubted state before the fresh frames (a frame that reports no state leaves it)."""

    def __bool__(self) -> bool:
        return bool(self.states) or self.thin_class


def class_is_thin(votes: Mapping[str, int], class_name: str, others: frozenset[str]) -> bool:
    """Whether the frames' votes leave an instance's class in doubt: its own class leads some look-alike class by
    fewer than CLASS_MARGIN frames (a class with no look-alikes is never in doubt)."""
    if not others:
        return False
    own = votes.get(class_name, 0)
    return any(own - votes.get(other, 0) < CLASS_MARGIN for other in others)


def doubts(perception: Perception, memory: WorldMemory, ident: str, assumed: Assumed,
           alike: Mapping[str, frozenset[str]]) -> Doubts | None:
    """What is thin about the instance for the plan being executed (`assumed`: the states it took against the
    goal), or None when the perception cannot say (no class evidence: the oracle) or the instance is unknown."""
    instance = memory.instances.get(ident)
    if instance is None or not isinstance(perception, ClassEvidence):
        return None
    states = frozenset(state for i, state, _ in assumed if i == ident)
    thin = class_is_thin(perception.class_votes(ident), instance.class_name, alike.get(instance.class_name, frozenset()))
    return Doubts(ident, instance.class_name, states, thin,
                  {s: instance.confidence[s] for s in states if s in instance.confidence})


def resolved(perception: Perception, memory: WorldMemory, doubt: Doubts, alike: Mapping[str, frozenset[str]],
             looks: int = 0) -> bool:
    """Whether the doubts are resolved after `looks` fresh frames: the instance left the table or changed class (the
    frames re-classed it), its class is no longer thin, and each doubted state is known as a goal's states are, or
    two frames from here reported none of them (too small a mask for the state estimator: more frames add nothing)."""
    if changed_class(memory, doubt):
        return True
    instance = memory.instances[doubt.ident]
    if doubt.thin_class and isinstance(perception, ClassEvidence) and class_is_thin(
            perception.class_votes(doubt.ident), doubt.class_name, alike.get(doubt.class_name, frozenset())):
        return False
    unseen = looks >= 2 and all(instance.confidence.get(s) == doubt.confidence.get(s) for s in doubt.states)
    return unseen or all(memory.knows(doubt.ident, state, goal=True) for state in doubt.states)


def look_again(actor: Actor, done: Callable[[int], bool], frames: int = LOOKS) -> int:
    """Fresh frames from where the agent stands, a look down and back up (up and back down at the camera's lower
    limit), until `done` (told the looks taken so far) or `frames` of them; the camera ends at the pitch it started
    from. The looks taken."""
    if actor.observation is None:
        return 0
    low, high = actor.observation.camera.pitch_limits
    start = actor.memory.pose.pitch
    away = "Look Down" if start + LOOK_STEP <= high else "Look Up" if start - LOOK_STEP >= low else None
    if away is None:
        return 0
    back = "Look Up" if away == "Look Down" else "Look Down"
    taken = 0
    while taken < frames and not done(taken):
        actor.act(Action(away if taken % 2 == 0 else back))
        taken += 1
    if taken % 2:
        actor.act(Action(back))
        taken += 1
    return taken


def take_fresh_frames(actor: Actor, doubt: Doubts, alike: Mapping[str, frozenset[str]]) -> int:
    """Fresh frames of the doubted instance from where the agent stands until its doubts are resolved (a `verify`
    trace event); the looks taken."""
    actor.trace.add("verify", target=doubt.ident, states=sorted(doubt.states), thin_class=doubt.thin_class)
    return look_again(actor, lambda looks: resolved(actor.perception, actor.memory, doubt, alike, looks))


def reclassed(actor: Actor, idents: frozenset[str], alike: Mapping[str, frozenset[str]], verified: set[str]) -> bool:
    """Before a subgoal counts as achieved on instances one of whose class is thin (a plate seen twice as a pan and
    twice as a plate, rinsed for `Pan isClean`): fresh frames of each not `verified` yet (added to it); whether they
    re-classed one (it left the table or changed class: the subgoal was not achieved on it)."""
    memory, perception = actor.memory, actor.perception
    thin = [d for ident in sorted(idents - verified)
            if (d := doubts(perception, memory, ident, frozenset(), alike)) is not None and d.thin_class]
    for doubt in thin:
        verified.add(doubt.ident)
        take_fresh_frames(actor, doubt, alike)
    return any(changed_class(memory, d) for d in thin)


def changed_class(memory: WorldMemory, doubt: Doubts) -> bool:
    """Whether fresh frames re-classed the doubted instance: it left the table or its class is another now."""
    instance = memory.instances.get(doubt.ident)
    return instance is None or instance.class_name != doubt.class_name


def look_at_look_alikes(actor: Actor, motion: Motion, cls: str, alike: Mapping[str, frozenset[str]], looked: set[str],
                        known: Known) -> str | None:
    """Before a search for a class the table holds no instance of: the nearest instances of its look-alike classes
    whose class is thin (a bowl seen once as a pot), up to LOOK_ALIKES not `looked` at yet (added to it), are walked
    up to and looked at; the nearest instance of the class new to `known` (what the plan knew) once one is seen
    (the fresh frames re-classed the look-alike), or None."""
    others = alike.get(cls)
    if not others:
        return None
    memory, perception = actor.memory, actor.perception
    for _ in range(LOOK_ALIKES):
        candidates = [i for i in memory.of_class(others) if i.id not in looked and i.id != memory.holding
                      and i.centroid is not None and (d := doubts(perception, memory, i.id, frozenset(), alike)) and d.thin_class]
        if not candidates:
            return None
        instance = memory.nearest(candidates)
        looked.add(instance.id)
        if motion.goto(actor, instance) is not None or not motion.face(actor, instance):
            continue
        take_fresh_frames(actor, Doubts(instance.id, instance.class_name, frozenset(), True), alike)
        found = [i for i in memory.of_class(frozenset({cls})) if i.id not in known]
        if found:
            return memory.nearest(found).id
    return None
