"""A ray caster over axis-aligned boxes: instance segmentation and depth frames of the egocentric view.

Each box is intersected only with the rays of the pixels its projection covers (numpy slab test per box),
and a depth buffer keeps the nearest hit. The room's outer walls, floor and ceiling are the inside of one
box. A hollow box (an open container) is hit at its far side, so what stands inside it shows.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from danli_plan.camera import Camera
from danli_plan.environment import Pose

SMALL = 400  # boxes whose image covers at most this many pixels are drawn together
TIE = 1e-6
"""Metres within which two boxes are hit at the same distance (faces that touch)."""


def render(camera: Camera, pose: Pose, size: tuple[int, int], lo: np.ndarray, hi: np.ndarray, labels: np.ndarray, hollow: np.ndarray,
           room_lo: np.ndarray, room_hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Segmentation (h, w) int32 holding each pixel's box label (-1 where walls, floor or ceiling show) and
    planar depth (h, w) float32 in metres, for a frame of `size` (h, w)."""
    height, width = size
    _, (ix, iy, iz) = camera.pixel_rays(height, width, pose)
    ox, oy, oz = camera.origin(pose)
    depth = np.minimum(np.minimum(_exit(room_lo[0] - ox, room_hi[0] - ox, ix), _exit(room_lo[1] - oy, room_hi[1] - oy, iy)),
                       _exit(room_lo[2] - oz, room_hi[2] - oz, iz)).astype(np.float32)
    segmentation = np.full((height, width), -1, dtype=np.int32)
    if len(lo):
        in_view, (r0, r1, c0, c1), nearest = _pixel_rects(camera, pose, size, lo, hi)
        area = (r1 - r0) * (c1 - c0)
        drawn = in_view & (r1 > r0) & (c1 > c0)
        rel_lo, rel_hi = lo - (ox, oy, oz), hi - (ox, oy, oz)
        big = np.flatnonzero(drawn & (area > SMALL))
        for k in big[np.argsort(nearest[big], kind="stable")]:  # near first, so far ones may be skipped
            window = slice(r0[k], r1[k]), slice(c0[k], c1[k])
            region = depth[window]
            if nearest[k] >= region.max():
                continue  # hidden behind what is drawn already
            (ax, ay, az), (bx, by, bz) = rel_lo[k].astype(np.float32), rel_hi[k].astype(np.float32)
            wx, wy, wz = ix[window], iy[window], iz[window]
            x1, x2, y1, y2, z1, z2 = ax * wx, bx * wx, ay * wy, by * wy, az * wz, bz * wz
            near = np.maximum(np.maximum(np.minimum(x1, x2), np.minimum(y1, y2)), np.minimum(z1, z2))
            far = np.minimum(np.minimum(np.maximum(x1, x2), np.maximum(y1, y2)), np.maximum(z1, z2))
            t = far if hollow[k] else near
            closer = (far >= near) & (t > 0) & (t < region)
            np.copyto(region, t, where=closer)
            np.copyto(segmentation[window], labels[k], where=closer)
        small = np.flatnonzero(drawn & (area <= SMALL))
        if len(small):
            _draw_small(small, r0, c0, c1, area, rel_lo, rel_hi, hollow, labels, (ix, iy, iz), depth, segmentation)
    return segmentation, depth


def _pixel_rects(camera: Camera, pose: Pose, size: tuple[int, int], lo: np.ndarray, hi: np.ndarray
                 ) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]:
    """Per box: whether it is in view, the pixel rows and columns [r0, r1) x [c0, c1) its image covers, and
    the planar depth of its nearest corner."""
    height, width = size
    in_view, rects, nearest = camera.box_view_rects(pose, lo, hi)
    r0 = np.clip(np.floor(rects[:, 0] * height), 0, height).astype(np.int64)
    r1 = np.clip(np.ceil(rects[:, 2] * height), 0, height).astype(np.int64)
    c0 = np.clip(np.floor(rects[:, 1] * width), 0, width).astype(np.int64)
    c1 = np.clip(np.ceil(rects[:, 3] * width), 0, width).astype(np.int64)
    return in_view, (r0, r1, c0, c1), nearest


def draw_order(camera: Camera, pose: Pose, size: tuple[int, int], lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Per box, the rank `render` draws it in (boxes covering many pixels first, nearest first; a box drawn
    later shows only where it is strictly nearer): what a ray shows where two boxes' faces touch."""
    _, (r0, r1, c0, c1), nearest = _pixel_rects(camera, pose, size, lo, hi)
    return np.lexsort((nearest, (r1 - r0) * (c1 - c0) <= SMALL)).argsort()


def _draw_small(small: np.ndarray, r0: np.ndarray, c0: np.ndarray, c1: np.ndarray, area: np.ndarray, rel_lo: np.ndarray,
                rel_hi: np.ndarray, hollow: np.ndarray, labels: np.ndarray, inverse: tuple[np.ndarray, np.ndarray, np.ndarray],
                depth: np.ndarray, segmentation: np.ndarray) -> None:
    """Boxes covering few pixels, all at once: one slab test over every (box, pixel) pair, then the nearest
    hit per pixel."""
    counts = area[small]
    box = np.repeat(small, counts)
    local = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    span = (c1 - c0)[box]
    width = depth.shape[1]
    flat = (r0[box] + local // span) * width + c0[box] + local % span  # the pixels, as flat indices of the frame
    near = np.full(len(box), -np.inf)
    far = np.full(len(box), np.inf)
    for axis in range(3):
        inv = inverse[axis].take(flat)
        a, b = rel_lo[box, axis] * inv, rel_hi[box, axis] * inv
        np.maximum(near, np.minimum(a, b), out=near)
        np.minimum(far, np.maximum(a, b), out=far)
    t = np.where(hollow[box], far, near)
    hit = (far >= near) & (t > 0) & (t < depth.take(flat))
    if not hit.any():
        return
    flat, t, box = flat[hit], t[hit], box[hit]
    order = np.lexsort((t, flat))
    first = order[np.flatnonzero(np.diff(flat[order], prepend=-1))]
    depth.reshape(-1)[flat[first]] = t[first]
    segmentation.reshape(-1)[flat[first]] = labels[box[first]]


def _exit(a: float, b: float, inverse: np.ndarray) -> np.ndarray:
    """Per pixel, the distance at which a ray from inside the slab [a, b] (relative to the camera) leaves it."""
    return np.maximum(np.float32(a) * inverse, np.float32(b) * inverse)


def cast(origin: np.ndarray, direction: np.ndarray, lo: np.ndarray, hi: np.ndarray, hollow: np.ndarray,
         order: Callable[[np.ndarray], np.ndarray] | None = None) -> tuple[int, float]:
    """The index of the first box a single ray hits and the distance along it (-1, inf when none), by the
    same rule as `render`; where boxes are hit at the same distance (an open pot's inner bottom on the
    burner's top), the one `order` (box indices -> draw ranks, `draw_order`) ranks first."""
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
    ties = np.flatnonzero(t <= t[k] + TIE)
    if order is not None and len(ties) > 1:
        k = int(ties[np.argmin(order(ties))])
    return k, float(t[k])
