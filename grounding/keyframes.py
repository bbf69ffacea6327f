"""Which frames the grounded perception grounds (keyframes): consecutive frames of a walk overlap heavily (a
0.25 m step shows almost what the step before showed), while a turn, a look or an interaction changes the
view or the world. So a frame after a move is grounded only once the camera has moved `distance` metres since
the last grounded frame at the same heading and pitch; every other frame is grounded. A skipped frame stays
the latest one and is grounded when the agent asks what it shows (GroundedPerception.refresh: before a click,
a facing test, at the end of a walk, before a plan), so no decision reads a view the agent is not in. The
default grounds a walk only where it turns, looks or ends (KEYFRAME_DISTANCE; its figures in docs/grounding.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from danli_plan.agent.perception import KEYFRAME_DISTANCE, check_keyframe_distance
from danli_plan.environment import Action, Pose
from danli_plan.navigation import MOVES


@dataclass(frozen=True)
class KeyframeSettings:
    """`distance`: metres the camera must move, at the heading and pitch of the last grounded frame, before a
    frame after a move is grounded (0: every frame; inf: a walk's frames only where it turns, looks or ends)."""

    distance: float = KEYFRAME_DISTANCE

    def __post_init__(self) -> None:
        check_keyframe_distance(self.distance)


class Keyframes:
    """The schedule of one episode: told of each action and each grounded frame, says whether a frame is due."""

    def __init__(self, settings: KeyframeSettings | None = None) -> None:
        self.settings = settings or KeyframeSettings()
        self.last: Pose | None = None
        """The pose of the last grounded frame."""
        self.changed = True
        """Whether an action other than a move came since the last grounded frame."""

    def acted(self, action: Action) -> None:
        """An action was sent: anything but a move may change the world or the view."""
        if action.name not in MOVES:
            self.changed = True

    def due(self, pose: Pose) -> bool:
        """Whether the frame seen from `pose` is to be grounded now."""
        last = self.last
        if self.changed or last is None or self.settings.distance <= 0:
            return True
        if pose.heading != last.heading or pose.pitch != last.pitch:
            return True
        return math.hypot(pose.x - last.x, pose.z - last.z) >= self.settings.distance - 1e-6

    def grounded(self, pose: Pose) -> None:
        """A frame seen from `pose` was grounded."""
        self.last, self.changed = pose, False
