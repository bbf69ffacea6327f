"""The camera of a frame, as the grounding needs it: the centre, a ray per pixel, and projection of world
points to pixels.

The camera model is the one the environment puts into every observation (danli_plan.camera.Camera); this
module fixes it at one pose for one frame size.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from danli_plan.camera import Camera, basis
from danli_plan.environment import Observation, Pose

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
    ray_columns: np.ndarray
    """The rays as (3, h * w) contiguous x, y and z components (row-major pixels), for per-axis arithmetic."""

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
    rays, columns = _rays(camera, shape, pose.heading, pose.pitch)
    return FrameCamera(camera.origin(pose), basis(pose.heading, pose.pitch), rays, shape[0] / 2 / camera.tan_half, columns)


@lru_cache(maxsize=64)
def _rays(camera: Camera, shape: tuple[int, int], heading: int, pitch: int) -> tuple[np.ndarray, np.ndarray]:
    """The camera's pixel rays at a heading and pitch, and their components as contiguous columns (read-only):
    headings and pitches repeat, so the transposition is made once."""
    rays, _ = camera.pixel_rays(shape[0], shape[1], Pose(0.0, 0.0, heading, pitch))
    columns = np.ascontiguousarray(rays.reshape(-1, 3).T)
    columns.setflags(write=False)
    return rays, columns
