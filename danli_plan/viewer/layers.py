"""The agent's own map as image layers for the viewer. A perception (or motion layer) that keeps a map of its
own, such as a voxel map, offers it by implementing `map_layers()` (the MapLayerSource protocol); the
navigator's occupancy grid is drawn without help."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from danli_plan.navigation import OccupancyGrid
from danli_plan.sim.png import FLOOR, OUTSIDE

BLOCKED = (150, 60, 50)


@dataclass(frozen=True)
class MapLayer:
    """A top-down image of the floor: rows along z (north, z0, at the top), columns along x, `cell` metres
    per pixel, pixel (0, 0)'s corner at `origin` (x0, z0)."""

    name: str
    rgb: np.ndarray
    origin: tuple[float, float]
    cell: float


@runtime_checkable
class MapLayerSource(Protocol):
    """Anything of the agent's that keeps a map of its own and shows it to the viewer."""

    def map_layers(self) -> tuple[MapLayer, ...]: ...


def occupancy_layer(grid: OccupancyGrid, inside: np.ndarray | None = None) -> MapLayer:
    """The grid's free cells as floor, occupied cells inside the room (`inside`, all when None) as blocked."""
    free = grid.free
    room = inside if inside is not None and inside.shape == free.shape else np.ones_like(free)
    image = np.empty((*free.shape, 3), dtype=np.uint8)
    image[:] = OUTSIDE
    image[room & ~free] = BLOCKED
    image[free] = FLOOR
    return MapLayer("occupancy", image, (float(grid.origin[0]), float(grid.origin[1])), float(grid.cell))
