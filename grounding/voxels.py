"""The semantic voxel map: 0.25 m voxels over a box of space, updated from each frame's point cloud.

Per voxel it counts the surface points seen in it (occupancy), the rays that passed through it without
hitting anything (observed free space), and, per class seen so far, the points of that class's detections
that fell in it (class channels, allocated when a class first shows up). The lattice is aligned with the
agent's floor cells so that a voxel column is one navigation cell. The agent reads only the voxels each
detection covers; the counts are added up when something reads them (the picture, grounding.picture), from
what each frame left for them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from danli_plan.environment import Pose
from grounding.pointcloud import PointCloud

VOXEL = 0.25
FREE_RAYS = 32
"""Rays per image row and column that carve free space (rays are dense; free space is coarse)."""
PENDING_FRAMES = 64
"""Frames whose counts may wait to be added (what they keep for it: about 80 KB each)."""


@dataclass(frozen=True)
class _FrameCounts:
    """What one frame adds to the counts: the voxel of each surface point, the free-space rays (origin, world
    directions, planar depths), and per detection its class, the voxels it covers and its pixels in each."""

    seen: np.ndarray
    origin: np.ndarray
    rays: np.ndarray
    depth: np.ndarray
    classes: list[tuple[str, np.ndarray, np.ndarray]]


class VoxelMap:
    """Counts on a (nx, ny, nz) lattice of `size` m voxels whose low corner is `origin` (x, y, z)."""

    def __init__(self, origin: tuple[float, float, float], shape: tuple[int, int, int], size: float = VOXEL) -> None:
        self.origin = np.asarray(origin, dtype=float)
        self.shape = shape
        self.size = size
        count = shape[0] * shape[1] * shape[2]
        self._hits = np.zeros(count, dtype=np.uint32)
        self._free = np.zeros(count, dtype=np.uint32)
        self._channels: dict[str, np.ndarray] = {}
        self._pending: list[_FrameCounts] = []
        """Frames whose counts are not added yet (in the order they came)."""

    @property
    def hits(self) -> np.ndarray:
        """Per flat voxel, the surface points seen in it."""
        self._count()
        return self._hits

    @property
    def free(self) -> np.ndarray:
        """Per flat voxel, the frames whose rays crossed it without hitting anything."""
        self._count()
        return self._free

    @property
    def channels(self) -> dict[str, np.ndarray]:
        """Class -> per flat voxel, the points of that class's detections in it (classes in the order seen)."""
        self._count()
        return self._channels

    @staticmethod
    def around(pose: Pose, half_extent: float = 10.0, height: float = 3.0, size: float = VOXEL) -> VoxelMap:
        """A map of +-half_extent metres around a pose standing at a cell centre, from the floor up."""
        half = math.ceil(half_extent / size)
        origin = (pose.x - size / 2 - half * size, 0.0, pose.z - size / 2 - half * size)
        return VoxelMap(origin, (2 * half + 1, math.ceil(height / size), 2 * half + 1), size)

    def index(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Flat voxel indices of points (n, 3), and which points lie inside the map."""
        flat, inside = self._flat(points[:, 0], points[:, 1], points[:, 2])
        return flat[inside], inside

    def _flat(self, *axes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Flat voxel index of each point given by its x, y and z arrays (meaningless outside the map), and
        which lie inside."""
        # per axis: numpy broadcasts over a trailing axis of 3 slowly; as unsigned, a negative cell is beyond
        # every bound
        cells = []
        for a in range(3):
            cell = axes[a] - self.origin[a]
            cell /= self.size
            cells.append(np.floor(cell, out=cell).astype(np.int64))
        x, y, z = cells
        inside = ((x.view(np.uint64) < self.shape[0]) & (y.view(np.uint64) < self.shape[1])
                  & (z.view(np.uint64) < self.shape[2]))
        x *= self.shape[1]
        x += y
        x *= self.shape[2]
        x += z
        return x, inside

    def centres(self, flat: np.ndarray) -> np.ndarray:
        """World centres (n, 3) of flat voxel indices."""
        cells = np.stack(np.unravel_index(flat, self.shape), axis=-1)
        return self.origin + (cells + 0.5) * self.size

    def pixel_voxels(self, cloud: PointCloud) -> np.ndarray:
        """(h, w) flat index of the voxel each pixel's point falls in (-1: no reading or outside the map)."""
        flat, inside = self._flat(*cloud.columns)  # every pixel at once: cheaper than gathering the valid ones
        return np.where(inside & cloud.valid.reshape(-1), flat, -1).reshape(cloud.depth.shape)

    def update(self, cloud: PointCloud, voxels: np.ndarray, masks: list[tuple[str, np.ndarray]]) -> list[np.ndarray]:
        """Add one frame (`voxels` its pixel_voxels): its surface points, the free space its rays crossed,
        and each (class, pixels)'s points to that class's channel (pixels: flat indices, `PointCloud.pixels`);
        per mask, the voxels it covers (sorted)."""
        height, width = cloud.depth.shape
        step = max(1, min(height, width) // FREE_RAYS)
        depth = cloud.depth[step // 2::step, step // 2::step].reshape(-1)
        rays = cloud.camera.rays[step // 2::step, step // 2::step].reshape(-1, 3)
        keep = depth > self.size
        covered = mask_voxels(voxels, [pixels for _, pixels in masks])
        if len(self._pending) >= PENDING_FRAMES:
            self._count()
        self._pending.append(_FrameCounts(voxels[voxels >= 0].astype(np.int32), cloud.camera.origin, rays[keep], depth[keep],
                                          [(name, cells, counts) for (name, _), (cells, counts) in zip(masks, covered, strict=True)
                                           if len(cells)]))
        return [cells for cells, _ in covered]

    def _count(self) -> None:
        """Add the pending frames' counts."""
        for frame in self._pending:
            add_counts(self._hits, frame.seen)
            self._carve(frame.origin, frame.rays, frame.depth)
            for class_name, cells, counts in frame.classes:
                channel = self._channels.get(class_name)
                if channel is None:
                    channel = self._channels[class_name] = np.zeros(self._hits.size, dtype=np.uint32)
                channel[cells] += counts.astype(np.uint32)
        self._pending = []

    def _carve(self, origin: np.ndarray, rays: np.ndarray, depth: np.ndarray) -> None:
        """Voxels that rays (from `origin`, to planar `depth`s over a voxel) cross at least one voxel before their
        hit are observed free."""
        if not len(depth):
            return
        t = np.arange(self.size, float(depth.max()), self.size)  # planar depths of the samples
        crossed = np.searchsorted(t, depth - self.size)  # per ray, its samples t < depth - size: the first ones
        ray = np.repeat(np.arange(len(depth)), crossed)
        along = t[np.arange(len(ray)) - np.repeat(np.cumsum(crossed) - crossed, crossed)]
        flat, inside = self._flat(*(origin[axis] + rays[:, axis][ray] * along for axis in range(3)))
        self._free[flat[inside]] += 1  # once per voxel and frame, however many rays crossed it

    # -- reading the map -----------------------------------------------------------------------
    def occupied(self) -> np.ndarray:
        """(nx, ny, nz) voxels holding seen surface points."""
        return (self.hits > 0).reshape(self.shape)

    def observed(self) -> np.ndarray:
        """(nx, ny, nz) voxels seen either occupied or free."""
        return ((self.hits > 0) | (self.free > 0)).reshape(self.shape)

    def semantic(self) -> tuple[np.ndarray, list[str]]:
        """(nx, ny, nz) index into the returned class list of each voxel's most voted class (-1: none)."""
        names = sorted(self.channels)
        if not names:
            return np.full(self.shape, -1, dtype=np.int32), names
        votes = np.stack([self.channels[n] for n in names])
        label = np.where(votes.max(axis=0) > 0, votes.argmax(axis=0), -1).astype(np.int32)
        return label.reshape(self.shape), names


def add_counts(counts: np.ndarray, flat: np.ndarray) -> None:
    """Add one to the 1-D `counts` at each of the flat indices, repeats included: one bincount over the span the
    indices cover (a frame's points cover a part of the map; counting over all of it zeroes the whole map)."""
    if len(flat):
        low = int(flat.min())
        added = np.bincount(flat - low)
        span = counts[low:low + len(added)]
        span += added.astype(counts.dtype)


def sorted_unique(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct values of a 1-D integer array, sorted, and how often each occurs: np.unique's (with
    return_counts) at half its cost on a frame's few thousand values (no generic dispatch)."""
    ordered = np.sort(values)
    if not len(ordered):
        return ordered, np.zeros(0, dtype=np.intp)
    first = np.empty(len(ordered), dtype=bool)
    first[0] = True
    np.not_equal(ordered[1:], ordered[:-1], out=first[1:])
    starts = first.nonzero()[0]
    return ordered[starts], np.diff(starts, append=len(ordered))


def mask_voxels(voxels: np.ndarray, masks: list[np.ndarray]) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per mask (flat pixel indices), the voxels (sorted flat indices) its pixels fall in and how many pixels
    fall in each; one sort for all masks (a frame has dozens)."""
    if not masks:
        return []
    span = int(voxels.max()) + 1 if voxels.size else 1
    cells = np.take(voxels.reshape(-1), np.concatenate(masks))
    owner = np.repeat(np.arange(len(masks)), [len(pixels) for pixels in masks])
    shown = cells >= 0
    unique, counts = sorted_unique(owner[shown] * span + cells[shown])
    bounds = np.searchsorted(unique // span, np.arange(len(masks) + 1))
    cells = unique % span
    return [(cells[a:b], counts[a:b]) for a, b in pairwise(bounds.tolist())]
