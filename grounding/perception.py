"""The Perception the agent uses with frames: a Detector's per-frame detections grounded into the instance
table (grounding.grounder), mirrored into the agent's WorldMemory, so that the agent plans and acts on the
grounding's ids. It is told the outcome of each action the agent sends (`acted`), so that what the agent
picked up, put down or sliced is known before the next frame is matched. Not every frame is grounded: a
frame of a walk that shows about what the last grounded one showed waits until the agent asks about it
(grounding.keyframes).

An unusable frame (no depth, wrong shapes, NaN or negative depth, a detection the ontology does not know)
is logged and treated as seeing nothing.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field, replace

import numpy as np

from danli_plan.agent.action_effects import changeable, held_argument
from danli_plan.agent.memory import WorldMemory
from danli_plan.detection import (
    DepthSource,
    Detection,
    DetectionError,
    Detector,
    LabelledDetector,
    StateAccuracy,
    check_detections,
    check_frame,
)
from danli_plan.domain import DomainSpec
from danli_plan.environment import Action, Observation, Pose, StepResult
from danli_plan.navigation import OccupancyGrid
from danli_plan.ontology import Ontology
from danli_plan.plan import PlanStep
from danli_plan.subgoal import instance_class
from danli_plan.world import WorldState
from grounding.camera import frame_camera
from grounding.evaluation import PerceptionFigures, PerceptionTracker
from grounding.grounder import FrameResult, Grounder, GroundingSettings
from grounding.keyframes import Keyframes, KeyframeSettings
from grounding.states import calibrated

log = logging.getLogger(__name__)

SEEN_FROM = 8
"""Poses kept per instance from which grounded frames showed it (the latest)."""


@dataclass
class FrameTimes:
    """CPU seconds spent per frame (one core: other processes on the machine do not count): in the
    detector, and in the grounding. The calling thread's clock: the process clock sums over numpy's threads
    and took milliseconds a call on the development machine."""

    detection: list[float] = field(default_factory=list)
    grounding: list[float] = field(default_factory=list)
    pixels: int = 0


class GroundedPerception:
    """Implements the agent's Perception protocol (danli_plan.agent.perception) from frames."""

    def __init__(self, detector: Detector, ontology: Ontology, settings: GroundingSettings | None = None,
                 depth: DepthSource | None = None, keyframes: KeyframeSettings | None = None,
                 domain: DomainSpec | None = None) -> None:
        self.detector, self.ontology, self.domain = detector, ontology, domain
        self.depth_source = depth if depth is not None else (detector if isinstance(detector, DepthSource) else None)
        self.grounder = Grounder(ontology, settings or GroundingSettings())
        self.times = FrameTimes()
        self.last: FrameResult | None = None
        self.unusable = 0
        self.tracker = PerceptionTracker() if isinstance(detector, LabelledDetector) else None
        self._started = False
        self._moved: set[str] = set()
        """Ids the agent's actions moved since the last frame: their records change without a sighting."""
        self.keyframes = Keyframes(keyframes)
        self.seen = 0
        """Frames observed, grounded or not (`times` has one entry per grounded usable frame)."""
        self._pending: tuple[WorldMemory, Observation, int] | None = None
        """The latest frame when the schedule skipped it: grounded as soon as something asks what it shows."""
        self._seen_from: dict[str, dict[Pose, None]] = {}
        """Id -> the poses (keys, in order) from which grounded frames showed it since the agent last moved it
        (latest last)."""
        self._memory: WorldMemory | None = None
        """The memory the frames update: what the agent believed when it acted (the conditions of the effects)."""

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        memory.pose, self._memory = observation.pose, memory
        if not self._started:
            self._started = True
            if observation.holding and memory.holding is None:
                held = self.grounder.held(instance_class(observation.holding) or observation.holding.split("_")[0])
                memory.observe(self.grounder.instance(held), step)
                memory.picked_up(held)
        self.seen += 1
        self._pending = None
        if not self.keyframes.due(observation.pose):
            self._pending = (memory, observation, step)
            return []
        return self._ground(memory, observation, step)

    def refresh(self) -> None:
        """Ground the latest frame now if the schedule skipped it (the agent is about to decide on what it shows)."""
        if self._pending is not None:
            pending, self._pending = self._pending, None
            self._ground(*pending)

    def _ground(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        start = time.thread_time()
        try:
            depth = self._depth(observation)
            detections = self.detector.detect(observation)
            check_detections(detections, depth.shape, self.ontology)
            detections = self._calibrated(detections)
        except DetectionError as error:
            log.warning("step %d: frame unusable, seeing nothing: %s", step, error)
            self.unusable += 1
            self.last = None
            self.grounder.masks = {}
            return []
        middle = time.thread_time()
        self.keyframes.grounded(observation.pose)  # an unusable frame is not: the next one is grounded
        certain: dict[str, dict[str, bool]] = {}
        for (ident, state), value in memory.certain.items():
            certain.setdefault(ident, {})[state] = value
        result = self.grounder.observe(observation.pose, frame_camera(observation, depth.shape), depth, detections, step, certain)
        for ident in result.removed:
            memory.forget(ident)
        for ident in sorted(result.changed | self._moved):  # one order whatever the hash seed: runs repeat
            if ident in self.grounder.table:
                memory.observe(self.grounder.instance(ident, certain.get(ident)), step)
        self._moved = set()
        if self.tracker is not None and isinstance(self.detector, LabelledDetector):
            self.tracker.frame(self.detector.truth, result.assigned, [area / depth.size for area in result.areas])
        self.times.detection.append(middle - start)
        self.times.grounding.append(time.thread_time() - middle)
        self.times.pixels = int(depth.size)
        self.last = result
        pose = observation.pose
        for ident in self.grounder.masks:
            poses = self._seen_from.setdefault(ident, {})
            poses.pop(pose, None)
            poses[pose] = None
            if len(poses) > SEEN_FROM:
                del poses[next(iter(poses))]
        return [i for i in result.assigned if i is not None]

    def _calibrated(self, detections: list[Detection]) -> list[Detection]:
        """The detections with their state scores as the probabilities the fusion takes them for (grounding.states)."""
        accuracy = self.detector.state_accuracy if isinstance(self.detector, StateAccuracy) else None
        return [Detection(d.class_name, d.mask, d.score, {s: calibrated(p, accuracy(s) if accuracy else None) for s, p in d.states.items()})
                if d.states else d for d in detections]  # built, not `replace`d: a third of the cost

    def _depth(self, observation: Observation) -> np.ndarray:
        depth = check_frame(self.depth_source.depth(observation) if self.depth_source is not None else observation.depth)
        size = observation.camera.image_size
        if size is not None and tuple(size) != depth.shape:
            raise DetectionError(f"observation.depth: expected the camera's image size {tuple(size)}, found shape {depth.shape}")
        segmentation = observation.segmentation
        if segmentation is not None and segmentation.shape != depth.shape:
            raise DetectionError(f"observation.segmentation: expected the depth frame's shape {depth.shape}, found {segmentation.shape}")
        return depth

    def acted(self, action: Action, result: StepResult, target: str | None) -> None:
        """The outcome of an action the agent sent about `target` (an id of the grounding)."""
        self.keyframes.acted(action)
        if not result.success or target is None:
            return
        self.grounder.unsettle(self._changeable(action.name, target))
        if action.name == "Pickup":
            self.grounder.picked_up(target)
            self._moved.add(target)
            self._seen_from.pop(target, None)
        elif action.name == "Place":
            carried = [i.id for i in self.grounder.table.instances.values() if i.carried]
            for ident in carried:
                self.grounder.put(ident, target)
                self._seen_from.pop(ident, None)
            self._moved.update(carried)
        elif action.name == "Slice":
            self.grounder.sliced(target)

    def _changeable(self, name: str, target: str) -> set[tuple[str, str]]:
        """The states the agent's action on `target` may have changed, by the domain's effects read where the
        agent believed things were when it acted; without the domain, or for an action it does not know, every
        state of the target."""
        memory = self._memory
        found = None
        if self.domain is not None and memory is not None:
            args = [target]
            if (held := held_argument(self.domain, name)) is not None and memory.holding is not None:
                args.insert(held, memory.holding)  # Place's item before its receptacle, Slice's knife after its target
            found = changeable(self.domain, memory.world_state(self.domain.name), PlanStep(name, tuple(args)))
        if found is not None:
            return found
        instance = self.grounder.table.instances.get(target)
        return {(target, state) for state in instance.belief.evidence} if instance is not None else set()

    def figures(self, truth: WorldState, held: str | None) -> PerceptionFigures | None:
        """The grounding's figures against the true world at the end (None without a LabelledDetector);
        `held` is the true id of what the agent holds."""
        if self.tracker is None:
            return None
        grounded = [self.grounder.instance(i) for i in self.grounder.table.instances if not self.grounder.table[i].gone]
        carried = {i.id for i in self.grounder.table.instances.values() if i.carried} | ({held} if held else set())
        times = self.times.grounding
        figures = self.tracker.figures(grounded, truth, carried, 1000 * sum(times) / len(times) if times else 0.0, len(times))
        return replace(figures, frames_seen=self.seen)

    # -- what the motion layer asks ----------------------------------------------------------------
    def sees(self, ident: str) -> bool:
        """Whether the latest frame showed the instance."""
        self.refresh()
        return ident in self.grounder.masks

    def point_on(self, ident: str) -> tuple[float, float] | None:
        """A view point (y, x) in [0, 1] inside the instance's mask in the latest frame (the mask pixel nearest
        the mask's centre of mass); None when that frame did not show it."""
        self.refresh()
        mask = self.grounder.masks.get(ident)
        if mask is None:
            return None
        rows, columns = np.nonzero(mask)
        if not len(rows):
            return None
        k = int(np.argmin((rows - rows.mean()) ** 2 + (columns - columns.mean()) ** 2))
        height, width = mask.shape
        return float((rows[k] + 0.5) / height), float((columns[k] + 0.5) / width)

    def class_votes(self, ident: str) -> dict[str, int]:
        """Class -> the frames whose detection matched with the instance reported that class (ClassEvidence)."""
        instance = self.grounder.table.instances.get(ident)
        return dict(instance.votes) if instance is not None else {}

    def look_alike_classes(self) -> dict[str, frozenset[str]]:
        """Class -> the classes that look like it, as the grounding matches them (ClassEvidence)."""
        return self.grounder.alike

    def seen_from(self, ident: str) -> tuple[Pose, ...]:
        """The poses from which grounded frames showed the instance since the agent last moved it (latest last)."""
        return tuple(self._seen_from.get(ident, ()))

    def occupancy(self) -> OccupancyGrid | None:
        """The navigation grid from what the grounded frames showed so far (None before the first usable frame):
        a wall a skipped frame of a walk showed is met a frame later."""
        return self.grounder.floor.grid() if self.grounder.floor is not None else None
