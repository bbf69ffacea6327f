"""A ray caster over axis-aligned boxes: instance segmentation and depth frames of the egocentric view.

Each box is intersected only with the rays of the pixels its projection covers (numpy slab test per box),
and a depth buffer keeps the nearest hit. The room's outer walls, floor and ceiling are the inside of one
box. A hollow box (an open container) is hit at its far side, so what stands inside it shows.
"""

from __future__ import annotations

import math

import numpy as np

from danli_plan.environment import Pose
from danli_plan.sim.camera import box_view_rects, camera_origin, pixel_rays


def render(pose: Pose, size: tuple[int, int], lo: np.ndarray, hi: np.ndarray, labels: np.ndarray, hollow: np.ndarray,
           room_lo: np.ndarray, room_hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Segmentation (h, w) int32 holding each pixel's box label (-1 where walls, floor or ceiling show) and
    planar depth (h, w) float32 in metres."""
    height, width = size
    _, (ix, iy, iz) = pixel_rays(height, width, pose.heading, pose.pitch)
    ox, oy, oz = camera_origin(pose)
    depth = np.minimum(np.minimum(_exit(room_lo[0] - ox, room_hi[0] - ox, ix), _exit(room_lo[1] - oy, room_hi[1] - oy, iy)),
                       _exit(room_lo[2] - oz, room_hi[2] - oz, iz))
    segmentation = np.full((height, width), -1, dtype=np.int32)
    if len(lo):
        in_view, rects = box_view_rects(pose, lo, hi, width / height)
        rows = np.clip(np.floor(rects[:, 0] * height), 0, height).astype(int), np.clip(np.ceil(rects[:, 2] * height), 0, height).astype(int)
        columns = np.clip(np.floor(rects[:, 1] * width), 0, width).astype(int), np.clip(np.ceil(rects[:, 3] * width), 0, width).astype(int)
        rel_lo, rel_hi = lo - (ox, oy, oz), hi - (ox, oy, oz)
        for k in np.flatnonzero(in_view & (rows[0] < rows[1]) & (columns[0] < columns[1])):
            window = slice(rows[0][k], rows[1][k]), slice(columns[0][k], columns[1][k])
            (ax, ay, az), (bx, by, bz) = rel_lo[k], rel_hi[k]
            wx, wy, wz = ix[window], iy[window], iz[window]
            x1, x2, y1, y2, z1, z2 = ax * wx, bx * wx, ay * wy, by * wy, az * wz, bz * wz
            near = np.maximum(np.maximum(np.minimum(x1, x2), np.minimum(y1, y2)), np.minimum(z1, z2))
            far = np.minimum(np.minimum(np.maximum(x1, x2), np.maximum(y1, y2)), np.maximum(z1, z2))
            t = far if hollow[k] else near
            region = depth[window]
            closer = (far >= near) & (t > 0) & (t < region)
            np.copyto(region, t, where=closer)
            np.copyto(segmentation[window], labels[k], where=closer)
    return segmentation, depth.astype(np.float32)


def _exit(a: float, b: float, inverse: np.ndarray) -> np.ndarray:
    """Per pixel, the distance at which a ray from inside the slab [a, b] (relative to the camera) leaves it."""
    return np.maximum(a * inverse, b * inverse)


def cast(origin: np.ndarray, direction: np.ndarray, lo: np.ndarray, hi: np.ndarray, hollow: np.ndarray) -> tuple[int, float]:
    """The index of the first box a single ray hits and the distance along it (-1, inf when none), by the
    same rule as `render`."""
    if not len(lo):
        return -1, math.inf
    safe = np.where(np.abs(direction) < 1e-12, 1e-12, direction)
    inv = 1.0 / safe
    a, b = (lo - origin) * inv, (hi - origin) * inv
    near = np.minimum(a, b).max(axis=1)
    far = np.maximum(a, b).min(axis=1)
    t = np.where(hollow, far, near)
    hit = (far >= near) & (t > 0)
    if not hit.any():
        return -1, math.inf
    t = np.where(hit, t, np.inf)
    k = int(np.argmin(t))
    return k, float(t[k])
