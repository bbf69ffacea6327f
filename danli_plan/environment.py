"""The `Environment` protocol: what an agent needs of a world it acts in (the built-in simulator, AI2-THOR).

Actions are TEACh's: navigation by name, interactions addressed by a point (y, x) in [0, 1] of the egocentric
view as in TEACh, or by instance id for oracle use. `step` never raises on a bad action: it fails with a reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from danli_plan.camera import Camera
from danli_plan.floor_plan import FloorPlan
from danli_plan.world import Instance

NAVIGATION_ACTIONS = ("Forward", "Backward", "Turn Left", "Turn Right", "Look Up", "Look Down", "Pan Left", "Pan Right")
INTERACTION_ACTIONS = ("Pickup", "Place", "Open", "Close", "ToggleOn", "ToggleOff", "Slice", "Pour")
TEACH_ACTIONS = ("Stop", *NAVIGATION_ACTIONS, *INTERACTION_ACTIONS)


@dataclass(frozen=True)
class Action:
    """One agent action: a TEACh action name, and for interactions a view point or an instance id."""

    name: str
    point: tuple[float, float] | None = None
    instance: str | None = None


@dataclass(frozen=True)
class Pose:
    """The agent on the floor grid: x and z in metres, heading in degrees (0, 90, 180, 270), camera pitch in
    degrees (positive looks down)."""

    x: float
    z: float
    heading: int = 0
    pitch: int = 0


@dataclass(frozen=True)
class Observation:
    """What the agent perceives after a step.

    `segmentation` holds, per pixel, an index into `segment_ids` (-1 for walls, floor and nothing); `depth` is in
    metres. Both are None when the environment renders no frames. `visible` lists the instances in view with
    their true states, for oracle perception. `camera` describes the camera the frames (and view points) are
    taken with; `floor_plan` is the room's outline where the environment knows it (None: map it from depth).
    """

    pose: Pose
    holding: str | None
    visible: tuple[Instance, ...] = ()
    segment_ids: tuple[str, ...] = ()
    segmentation: np.ndarray | None = None
    depth: np.ndarray | None = None
    extras: dict[str, object] = field(default_factory=dict)
    camera: Camera = field(default_factory=Camera)
    floor_plan: FloorPlan | None = None


@dataclass(frozen=True)
class StepResult:
    """The outcome of one action: whether it succeeded, and if not a short reason (`too far`, `hand full`)."""

    observation: Observation
    success: bool
    reason: str | None = None


@runtime_checkable
class Environment(Protocol):
    """A world the agent acts in. `reset` starts the episode and returns the first observation."""

    def reset(self) -> Observation: ...

    def step(self, action: Action) -> StepResult: ...

    def observation(self) -> Observation: ...
