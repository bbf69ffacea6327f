"""Edge-preserving smoothing of a depth frame before it is unprojected: each reading becomes the mean of the
readings near it in the image that show the same detection (or no detection) and lie at about its depth.

A depth sensor's error is mostly independent from pixel to pixel; unsmoothed, every object's box grows by
two or three times the error wherever its most extreme readings fall (at 3 m and 2% error, 12 to 18 cm on each
side), the union of its boxes over frames grows further, and a stray reading in front of the furniture blocks
the floor cells the agent must stand on. Averaging over a window of N readings divides the error by about
sqrt(N); keeping to one mask and one surface (readings within TOLERANCE of each other) keeps the edges of
objects where they are.

How much to smooth is read from the frame itself: the relative second differences of neighbouring readings
of one mask along the rows are the error times sqrt(6) wherever the surface is flat or evenly sloped (the
slope cancels), so their median is a robust estimate of the error. A frame whose error is under NOISE_FLOOR
is left as it is (a few centimetres at 3 m are below what boxes and the navigation grid can tell); above it,
the window is the smallest that brings the error down to RESIDUAL.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

TOLERANCE = 0.1
"""Largest difference between two readings, as a share of their mean, for them to be one surface."""
NOISE_FLOOR = 0.01
"""Estimated error (a share of the depth) under which a frame is not smoothed."""
RESIDUAL = 0.005
"""The error (a share of the depth) that smoothing aims at: the window has about (RESIDUAL / error)^-2 readings."""
MAX_RADIUS = 4
ROW_STEP = 8
"""Every ROW_STEP-th row gives the second differences of the error estimate (thousands of them are plenty)."""
_SPREAD: float = 0.6745 * np.sqrt(6.0)
"""The median of |a + c - 2b| over independent readings of error e is e times this."""


def labels_at(pixels: Sequence[np.ndarray], shape: tuple[int, ...]) -> np.ndarray:
    """Per pixel the index of the last mask covering it, -1 where none does; the masks given as the flat indices of
    their pixels (`np.flatnonzero`: a write of each mask's pixels costs less than a pass over the frame per mask)."""
    labels = np.full(shape, -1, dtype=np.int32)
    flat = labels.reshape(-1)
    for k, where in enumerate(pixels):
        flat[where] = k
    return labels


def depth_error(depth: np.ndarray, labels: np.ndarray) -> float:
    """The depth's relative error estimated from the frame: the median relative second difference along the rows
    over triples of readings of one label (0 when there are none)."""
    d = depth[::ROW_STEP].astype(np.float64)  # a tiny reading would overflow a float32 ratio
    lab = labels[::ROW_STEP]
    left, centre, right = d[:, :-2], d[:, 1:-1], d[:, 2:]
    same = (lab[:, :-2] == lab[:, 1:-1]) & (lab[:, 1:-1] == lab[:, 2:]) & (left > 0) & (centre > 0) & (right > 0)
    if not same.any():
        return 0.0
    middle = centre[same]
    second = np.abs(left[same] + right[same] - 2 * middle) / middle
    return median(second) / _SPREAD


def median(values: np.ndarray) -> float:
    """np.median of a non-empty 1-D array, to the bit (the mean of the two middle values of an even count), at a
    third of its cost: one partition, without np.median's generic reduction."""
    n = len(values)
    half = n // 2
    if n % 2:
        return float(np.partition(values, half)[half])
    low, high = np.partition(values, (half - 1, half))[half - 1:half + 1].tolist()
    return (low + high) / 2


def smoothing_radius(error: float) -> int:
    """The radius that brings an estimated relative depth error down to about RESIDUAL (0 under NOISE_FLOOR):
    a window of 2r + 1 readings along each axis divides the error by about 2r + 1."""
    if error <= NOISE_FLOOR:
        return 0
    return min(MAX_RADIUS, int(np.ceil((error / RESIDUAL - 1) / 2)))


def smooth_depth(depth: np.ndarray, labels: np.ndarray, radius: int, tolerance: float = TOLERANCE) -> np.ndarray:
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
