"""Depth + camera pose to a point cloud: the world point seen at every pixel with a depth reading."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from grounding.camera import FrameCamera


@dataclass(frozen=True, eq=False)
class PointCloud:
    """World points (h, w, 3) of one frame; `valid` (h, w) marks pixels with a reading (depth > 0)."""

    camera: FrameCamera
    depth: np.ndarray
    points: np.ndarray
    valid: np.ndarray

    def of(self, mask: np.ndarray) -> np.ndarray:
        """The points (n, 3) under a pixel mask that have a reading."""
        return self.points[mask & self.valid]

    def pixels(self, mask: np.ndarray) -> np.ndarray:
        """Flat indices (row-major) of the pixels under a mask that have a reading: one gather of
        `flat_points` then gives the mask's points (a 2-D mask on the (h, w, 3) points costs ten times more)."""
        return np.flatnonzero(mask.reshape(-1) & self.valid.reshape(-1))

    @property
    def flat_points(self) -> np.ndarray:
        """The points as (h * w, 3), row-major."""
        return self.points.reshape(-1, 3)


def point_cloud(camera: FrameCamera, depth: np.ndarray) -> PointCloud:
    """Unproject a planar depth frame (metres; 0 where there is no reading) through the camera's rays."""
    points = camera.rays * depth.astype(np.float64)[..., None]
    for axis in range(3):  # per axis: numpy broadcasts over a trailing axis of 3 slowly
        points[..., axis] += camera.origin[axis]
    return PointCloud(camera, depth, points, depth > 0)
