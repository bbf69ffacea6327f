"""The occupancy grid for navigation, from what depth frames showed: floor seen, objects seen, walls seen.

On the agent's 0.25 m cells it keeps the cells where floor was seen, the cells blocked by a point of a detected
object between the floor and OBSTACLE_TOP within the agent's radius of their centre, and the cells holding more
other points there (walls and other structure, from WALL_Y up) than points of the floor. A cell is free where
nothing blocks it and it lies within the box of the floor seen and the cells stood on so far: unseen floor there
counts as free (a camera 1.5 m up sees no floor nearer than 1.5 m at pitch 0, and the far side of an island only
from beyond it), so that the agent plans into what it has not seen and replans when it sees an obstacle. Where the
agent stood is free. Surface points are pushed a little along their ray, behind the surface, so that a wall point
lies outside the room and a furniture point inside the furniture.
"""

from __future__ import annotations

import math

import numpy as np

from danli_plan.environment import Pose
from danli_plan.navigation import AGENT_RADIUS, OBSTACLE_TOP, OccupancyGrid
from grounding.pointcloud import PointCloud
from grounding.voxels import add_counts, sorted_unique

FLOOR_Y = 0.06
"""Points below this height are floor."""
WALL_Y = 0.15
"""Points not of a detected object count for a wall from this height up: a wall shows at every height, while a
noisy depth reading of the floor lifts it only a few centimetres."""
PUSH = 0.04
"""Planar metres a surface point moves along its ray, away from the camera (0.04 to 0.07 m of distance)."""
QUANTUM = 0.02
"""Object points are merged on a 2 cm lattice before they block cells (many pixels see one spot)."""
SAMPLES = 64
"""Pixels per image side the map reads (every k-th row and column of larger frames): 0.25 m cells need no
more, and the map costs a quarter at 128x128."""
_NEIGHBOURS = np.array([(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)])


class FloorMap:
    """What the frames showed of the floor, on the navigation cells; `grid()` is the navigation grid."""

    def __init__(self, origin: tuple[float, float], cells: tuple[int, int], cell: float) -> None:
        self.origin = origin
        self.cell = cell
        self.floor = np.zeros(cells, dtype=bool)
        self.blocked = np.zeros(cells, dtype=bool)
        self.floor_points = np.zeros(cells, dtype=np.int64)
        self.wall_points = np.zeros(cells, dtype=np.int64)
        self.visited = np.zeros(cells, dtype=bool)
        self.version = 0
        self._grid: tuple[int, OccupancyGrid] | None = None
        self._low = np.floor(np.asarray(origin) / QUANTUM).astype(np.int64) - 1
        self._done = np.zeros((math.ceil(cells[1] * cell / QUANTUM) + 3, math.ceil(cells[0] * cell / QUANTUM) + 3), dtype=bool)
        """Per 2 cm lattice point over the map (x, z), whether a point there blocked its cells already: blocking
        only adds, so a spot seen again blocks nothing new."""

    def _cells(self, xs: np.ndarray, zs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        rows = np.floor((zs - self.origin[1]) / self.cell).astype(np.int64)
        columns = np.floor((xs - self.origin[0]) / self.cell).astype(np.int64)
        # as unsigned, a negative cell is beyond every bound
        inside = (rows.view(np.uint64) < self.floor.shape[0]) & (columns.view(np.uint64) < self.floor.shape[1])
        return rows[inside], columns[inside]

    def update(self, cloud: PointCloud, objects: np.ndarray, pose: Pose) -> None:
        """Add a frame; `objects` (h, w) marks the pixels of detected objects."""
        k = max(1, min(objects.shape) // SAMPLES)
        grid = (slice(k // 2, None, k), slice(k // 2, None, k))
        # one array per axis, points picked by index: a 2-D mask on (h, w, 3) points costs ten times more
        valid, objects = cloud.valid[grid].reshape(-1), objects[grid].reshape(-1)
        x, y, z = (axis[grid].reshape(-1) for axis in cloud.columns.reshape(3, *cloud.depth.shape))
        rays = cloud.camera.rays[grid]
        other = ~objects
        floor = (valid & (y < FLOOR_Y) & other).nonzero()[0]
        rows, columns = self._cells(x[floor], z[floor])
        self.floor[rows, columns] = True
        _count(self.floor_points, rows, columns)
        low = valid & (y < OBSTACLE_TOP)
        walls = (low & (y >= WALL_Y) & other).nonzero()[0]
        block = (low & (y >= FLOOR_Y) & objects).nonzero()[0]
        ray_x, ray_z = rays[..., 0].reshape(-1), rays[..., 2].reshape(-1)
        _count(self.wall_points, *self._cells(x[walls] + ray_x[walls] * PUSH, z[walls] + ray_z[walls] * PUSH))
        self._block(x[block] + ray_x[block] * PUSH, z[block] + ray_z[block] * PUSH)
        row, column = math.floor((pose.z - self.origin[1]) / self.cell), math.floor((pose.x - self.origin[0]) / self.cell)
        if 0 <= row < self.visited.shape[0] and 0 <= column < self.visited.shape[1]:
            self.visited[row, column] = True
        self.version += 1

    def _block(self, xs: np.ndarray, zs: np.ndarray) -> None:
        """Block the cells whose centre is within the agent's radius of an object point (x, z), as the simulator
        blocks them around furniture: the point lies PUSH behind the surface seen head-on, less seen aslant,
        so that a cell a little more than the radius from a surface stays free (a collision still blocks it)."""
        if not len(xs):
            return
        lx, lz = np.round(xs / QUANTUM).astype(np.int64), np.round(zs / QUANTUM).astype(np.int64)
        fresh = self._fresh(lx, lz)
        lx, lz = lx[fresh], lz[fresh]
        if not len(lx):
            return
        low_x, low_z = lx.min(), lz.min()
        span = int(lz.max() - low_z) + 1
        keys, _ = sorted_unique((lx - low_x) * span + (lz - low_z))  # one sort of integers, not of rows
        relative_x = ((keys // span + low_x) * QUANTUM - self.origin[0]) / self.cell
        relative_z = ((keys % span + low_z) * QUANTUM - self.origin[1]) / self.cell
        rows = np.floor(relative_z).astype(np.int64)[:, None] + _NEIGHBOURS[None, :, 0]
        columns = np.floor(relative_x).astype(np.int64)[:, None] + _NEIGHBOURS[None, :, 1]
        near = ((columns + 0.5 - relative_x[:, None]) ** 2 + (rows + 0.5 - relative_z[:, None]) ** 2) * self.cell ** 2 < AGENT_RADIUS ** 2
        rows, columns = rows[near], columns[near]
        inside = (rows >= 0) & (rows < self.blocked.shape[0]) & (columns >= 0) & (columns < self.blocked.shape[1])
        self.blocked[rows[inside], columns[inside]] = True

    def _fresh(self, lx: np.ndarray, lz: np.ndarray) -> np.ndarray:
        """Which lattice points (x and z indices) have not blocked their cells before (those beyond the map
        always count as fresh); marks them done."""
        x, z = lx - self._low[0], lz - self._low[1]
        inside = (x >= 0) & (x < self._done.shape[0]) & (z >= 0) & (z < self._done.shape[1])
        fresh = ~inside
        x, z = x[inside], z[inside]
        fresh[inside] = ~self._done[x, z]
        self._done[x, z] = True
        return fresh

    @property
    def walls(self) -> np.ndarray:
        """Cells where more points stood above the floor than lay on it: a wall (pushed behind its surface, where
        no floor shows), not a floor cell where a few noisy depth readings rose above FLOOR_Y."""
        return self.wall_points > self.floor_points

    def grid(self) -> OccupancyGrid:
        """The navigation grid now (the same object until the next frame)."""
        if self._grid is not None and self._grid[0] == self.version:
            return self._grid[1]
        room = np.zeros_like(self.floor)
        rows, columns = np.nonzero(self.floor | self.visited)
        if len(rows):
            room[rows.min():rows.max() + 1, columns.min():columns.max() + 1] = True
        free = (room & ~self.blocked & ~self.walls) | self.visited  # where the agent stood is free
        grid = OccupancyGrid(free, self.origin, self.cell)
        self._grid = (self.version, grid)
        return grid


def _count(counts: np.ndarray, rows: np.ndarray, columns: np.ndarray) -> None:
    """Add one to `counts` (2-D, contiguous: the grid's own) at each (row, column), repeats included."""
    add_counts(counts.reshape(-1), rows * counts.shape[1] + columns)
