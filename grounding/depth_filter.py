"""Edge-preserving smoothing of a depth frame before it is unprojected: each reading becomes the mean of the
readings near it in the image that show the same detection (or no detection) and lie at about its depth.

A depth sensor's error is mostly independent from pixel to pixel; unsmoothed, every object's box grows by
two or three times the error wherever its most extreme readings fall (at 3 m and 2% error, 12 to 18 cm on each
side), the union of its boxes over frames grows further, and a stray reading in front of the furniture blocks
the floor cells the agent must stand on. Averaging over a window of N readings divides the error by about
sqrt(N); keeping to one mask and one surface (readings within TOLERANCE of each other) keeps the edges of
objects where they are.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

RADIUS = 2
"""Pixels on each side along a row, then along a column, that a reading is averaged with (a 5x5 window)."""
TOLERANCE = 0.1
"""Largest difference between two readings, as a share of their mean, for them to be one surface."""


def labels_of(masks: Sequence[np.ndarray], shape: tuple[int, ...]) -> np.ndarray:
    """Per pixel the index of the last mask covering it, -1 where none does."""
    labels = np.full(shape, -1, dtype=np.int32)
    for k, mask in enumerate(masks):
        np.copyto(labels, k, where=mask)  # cheaper than labels[mask] = k
    return labels


def smooth_depth(depth: np.ndarray, labels: np.ndarray, radius: int = RADIUS, tolerance: float = TOLERANCE) -> np.ndarray:
    """The depth (h, w; 0: no reading, kept as it is) smoothed along rows, then along columns: a reading takes
    the mean of those within `radius` pixels of the same label whose difference from it is at most `tolerance`
    of their mean."""
    if radius <= 0:
        return depth
    smoothed = depth.astype(np.float32)
    for axis in (1, 0):
        smoothed = _pass(smoothed, labels, radius, tolerance, axis)
    return smoothed


def _pass(depth: np.ndarray, labels: np.ndarray, radius: int, tolerance: float, axis: int) -> np.ndarray:
    """One direction of smooth_depth. The test of a pair is symmetric, so each shift serves both neighbours; a
    reading never passes the test with a missing one (0), and missing ones stay 0."""
    total = depth.copy()
    count = np.ones(depth.shape, dtype=np.float32)
    size = depth.shape[axis]
    for shift in range(1, min(radius, size - 1) + 1):
        near = [slice(None)] * 2
        far = [slice(None)] * 2
        near[axis], far[axis] = slice(0, size - shift), slice(shift, size)
        a, b = depth[tuple(near)], depth[tuple(far)]
        same = (labels[tuple(near)] == labels[tuple(far)]) & (np.abs(a - b) <= (0.5 * tolerance) * (a + b))
        total[tuple(near)] += same * b
        total[tuple(far)] += same * a
        count[tuple(near)] += same
        count[tuple(far)] += same
    return total / count
