"""A picture of the grounded world, seen from above: per floor cell the class of the highest voxel that
holds points of a detection (its colour), grey where only other points were seen (walls), the floor the
navigation grid calls free in a light tone, unknown space black, and each instance's centroid as a white dot;
north (z = 0) at the top, as in the simulator's map (danli_plan.sim.png), cropped to what was seen."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from danli_plan.sim.png import class_colour, write_png
from grounding.grounder import Grounder

FREE, WALL, UNKNOWN, DOT = (225, 225, 215), (110, 110, 110), (0, 0, 0), (255, 255, 255)


def voxel_map_image(grounder: Grounder, scale: int = 12) -> np.ndarray:
    """The picture (rows along z, columns along x) as an RGB array, `scale` pixels per 0.25 m cell."""
    voxels, floor = grounder.voxels, grounder.floor
    if voxels is None or floor is None:
        return np.zeros((scale, scale, 3), dtype=np.uint8)
    labels, names = voxels.semantic()  # (nx, ny, nz)
    occupied = voxels.occupied()
    nx, ny, nz = labels.shape
    image = np.zeros((nz, nx, 3), dtype=np.uint8)
    image[:] = UNKNOWN
    free = floor.grid().free  # (rows along z, columns along x)
    image[free] = FREE
    height = np.arange(ny)[None, :, None]
    top = np.where(labels >= 0, height, -1).max(axis=1)  # (nx, nz): highest labelled voxel
    walls = occupied.any(axis=1) & (top < 0) & ~free.T
    image[walls.T] = WALL
    colours = np.array([class_colour(n) for n in names] or [(0, 0, 0)], dtype=np.uint8)
    xs, zs = np.nonzero(top >= 0)
    image[zs, xs] = colours[labels[xs, top[xs, zs], zs]]
    image = np.repeat(np.repeat(image, scale, axis=0), scale, axis=1)
    for instance in grounder.table.instances.values():
        centre = instance.centroid
        if centre is None:
            continue
        column = int((centre[0] - voxels.origin[0]) / voxels.size * scale)
        row = int((centre[2] - voxels.origin[2]) / voxels.size * scale)
        image[max(row - 1, 0):row + 2, max(column - 1, 0):column + 2] = DOT
    seen = np.argwhere((image != UNKNOWN).any(axis=-1))
    if not len(seen):
        return image
    (r0, c0), (r1, c1) = seen.min(axis=0), seen.max(axis=0)
    return image[max(r0 - scale, 0):r1 + scale + 1, max(c0 - scale, 0):c1 + scale + 1]  # north (z = 0) at the top


def write_voxel_map_png(grounder: Grounder, path: Path, scale: int = 12) -> None:
    """Write the picture as a PNG file (atomically)."""
    write_png(path, voxel_map_image(grounder, scale))
