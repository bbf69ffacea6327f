"""Depth + camera pose to a point cloud: the world point seen at every pixel with a depth reading."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from grounding.camera import FrameCamera


@dataclass(frozen=True, eq=False)
class PointCloud:
    """World points of one frame as (3, h * w) columns (x, y, z; row-major pixels); `valid` (h, w) marks
    pixels with a reading (depth > 0)."""

    camera: FrameCamera
    depth: np.ndarray
    columns: np.ndarray
    valid: np.ndarray

    @property
    def points(self) -> np.ndarray:
        """The points as (h, w, 3) (a view of the columns)."""
        return np.moveaxis(self.columns.reshape(3, *self.depth.shape), 0, -1)

    def of(self, mask: np.ndarray) -> np.ndarray:
        """The points (n, 3) under a pixel mask that have a reading."""
        return self.columns[:, self.pixels(mask)].T

    def pixels(self, mask: np.ndarray) -> np.ndarray:
        """Flat indices (row-major) of the pixels under a mask that have a reading: the mask's points are these
        columns (a 2-D mask on (h, w, 3) points costs ten times more)."""
        return (mask.reshape(-1) & self.valid.reshape(-1)).nonzero()[0]

    def readings(self, masks: Sequence[np.ndarray]) -> list[np.ndarray]:
        """Per mask given as flat pixel indices (sorted: its `np.flatnonzero`), those that have a reading: the
        mask's `pixels` (the frame's validity flattened once for all masks)."""
        valid = self.valid.reshape(-1)
        return [pixels[valid[pixels]] for pixels in masks]


def point_cloud(camera: FrameCamera, depth: np.ndarray) -> PointCloud:
    """Unproject a planar depth frame (metres; 0 where there is no reading) through the camera's rays."""
    planar = depth.astype(np.float64).reshape(-1)
    columns = np.empty((3, depth.size))
    for axis in range(3):  # per axis: numpy broadcasts over a trailing axis of 3 slowly
        np.multiply(camera.ray_columns[axis], planar, out=columns[axis])
        columns[axis] += camera.origin[axis]
    return PointCloud(camera, depth, columns, depth > 0)
