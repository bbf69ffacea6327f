"""Perception behind a protocol: an observation in, updates of the agent's WorldMemory out.

`OraclePerception` trusts the simulator's list of visible instances; `NoisyPerception` wraps any perception
with seeded noise (missed detections, wrong states); `grounded` (grounding/, imported when asked for) builds
the agent's world from depth and a Detector's masks. A perception that grounds frames itself is a
`FramePerception`: it also keeps the navigation map, says what the latest frame showed of each instance,
hears the outcome of every action the agent sends, and may leave a frame of a walk ungrounded until asked. One
whose classes are evidence is a `ClassEvidence`: it says how many frames reported each class (agent/verify.py).
"""

from __future__ import annotations

import importlib
import math
import random
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from danli_plan.agent.memory import WorldMemory
from danli_plan.environment import Action, Observation, Pose, StepResult
from danli_plan.errors import DanliError
from danli_plan.navigation import OccupancyGrid
from danli_plan.registry import Entry, Registry
from danli_plan.subgoal import instance_class
from danli_plan.world import Instance, WorldState

if TYPE_CHECKING:
    from danli_plan.domain import DomainSpec

KEYFRAME_DISTANCE = math.inf
"""The default of `--keyframe-distance` (grounding.keyframes): a walk's frames grounded only where it turns, looks
or ends. On 200 generated unseen episodes it grounded 45% of the frames, kept the SR within one or two episodes
of every frame's with the default noise and none, and raised it by 11 points with DANLI-like noise (fewer noisy
frames, fewer identity switches): docs/grounding.md."""


class FrameSettingsError(DanliError):
    """A setting of a perception from frames out of range."""


def check_keyframe_distance(metres: float) -> float:
    """`metres` when it is a keyframe distance (>= 0; inf grounds a walk only where it turns, looks or ends)."""
    if math.isnan(metres) or metres < 0:
        raise FrameSettingsError(f"keyframe distance: expected metres >= 0 (or inf), found {metres:g}; hint: 0 grounds every frame")
    return metres


NOISY_STATES = ("isDirty", "isToggled", "isOpen", "isCooked", "isFilledWithLiquid", "isSliced")


@runtime_checkable
class Perception(Protocol):
    """Turns an observation into updates of the agent's memory; returns the ids it reported."""

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]: ...


@runtime_checkable
class FramePerception(Perception, Protocol):
    """A perception that grounds frames itself (its ids are its own, not the environment's)."""

    def acted(self, action: Action, result: StepResult, target: str | None) -> None:
        """The outcome of an action the agent sent about `target` (an id of this perception)."""

    def sees(self, ident: str) -> bool:
        """Whether the latest frame showed the instance."""

    def refresh(self) -> None:
        """Ground the latest frame now if it was left ungrounded (the agent is about to decide on what it shows)."""

    def point_on(self, ident: str) -> tuple[float, float] | None:
        """A view point (y, x) in [0, 1] inside the instance's mask in the latest frame, or None."""

    def occupancy(self) -> OccupancyGrid | None:
        """The navigation grid from what the frames showed (None before the first usable frame)."""

    def seen_from(self, ident: str) -> tuple[Pose, ...]:
        """The poses from which grounded frames showed the instance since the agent last moved it (latest last)."""

    def figures(self, truth: WorldState, held: str | None) -> Any:
        """Figures of the perception itself against the environment's true world, or None."""


@runtime_checkable
class ClassEvidence(Protocol):
    """A perception whose classes are evidence, not facts (a detector confuses look-alike classes): it says how
    many frames reported each class of an instance, and which classes it may take for one another
    (danli_plan.agent.verify)."""

    def class_votes(self, ident: str) -> Mapping[str, int]:
        """Class -> the frames whose detection of the instance reported that class (empty for an unknown id)."""

    def look_alike_classes(self) -> Mapping[str, frozenset[str]]:
        """Class -> the classes that look like it (danli_plan.detection.look_alike_classes)."""


class OraclePerception:
    """The simulator's visible instances with their true states, classes and positions."""

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        memory.pose = observation.pose
        memory.holding = observation.holding
        for instance in observation.visible:
            memory.observe(instance, step)
        held = observation.holding
        if held and held not in memory.instances:  # held since before the agent looked: known by its id only
            memory.instances[held] = Instance(held, instance_class(held) or held.split("_")[0])
        if held:
            memory.picked_up(held)
        return [i.id for i in observation.visible]


@dataclass
class NoisyPerception:
    """Another perception with noise: each visible instance is missed with `miss_rate`, and each of its
    states in NOISY_STATES is reported flipped with `state_error_rate`; seeded, so runs repeat."""

    inner: Perception
    miss_rate: float = 0.1
    state_error_rate: float = 0.05
    seed: int = 0

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)

    def update(self, memory: WorldMemory, observation: Observation, step: int) -> list[str]:
        kept = []
        for instance in observation.visible:
            if self.rng.random() < self.miss_rate:
                continue
            kept.append(self._perturb(instance))
        return self.inner.update(memory, replace(observation, visible=tuple(kept)), step)

    def _perturb(self, instance: Instance) -> Instance:
        states = dict(instance.states)
        for state in NOISY_STATES:
            if state in states and self.rng.random() < self.state_error_rate:
                states[state] = not states[state]
        return replace(instance, states=states) if states != dict(instance.states) else instance


@dataclass(frozen=True)
class FrameSettings:
    """What a perception from frames is built with: the detector (a DETECTORS name or `package.module:Class`),
    its noise (danli_plan.sim.detector_noise: a preset with optional field=value settings), and the metres the
    camera moves on a walk between two grounded frames (grounding.keyframes; 0: every frame)."""

    detector: str = "simulator"
    noise: str = "default"
    keyframe_distance: float = KEYFRAME_DISTANCE


def _grounded(seed: int, frames: FrameSettings | None = None, domain: DomainSpec | None = None) -> Perception:
    from danli_plan.detection import DETECTORS, largest_extents, look_alikes
    from danli_plan.domain import load_domain

    try:
        module = importlib.import_module("grounding.perception")
    except ImportError as error:
        raise DanliError(f"perception `grounded` needs the grounding package (grounding/ with scipy): {error}") from None
    frames = frames or FrameSettings()
    domain = domain or load_domain("teach")
    settings = importlib.import_module("grounding.grounder").GroundingSettings(
        look_alikes=look_alikes(domain.folder), largest_extent=largest_extents(domain.folder))
    detector = DETECTORS.create(frames.detector, seed, frames.noise, domain)
    keyframes = importlib.import_module("grounding.keyframes").KeyframeSettings(frames.keyframe_distance)
    perception: Perception = module.GroundedPerception(detector, domain.ontology, settings, keyframes=keyframes, domain=domain)
    return perception


PERCEPTIONS: Registry[Perception] = Registry(
    "perception", "danli.perceptions", Perception, "`update(memory, observation, step)` (the danli Perception protocol)", [
        Entry("oracle", "the simulator's visible instances", lambda seed, **_: OraclePerception()),
        Entry("noisy", "missed detections and wrong states, seeded", lambda seed, **_: NoisyPerception(OraclePerception(), seed=seed)),
        Entry("grounded", "depth and a detector's masks grounded into a voxel map and instance table (grounding/; "
              "--detector, --detector-noise)", _grounded),
    ])
"""Perceptions by name; each factory takes the episode's seed (a `package.module:Class` is called as `Class(seed)`);
the built-ins also take the frame settings and the domain."""


BUILTIN_PERCEPTIONS = ("oracle", "noisy", "grounded")


def make_perception(name: str, seed: int = 0, frames: FrameSettings | None = None, domain: DomainSpec | None = None) -> Perception:
    """A perception by registry name (`oracle`, `noisy`, `grounded`, `package.module:Class`), seeded per episode."""
    if name in BUILTIN_PERCEPTIONS:
        return PERCEPTIONS.create(name, seed, frames=frames, domain=domain)
    return PERCEPTIONS.create(name, seed)
