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


def point_cloud(camera: FrameCamera, depth: np.ndarray) -> PointCloud:
    """Unproject a planar depth frame (metres; 0 where there is no reading) through the camera's rays."""
    points = camera.rays * depth[..., None] + camera.origin
    return PointCloud(camera, depth, points, depth > 0)
