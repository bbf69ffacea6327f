"""The viewer's recorder: an executor Observer that, told of each trace event as the agent runs, keeps which
subgoal, plan and plan step the agent is on and the recovery decisions it meets, and after every action
snapshots what the agent believes (instance table, pose, map) and sees (frames) into a StepRecord.

It reads the executor as it is at that moment and never acts; the true instances come from the environment's
`world()` where it has one (the built-in simulator), else the map shows beliefs only.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from danli_plan.agent.executor import Executor
from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.navigator import Navigator
from danli_plan.environment import Observation
from danli_plan.sim.png import class_colour, depth_rgb, segmentation_rgb
from danli_plan.subgoal import instance_class
from danli_plan.viewer.images import ImageStore, downsample
from danli_plan.viewer.layers import MapLayer, MapLayerSource, occupancy_layer
from danli_plan.viewer.records import (
    ActionRecord,
    BelievedInstance,
    Change,
    ChangeKind,
    EpisodeTrace,
    GoalReport,
    LayerRef,
    RecoveryRecord,
    StateBelief,
    StepRecord,
    SubgoalRecord,
    SubgoalStatus,
    TrueInstance,
)
from danli_plan.world import Instance

MAX_FRAME_SIDE = 128
"""Frames are downsampled to this many pixels on their longer side."""


@dataclass
class _Attempt:
    """A subgoal being worked on: its latest plan and how far the agent got in it."""

    subgoal: str
    plan: tuple[str, ...] = ()
    executing: int | None = None
    next_step: int = 0
    target: str | None = None


class Recorder:
    """Implements danli_plan.agent.executor.Observer; `trace` assembles the episode when the run is over."""

    def __init__(self, max_frame_side: int = MAX_FRAME_SIDE) -> None:
        self.max_frame_side = max_frame_side
        self.images = ImageStore()
        self.steps: list[StepRecord] = []
        self.extent: tuple[float, float, float, float] | None = None
        self._attempts: list[_Attempt] = []
        self._subgoals: list[SubgoalRecord] = []
        self._recoveries: list[RecoveryRecord] = []
        self._notes: list[str] = []
        self._exception: dict[str, Any] = {}
        self._first_seen: dict[str, int] = {}
        self._classes: set[str] = set()

    def notice(self, event: dict[str, Any], executor: Executor) -> None:
        kind = event["event"]
        attempt = self._attempts[-1] if self._attempts else None
        if kind in ("start", "action"):
            self.steps.append(self._snapshot(event, executor))
        elif kind == "subgoal":
            self._attempts.append(_Attempt(event["subgoal"]))
            self._subgoals.append(SubgoalRecord(event["subgoal"], SubgoalStatus.ACTIVE, bool(event["nested"])))
        elif kind == "plan" and attempt is not None:
            attempt.plan, attempt.executing, attempt.next_step, attempt.target = tuple(event["steps"]), None, 0, None
            self._notes.append(f"plan {event['status']} for {event['subgoal']}: {len(event['steps'])} step(s)"
                               + (f" ({event['message']})" if event["message"] else ""))
        elif kind == "execute" and attempt is not None:
            attempt.executing, attempt.next_step = attempt.next_step, attempt.next_step + 1
            attempt.target = event["args"][-1] if event["action"] == executor.domain.goto_action and event["args"] else None
        elif kind == "exception":
            self._exception = event
        elif kind == "decision":
            self._recoveries.append(RecoveryRecord(
                event["error"], event["action"], event["target"], self._exception.get("detail", ""), event["strategy"],
                event["reason"], tuple((question, bool(answer)) for question, answer in event["path"])))
        elif kind == "outcome":
            self._finish_subgoal(event)
        elif kind == "found":
            self._notes.append(f"found {event['instance']} for {event['searched']}")
        elif kind == "bound":
            self._notes.append(f"{event['subgoal']} means {event['bound']} here")
        elif kind == "unbound":
            self._notes.append(f"trying {event['subgoal']} with any instance: {event['reason']}")
        elif kind == "limit":
            self._notes.append(f"episode ended: {event['message']}")
            self._subgoals = [replace(s, status=SubgoalStatus.FAILED, reason=event["message"]) if s.status is SubgoalStatus.ACTIVE else s
                              for s in self._subgoals]
            self._attempts = []

    def _finish_subgoal(self, event: dict[str, Any]) -> None:
        status = SubgoalStatus.ACHIEVED if event["achieved"] else SubgoalStatus.FAILED
        for n in range(len(self._subgoals) - 1, -1, -1):
            record = self._subgoals[n]
            if record.subgoal == event["subgoal"] and record.status is SubgoalStatus.ACTIVE:
                self._subgoals[n] = replace(record, status=status, reason=event.get("reason", ""))
                break
        if self._attempts:
            self._attempts.pop()

    def _snapshot(self, event: dict[str, Any], executor: Executor) -> StepRecord:
        actor = executor.actor
        memory, observation = actor.memory, actor.observation
        index = int(event["step"])
        action = None
        if event["event"] == "action":
            point = event["point"]
            action = ActionRecord(event["action"], event["target"], (float(point[0]), float(point[1])) if point else None,
                                  bool(event["success"]), event["reason"])
        if observation is not None and observation.floor_plan is not None and self.extent is None:
            self.extent = tuple(float(v) for v in observation.floor_plan.extent)  # type: ignore[assignment]
        attempt = self._attempts[-1] if self._attempts else None
        target = attempt.target if attempt is not None else None
        centroid = memory.instances[target].centroid if target in memory.instances else None
        frame, depth = self._frames(observation, memory)
        believed = self._believed(memory, index)
        previous = self.steps[-1].believed if self.steps else ()
        record = StepRecord(
            index=index, action=action, subgoal=attempt.subgoal if attempt else None, plan=attempt.plan if attempt else (),
            plan_step=attempt.executing if attempt else None, pose=memory.pose, holding=memory.holding, nav_target=target,
            nav_point=(centroid[0], centroid[2]) if centroid is not None else None, frame=frame, depth=depth,
            layers=tuple(self._layer(layer) for layer in _map_layers(executor)), believed=believed,
            truth=_truth(executor.actor.env), changes=changes_between(previous, believed), subgoals=tuple(self._subgoals),
            recoveries=tuple(self._recoveries), notes=tuple(self._notes))
        self._recoveries, self._notes = [], []
        self._classes.update(i.class_name for i in record.believed)
        self._classes.update(i.class_name for i in record.truth)
        return record

    def _frames(self, observation: Observation | None, memory: WorldMemory) -> tuple[str | None, str | None]:
        if observation is None or observation.segmentation is None or observation.depth is None:
            return None, None
        small = replace(observation, segmentation=downsample(observation.segmentation, self.max_frame_side),
                        depth=downsample(observation.depth, self.max_frame_side))
        classes = {i: _class_of(i, memory) for i in observation.segment_ids}
        self._classes.update(classes.values())
        return self.images.add(segmentation_rgb(small, classes, outlines=True)), self.images.add(depth_rgb(small))

    def _layer(self, layer: MapLayer) -> LayerRef:
        return LayerRef(layer.name, self.images.add(layer.rgb), layer.origin, layer.cell)

    def _believed(self, memory: WorldMemory, index: int) -> tuple[BelievedInstance, ...]:
        rows = []
        for ident in sorted(memory.instances):
            instance = memory.instances[ident]
            first = self._first_seen.setdefault(ident, index)
            states = tuple(StateBelief(name, bool(value), instance.confidence.get(name), (ident, name) in memory.certain)
                           for name, value in sorted(instance.states.items()))
            rows.append(BelievedInstance(ident, instance.class_name, states, tuple(instance.parents), first, *_floor(instance),
                                         excluded=ident in memory.excluded, held=memory.holding == ident))
        return tuple(rows)

    def trace(self, episode: str, task: str, settings: str, dialog: tuple[tuple[str, str], ...] = (),
              goal: GoalReport | None = None) -> EpisodeTrace:
        """The episode recorded so far, as the HTML writer reads it (events after the last action, such as a
        limit that ended the episode, go with the last step, and so do the subgoal statuses they changed)."""
        if self.steps and (self._recoveries or self._notes):
            last = self.steps[-1]
            self.steps[-1] = replace(last, recoveries=(*last.recoveries, *self._recoveries), notes=(*last.notes, *self._notes),
                                     subgoals=tuple(self._subgoals))
            self._recoveries, self._notes = [], []
        palette = tuple((name, "#{:02x}{:02x}{:02x}".format(*class_colour(name))) for name in sorted(self._classes))
        return EpisodeTrace(episode, task, settings, tuple(dialog), tuple(self.steps), dict(self.images.images), self.extent, goal, palette)


def _class_of(ident: str, memory: WorldMemory) -> str:
    known = memory.instances.get(ident)
    return known.class_name if known is not None else instance_class(ident) or ident.split("_")[0]


def _floor(instance: Instance) -> tuple[tuple[float, float] | None, tuple[float, float] | None]:
    position = (round(instance.centroid[0], 3), round(instance.centroid[2], 3)) if instance.centroid is not None else None
    size = (round(instance.size[0], 3), round(instance.size[2], 3)) if instance.size is not None else None
    return position, size


def _map_layers(executor: Executor) -> tuple[MapLayer, ...]:
    """The perception's own map where it offers one, else the motion layer's, else the navigator's grid."""
    for source in (executor.actor.perception, executor.motion):
        if isinstance(source, MapLayerSource):
            return tuple(source.map_layers())
    motion, observation = executor.motion, executor.actor.observation
    if isinstance(motion, Navigator) and observation is not None and observation.floor_plan is not None:
        return (occupancy_layer(motion.grid(executor.actor), observation.floor_plan.inside),)
    return ()


def _truth(env: object) -> tuple[TrueInstance, ...]:
    world = getattr(env, "world", None)
    if not callable(world):
        return ()
    return tuple(TrueInstance(i.id, i.class_name, *_floor(i), tuple(i.parents)) for i in sorted(world().instances, key=lambda i: i.id))


def changes_between(before: tuple[BelievedInstance, ...], after: tuple[BelievedInstance, ...]) -> tuple[Change, ...]:
    """Instances added to or removed from the table, and those whose class, states, parents, position or
    exclusion changed, with what changed."""
    old, new = {i.id: i for i in before}, {i.id: i for i in after}
    found = [Change(ident, ChangeKind.ADDED, new[ident].class_name) for ident in new if ident not in old]
    found += [Change(ident, ChangeKind.REMOVED, "no longer believed in") for ident in old if ident not in new]
    for ident in new.keys() & old.keys():
        details = _differences(old[ident], new[ident])
        if details:
            found.append(Change(ident, ChangeKind.CHANGED, "; ".join(details)))
    return tuple(sorted(found, key=lambda c: (c.id, c.kind.value)))


def _differences(a: BelievedInstance, b: BelievedInstance) -> list[str]:
    details = []
    states_a, states_b = {s.name: s.value for s in a.states}, {s.name: s.value for s in b.states}
    for name in sorted(states_a.keys() | states_b.keys()):
        if states_a.get(name) != states_b.get(name):
            details.append(f"{name} {_value(states_a.get(name))} -> {_value(states_b.get(name))}")
    if a.parents != b.parents:
        details.append(f"in/on {', '.join(a.parents) or 'nothing'} -> {', '.join(b.parents) or 'nothing'}")
    if a.position != b.position:
        details.append("moved")
    if a.excluded != b.excluded:
        details.append("excluded" if b.excluded else "no longer excluded")
    if a.held != b.held:
        details.append("picked up" if b.held else "put down")
    return details


def _value(value: bool | None) -> str:
    return "?" if value is None else str(value).lower()
