"""A ray caster over axis-aligned boxes: instance segmentation and depth frames of the egocentric view.

Each box is intersected only with the rays of the pixels its projection covers (numpy slab test per box),
and a depth buffer keeps the nearest hit. At the simulator's headings (multiples of 90 degrees) each of a
ray's inverse components varies along the rows or along the columns only, so a box's slab test over its
window is a test per row and one per column, combined; boxes that cannot reach into the view (a sphere
test) are dropped first. The room's outer walls, floor and ceiling are the inside of one box. A hollow box
(an open container) is hit at its far side, so what stands inside it shows.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache
from typing import NamedTuple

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
    rays = _ray_parts(camera, pose.heading, pose.pitch, size)
    depth = _room_depth(room_lo - (ox, oy, oz), room_hi - (ox, oy, oz), rays, size)
    segmentation = np.full((height, width), -1, dtype=np.int32)
    seen = camera.spheres_near_view(pose, (lo + hi) / 2, np.sqrt((((hi - lo) / 2) ** 2).sum(axis=1)) * (1 + 1e-9) + 1e-9)
    lo, hi, labels, hollow = lo[seen], hi[seen], labels[seen], hollow[seen]  # the order of those kept stays
    if len(lo):
        in_view, rect, nearest = _pixel_rects(camera, pose, size, lo, hi)
        r0, r1, c0, c1 = rect
        area = (r1 - r0) * (c1 - c0)
        drawn = in_view & (r1 > r0) & (c1 > c0)
        rel_lo, rel_hi = lo - (ox, oy, oz), hi - (ox, oy, oz)
        big = np.flatnonzero(drawn & (area > SMALL))
        if len(big):
            big = big[np.argsort(nearest[big], kind="stable")]  # near first: of two hit at one distance, the first drawn shows
            _draw_big(big, rect, rel_lo, rel_hi, hollow, labels, rays, depth, segmentation)
        small = np.flatnonzero(drawn & (area <= SMALL))
        if len(small):
            _draw_small(small, r0, c0, c1, area, rel_lo, rel_hi, hollow, labels, (ix, iy, iz), depth, segmentation)
    return segmentation, depth


class _RayParts(NamedTuple):
    """The inverses of the pixel rays' x, y and z components sorted by how they vary over the frame: by row
    only (axis, values per row), by column only (axis, values per column), or by both (axis, per pixel). At
    a heading that is a multiple of 90 degrees none varies by both, and a box's slab test over a window is a
    row part and a column part: numbers per row and per column instead of per pixel."""

    rows: tuple[tuple[int, np.ndarray], ...]
    columns: tuple[tuple[int, np.ndarray], ...]
    pixels: tuple[tuple[int, np.ndarray], ...]


@lru_cache(maxsize=64)
def _ray_parts(camera: Camera, heading: int, pitch: int, size: tuple[int, int]) -> _RayParts:
    """The pixel rays' inverse components of a frame of `size` at the heading and pitch, sorted (cached)."""
    _, inverse = camera.pixel_rays(*size, Pose(0.0, 0.0, heading, pitch))
    parts: tuple[list[tuple[int, np.ndarray]], ...] = ([], [], [])
    for axis, values in enumerate(inverse):
        if (values == values[:, :1]).all():
            parts[0].append((axis, values[:, 0].copy()))
        elif (values == values[:1, :]).all():
            parts[1].append((axis, values[0, :].copy()))
        else:
            parts[2].append((axis, values))
    return _RayParts(*map(tuple, parts))


def _room_depth(lo: np.ndarray, hi: np.ndarray, rays: _RayParts, size: tuple[int, int]) -> np.ndarray:
    """Per pixel of a frame of `size` (float32), the distance at which its ray leaves the room [lo, hi]
    (relative to the camera): the least of its components' exits, those of the rows' and the columns' taken
    per row and per column."""
    rows, columns = np.full(size[0], np.inf, dtype=np.float32), np.full(size[1], np.inf, dtype=np.float32)
    for line, parts in ((rows, rays.rows), (columns, rays.columns)):
        for axis, values in parts:
            np.minimum(line, _exit(lo[axis], hi[axis], values), out=line)
    depth = np.minimum(rows[:, None], columns)
    for axis, values in rays.pixels:
        np.minimum(depth, _exit(lo[axis], hi[axis], values), out=depth)
    return depth


def _spans(lo: np.ndarray, hi: np.ndarray, start: np.ndarray, stop: np.ndarray, parts: tuple[tuple[int, np.ndarray], ...]
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For boxes (their corners lo, hi relative to the camera, one per row) and the rows (or columns) [start,
    stop) of each: where each row's rays enter and leave the slabs of the components in `parts`, box after
    box (in lo's precision), and the offset of each box's first row in them."""
    lengths = stop - start
    begin = np.cumsum(lengths) - lengths
    total = int(lengths.sum())
    index = np.arange(total) + np.repeat(start - begin, lengths)
    owner = np.repeat(np.arange(len(start)), lengths)
    near = np.full(total, -np.inf, dtype=lo.dtype)
    far = np.full(total, np.inf, dtype=lo.dtype)
    for axis, values in parts:
        inv = values[index]
        a, b = lo[owner, axis] * inv, hi[owner, axis] * inv
        np.maximum(near, np.minimum(a, b), out=near)
        np.minimum(far, np.maximum(a, b), out=far)
    return near, far, begin


def _draw_big(big: np.ndarray, rect: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], rel_lo: np.ndarray, rel_hi: np.ndarray,
              hollow: np.ndarray, labels: np.ndarray, rays: _RayParts, depth: np.ndarray, segmentation: np.ndarray) -> None:
    """Boxes covering many pixels, one after the other in the order of `big`, each over the window of its
    image (in float32): a box shows where it is hit nearer than what is drawn already. The slab tests of all
    the boxes' rows and columns come first, together; a window's are their combination."""
    lo, hi = rel_lo[big].astype(np.float32), rel_hi[big].astype(np.float32)
    r0, r1, c0, c1 = (part[big] for part in rect)
    near_rows, far_rows, row_begin = _spans(lo, hi, r0, r1, rays.rows)
    near_columns, far_columns, column_begin = _spans(lo, hi, c0, c1, rays.columns)
    boxes = zip(big.tolist(), r0.tolist(), r1.tolist(), c0.tolist(), c1.tolist(), row_begin.tolist(), column_begin.tolist(),
                strict=True)
    for j, (k, top, bottom, left, right, row, column) in enumerate(boxes):
        window = slice(top, bottom), slice(left, right)
        region = depth[window]
        rows, columns = slice(row, row + bottom - top), slice(column, column + right - left)
        near = np.maximum(near_rows[rows, None], near_columns[columns])
        far = np.minimum(far_rows[rows, None], far_columns[columns])
        for axis, values in rays.pixels:
            inv = values[window]
            a, b = lo[j, axis] * inv, hi[j, axis] * inv
            np.maximum(near, np.minimum(a, b), out=near)
            np.minimum(far, np.maximum(a, b), out=far)
        t = far if hollow[k] else near
        closer = np.greater_equal(far, near)
        closer &= t > 0
        closer &= t < region
        np.copyto(region, t, where=closer)
        np.copyto(segmentation[window], labels[k], where=closer)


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
    """Boxes covering few pixels, all at once: one slab test over every (box, pixel) pair (in float64), then
    the nearest hit per pixel."""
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
