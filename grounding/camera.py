"""The camera of a frame, as the grounding needs it: the centre, a ray per pixel, and projection of world
points to pixels.

The camera model is the one the environment puts into every observation (danli_plan.camera.Camera); this
module fixes it at one pose for one frame size.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from danli_plan.camera import basis
from danli_plan.environment import Observation

NEAR = 0.05


@dataclass(frozen=True)
class FrameCamera:
    """A pinhole camera at one pose: `rays` (h, w, 3) are world directions with a forward component of 1, so
    a planar depth times a ray is the point seen."""

    origin: np.ndarray
    rotation: np.ndarray
    """3x3, columns the camera's right, up and forward vectors in world coordinates."""
    rays: np.ndarray
    focal: float

    @property
    def shape(self) -> tuple[int, int]:
        return self.rays.shape[0], self.rays.shape[1]

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Rows, columns (floats, pixel units) and planar depths of world points (..., 3)."""
        c = (points - self.origin) @ self.rotation
        z = c[..., 2]
        safe = np.where(z > NEAR, z, NEAR)
        height, width = self.shape
        columns = c[..., 0] / safe * self.focal + width / 2
        rows = -c[..., 1] / safe * self.focal + height / 2
        return rows, columns, z


def frame_camera(observation: Observation, shape: tuple[int, int]) -> FrameCamera:
    """The camera that took the observation's frames of this shape (h, w)."""
    pose, camera = observation.pose, observation.camera
    rays, _ = camera.pixel_rays(shape[0], shape[1], pose)
    return FrameCamera(camera.origin(pose), basis(pose.heading, pose.pitch), rays, shape[0] / 2 / camera.tan_half)
