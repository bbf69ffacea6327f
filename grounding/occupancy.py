"""The occupancy grid for navigation, from what depth frames showed: floor seen, objects seen, walls seen.

A fine floor-plane grid (5 cm) counts floor points, points of detected objects between the floor and
OBSTACLE_TOP, and other points there (walls and other structure). The navigation grid on the agent's
0.25 m cells is free where nothing blocks (no object point within the agent's radius of the cell's centre,
no wall point in the cell) and the cell may be floor: within the box of the floor seen so far (unseen
floor counts as free, so that the agent plans into what it has not seen and replans when it sees an
obstacle), or within SURE_RADIUS of where the agent stood (a camera 1.5 m up sees no floor nearer than
that at pitch 0, and a wall that near would have been seen). Where the agent stood is free. Surface points
are pushed a little along their ray, behind the surface, so that a wall point lies outside the room and a
furniture point inside the furniture.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from danli_plan.environment import Pose
from danli_plan.navigation import AGENT_RADIUS, OBSTACLE_TOP, OccupancyGrid
from grounding.pointcloud import PointCloud

FINE = 0.05
FLOOR_Y = 0.06
"""Points below this height are floor."""
PUSH = 0.04
"""Metres a surface point moves along its ray, away from the camera."""
SURE_RADIUS = 1.5


class FloorMap:
    """Counts on a fine grid over the floor; `grid()` turns them into the navigation grid."""

    def __init__(self, origin: tuple[float, float], cells: tuple[int, int], cell: float) -> None:
        self.origin = origin
        self.cell = cell
        self.ratio = round(cell / FINE)
        rows, columns = cells[0] * self.ratio, cells[1] * self.ratio
        self.floor = np.zeros((rows, columns), dtype=bool)
        self.objects = np.zeros((rows, columns), dtype=bool)
        self.walls = np.zeros((rows, columns), dtype=bool)
        self.visited = np.zeros(cells, dtype=bool)
        self.version = 0
        self._grid: tuple[int, OccupancyGrid] | None = None
        radius = math.ceil((AGENT_RADIUS + PUSH) / FINE)
        ys, xs = np.mgrid[-radius:radius + 1, -radius:radius + 1]
        self._disk = (ys ** 2 + xs ** 2) * FINE ** 2 <= (AGENT_RADIUS + PUSH) ** 2

    def _fine(self, xs: np.ndarray, zs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        rows, columns = np.floor((zs - self.origin[1]) / FINE).astype(np.int64), np.floor((xs - self.origin[0]) / FINE).astype(np.int64)
        inside = (rows >= 0) & (rows < self.floor.shape[0]) & (columns >= 0) & (columns < self.floor.shape[1])
        return rows[inside], columns[inside]

    def update(self, cloud: PointCloud, objects: np.ndarray, pose: Pose) -> None:
        """Add a frame; `objects` (h, w) marks the pixels of detected objects."""
        valid = cloud.valid
        points = cloud.points
        y = points[..., 1]
        floor = valid & (y < FLOOR_Y) & ~objects
        rows, columns = self._fine(points[floor][:, 0], points[floor][:, 2])
        self.floor[rows, columns] = True
        standing = valid & (y >= FLOOR_Y) & (y < OBSTACLE_TOP)
        pushed = points + cloud.camera.rays * PUSH  # rays are at least 1 long: PUSH to 1.7 PUSH metres
        for kind, where in ((self.objects, standing & objects), (self.walls, standing & ~objects)):
            rows, columns = self._fine(pushed[where][:, 0], pushed[where][:, 2])
            kind[rows, columns] = True
        row, column = self.cell_of(pose.x, pose.z)
        if 0 <= row < self.visited.shape[0] and 0 <= column < self.visited.shape[1]:
            self.visited[row, column] = True
        self.version += 1

    def cell_of(self, x: float, z: float) -> tuple[int, int]:
        return math.floor((z - self.origin[1]) / self.cell), math.floor((x - self.origin[0]) / self.cell)

    def grid(self) -> OccupancyGrid:
        """The navigation grid now (the same object until the next frame)."""
        if self._grid is not None and self._grid[0] == self.version:
            return self._grid[1]
        r = self.ratio
        rows, columns = self.visited.shape
        blocked_fine = ndimage.binary_dilation(self.objects, structure=self._disk)
        centre = r // 2
        blocked = blocked_fine[centre::r, centre::r][:rows, :columns]
        walls = self.walls.reshape(rows, r, columns, r).any(axis=(1, 3))
        floor = self.floor.reshape(rows, r, columns, r).any(axis=(1, 3))
        near = ndimage.distance_transform_edt(~self.visited) * self.cell <= SURE_RADIUS if self.visited.any() else self.visited
        room = np.zeros_like(floor)
        if floor.any():
            rows_seen, columns_seen = np.nonzero(floor)
            room[rows_seen.min():rows_seen.max() + 1, columns_seen.min():columns_seen.max() + 1] = True
        free = ((room | near) & ~blocked & ~walls) | self.visited  # where the agent stood is free
        grid = OccupancyGrid(free, self.origin, self.cell)
        self._grid = (self.version, grid)
        return grid
