"""Where the agent can stand and how it gets there: an occupancy grid on the floor plan's 0.25 m cells,
shortest paths as TEACh's primitive actions, viewpoints from which an instance is in view and within reach,
and the turns and looks that face an instance.

The grid is built from a floor plan and a world state (the simulator's truth, or what an agent has seen), or
updated from depth frames as an agent explores. Heights, pitches and unprojection come from the camera the
environment describes in its observations. The simulator (its oracle routes) and the agent both use this
module, so it is part of the core rather than of either. Paths are breadth-first searches over (cell, heading)
states whose edges are Forward, Backward, Pan Left/Right and Turn Left/Right, each costing one step, read
from the grid as the search goes (no graph is built, so a grid that changes with every frame costs nothing).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence

import networkx as nx
import numpy as np

from danli_plan.camera import Camera
from danli_plan.environment import Pose
from danli_plan.floor_plan import FloorPlan
from danli_plan.ontology import Ontology
from danli_plan.world import Instance, WorldState

AGENT_RADIUS = 0.2
REACH = 1.35  # DANLI navigated this close; the simulator allows 1.5 m
OBSTACLE_TOP = 1.6  # furniture whose bottom is below this blocks the agent
WALL_THICKNESS = 0.05  # thinner fixtures (a window, a light switch) hang on the wall
HEADINGS = (0, 90, 180, 270)
LOOK_STEP = 30  # degrees of pitch one Look Up or Look Down turns
HALF_VIEW = 40.0  # degrees off the view axis an instance may be to count as in view (the view is +-45)
EDGE_M = 1e-3  # a margin far beyond rounding: exact tests decide what lies this close to an edge
# Moves in units of (right, forward) cells, for the actions that change the cell.
MOVES: dict[str, tuple[int, int]] = {"Forward": (0, 1), "Backward": (0, -1), "Pan Left": (-1, 0), "Pan Right": (1, 0)}

Footprint = tuple[float, float, float, float]
State = tuple[int, int, int]
"""(row, column, heading) of the agent on the grid."""


def _offset(action: str, heading: int) -> tuple[int, int]:
    right, forward = MOVES[action]
    fx, fz = round(math.sin(math.radians(heading))), round(math.cos(math.radians(heading)))
    rx, rz = fz, -fx
    return right * rx + forward * fx, right * rz + forward * fz


_MOVES_AT = {heading: [(*_offset(name, heading), name) for name in MOVES] for heading in HEADINGS}
"""Heading -> (columns, rows, action) of each move at the grid's headings, in MOVES order, computed once: a path
search asks for them at every state."""


def move_offset(action: str, heading: int) -> tuple[int, int]:
    """The (columns along x, rows along z) a move action shifts the agent at a heading."""
    at = _MOVES_AT.get(heading)
    return next((dc, dr) for dc, dr, name in at if name == action) if at is not None else _offset(action, heading)


def blocks_agent(instance: Instance, ontology: Ontology | None) -> bool:
    """Furniture standing on the floor: no parent, not pickupable, low enough to bump into, not on the wall."""
    if instance.parents or instance.centroid is None or instance.size is None:
        return False
    if ontology is not None:
        cls = ontology.classes.get(instance.class_name)
        if cls is None or cls.structural or "pickupable" in cls.affordances:
            return False
    (_, y, _), (sx, sy, sz) = instance.centroid, instance.size
    return y - sy / 2 < OBSTACLE_TOP and min(sx, sz) >= WALL_THICKNESS


def footprints(instances: Iterable[Instance], ontology: Ontology | None) -> list[Footprint]:
    """(x0, z0, x1, z1) of every instance that blocks the agent."""
    result = []
    for i in instances:
        if blocks_agent(i, ontology):
            (x, _, z), (sx, _, sz) = i.centroid, i.size  # type: ignore[misc]
            result.append((x - sx / 2, z - sz / 2, x + sx / 2, z + sz / 2))
    return result


class OccupancyGrid:
    """Free cells of the floor (True where the agent may stand), on the floor plan's grid."""

    def __init__(self, free: np.ndarray, origin: tuple[float, float], cell: float) -> None:
        self.free = free.astype(bool)
        self.origin = origin
        self.cell = cell

    @staticmethod
    def from_scene(floor_plan: FloorPlan, world: WorldState, ontology: Ontology | None = None) -> OccupancyGrid:
        """Cells inside the room whose centre is at least the agent's radius from every piece of furniture."""
        if ontology is None:
            from danli_plan.domain import load_domain

            ontology = load_domain(world.domain).ontology
        grid = OccupancyGrid(floor_plan.inside.copy(), floor_plan.origin, floor_plan.cell)
        grid.block(footprints(world.instances, ontology))
        return grid

    def block(self, boxes: Sequence[Footprint], radius: float = AGENT_RADIUS) -> None:
        """Mark cells whose centre is within `radius` of any footprint as occupied."""
        if not boxes:
            return
        rows, columns = self.free.shape
        xs = self.origin[0] + (np.arange(columns) + 0.5) * self.cell
        zs = self.origin[1] + (np.arange(rows) + 0.5) * self.cell
        b = np.asarray(boxes, dtype=float)
        dx = np.maximum(np.maximum(b[:, 0, None] - xs[None, :], xs[None, :] - b[:, 2, None]), 0.0)
        dz = np.maximum(np.maximum(b[:, 1, None] - zs[None, :], zs[None, :] - b[:, 3, None]), 0.0)
        near = (dz[:, :, None] ** 2 + dx[:, None, :] ** 2) < radius ** 2
        self.free &= ~near.any(axis=0)

    def mark_depth(self, pose: Pose, depth: np.ndarray, camera: Camera) -> None:
        """Update from a depth frame taken with `camera`: cells under seen floor become free, then cells
        holding seen obstacle points (between 5 cm and OBSTACLE_TOP high) occupied. For an agent that maps as
        it explores."""
        points = camera.unproject(pose, depth)
        x, y, z = points[..., 0], points[..., 1], points[..., 2]
        rows, columns = self.free.shape
        x0, z0 = self.origin
        on_grid = ((x > x0 + EDGE_M) & (x < x0 + columns * self.cell - EDGE_M)
                   & (z > z0 + EDGE_M) & (z < z0 + rows * self.cell - EDGE_M))  # wall hits lie on the border
        floor, solid = on_grid & (y < 0.05), on_grid & (y >= 0.05) & (y < OBSTACLE_TOP)
        self.free[self.cells_of(points[floor][:, 0], points[floor][:, 2])] = True
        self.free[self.cells_of(points[solid][:, 0], points[solid][:, 2])] = False

    def cells_of(self, xs: np.ndarray, zs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        rows, columns = self.free.shape
        r = np.clip(np.floor((zs - self.origin[1]) / self.cell).astype(int), 0, rows - 1)
        c = np.clip(np.floor((xs - self.origin[0]) / self.cell).astype(int), 0, columns - 1)
        return r, c

    # -- cells and poses -----------------------------------------------------------------------
    def cell_of(self, x: float, z: float) -> tuple[int, int]:
        return math.floor((z - self.origin[1]) / self.cell), math.floor((x - self.origin[0]) / self.cell)

    def centre(self, row: int, column: int) -> tuple[float, float]:
        return (round(self.origin[0] + (column + 0.5) * self.cell, 4), round(self.origin[1] + (row + 0.5) * self.cell, 4))

    def is_free(self, row: int, column: int) -> bool:
        rows, columns = self.free.shape
        return 0 <= row < rows and 0 <= column < columns and bool(self.free[row, column])

    def pose_free(self, pose: Pose) -> bool:
        return self.is_free(*self.cell_of(pose.x, pose.z))

    def free_cells(self) -> list[tuple[int, int]]:
        return [(int(r), int(c)) for r, c in zip(*np.nonzero(self.free), strict=False)]

    def largest_region(self) -> list[tuple[int, int]]:
        """The free cells of the largest 4-connected region, sorted."""
        graph = nx.Graph()
        cells = set(self.free_cells())
        graph.add_nodes_from(cells)
        graph.add_edges_from(((r, c), (r + dr, c + dc)) for r, c in cells for dr, dc in ((0, 1), (1, 0)) if (r + dr, c + dc) in cells)
        if not cells:
            return []
        regions = [sorted(region) for region in nx.connected_components(graph)]
        return max(regions, key=lambda region: (len(region), [(-r, -c) for r, c in region[:1]]))

    # -- paths ---------------------------------------------------------------------------------
    @staticmethod
    def successors(node: State, free: list[list[bool]]) -> list[tuple[State, str]]:
        """The (row, column, heading) states one primitive action takes `node` to, with the action; read from
        `free` (the grid's `free.tolist()` as it is now, which a search reads at every state), so that a path
        needs no graph rebuilt when a frame changes a cell."""
        r, c, h = node
        found = [((r, c, (h - 90) % 360), "Turn Left"), ((r, c, (h + 90) % 360), "Turn Right")]
        rows, columns = len(free), len(free[0]) if free else 0
        moves = _MOVES_AT.get(h) or [(*_offset(name, h), name) for name in MOVES]
        for dc, dr, name in moves:
            row, column = r + dr, c + dc
            if 0 <= row < rows and 0 <= column < columns and free[row][column]:
                found.append(((row, column, h), name))
        return found

    def path_to_any(self, start: Pose, goals: Sequence[Pose]) -> tuple[list[str], Pose] | None:
        """The fewest primitive actions from `start` to any of `goals` (moves, turns, then looks to the goal's
        pitch), and the goal reached; None when none is reachable. Ties go to the earlier goal."""
        source = (*self.cell_of(start.x, start.z), start.heading % 360)
        targets: dict[State, Pose] = {}
        for goal in goals:
            targets.setdefault((*self.cell_of(goal.x, goal.z), goal.heading % 360), goal)
        if source in targets:
            goal = targets[source]
            return _looks(start.pitch, goal.pitch), goal
        if not self.is_free(source[0], source[1]):
            return None
        found = self._nearest_target(source, targets)
        if found is None:
            return None
        actions, goal = found
        return actions + _looks(start.pitch, goal.pitch), goal

    def path(self, start: Pose, goal: Pose) -> list[str] | None:
        """The fewest primitive actions from `start` to `goal`, or None when it cannot be reached."""
        found = self.path_to_any(start, [goal])
        return None if found is None else found[0]

    def _nearest_target(self, source: State, targets: dict[State, Pose]) -> tuple[list[str], Pose] | None:
        """Breadth-first search to the nearest target state (only free cells are entered); among equally near
        ones, the first goal given. The actions that lead there, and the goal."""
        order = {node: n for n, node in enumerate(targets)}
        parents: dict[State, tuple[State, str] | None] = {source: None}
        frontier = [source]
        free = self.free.tolist()
        while frontier:
            reached = [node for node in frontier if node in targets]
            if reached:
                goal = targets[node := min(reached, key=order.__getitem__)]
                actions: list[str] = []
                while (parent := parents[node]) is not None:
                    node, action = parent
                    actions.append(action)
                return actions[::-1], goal
            following = []
            for node in frontier:
                for neighbour, action in self.successors(node, free):
                    if neighbour not in parents:
                        parents[neighbour] = (node, action)
                        following.append(neighbour)
            frontier = following
        return None


def _looks(pitch: int, goal: int) -> list[str]:
    steps = (goal - pitch) // LOOK_STEP
    return ["Look Down"] * steps if steps > 0 else ["Look Up"] * -steps


# -- facing and viewpoints ---------------------------------------------------------------------
def box_distance(x: float, z: float, instance: Instance, camera: Camera) -> float:
    """Distance from the camera at (x, z) to the nearest point of the instance's box (its centroid if it
    has no size), in metres."""
    (cx, cy, cz), (sx, sy, sz) = instance.centroid, instance.size or (0.0, 0.0, 0.0)  # type: ignore[misc]
    dx = max(abs(x - cx) - sx / 2, 0.0)
    dy = max(abs(camera.height - cy) - sy / 2, 0.0)
    dz = max(abs(z - cz) - sz / 2, 0.0)
    return math.sqrt(dx * dx + dy * dy + dz * dz)


def floor_distance(x: float, z: float, instance: Instance) -> float:
    """Distance on the floor plane from (x, z) to the instance's box (its centroid if it has no size)."""
    (cx, _, cz), (sx, _, sz) = instance.centroid, instance.size or (0.0, 0.0, 0.0)  # type: ignore[misc]
    return math.hypot(max(abs(x - cx) - sx / 2, 0.0), max(abs(z - cz) - sz / 2, 0.0))


def facing(x: float, z: float, instance: Instance, camera: Camera) -> tuple[int, int] | None:
    """(heading, pitch) that put the instance's centroid nearest the view's centre from (x, z), or None when
    it cannot be brought into view from there (right above or below)."""
    cx, cy, cz = instance.centroid  # type: ignore[misc]
    horizontal = math.hypot(cx - x, cz - z)
    bearing = math.degrees(math.atan2(cx - x, cz - z)) % 360
    heading = min(HEADINGS, key=lambda h: (_angle(bearing, h), h))
    off = _angle(bearing, heading)
    if horizontal > 1e-6 and off > HALF_VIEW:
        return None
    along = horizontal * math.cos(math.radians(off)) if horizontal > 1e-6 else 0.0
    elevation = math.degrees(math.atan2(camera.height - cy, max(along, 1e-6)))
    lowest, highest = camera.pitch_limits
    pitch = min(range(lowest, highest + 1, LOOK_STEP), key=lambda p: (abs(elevation - p), p))
    if abs(elevation - pitch) > HALF_VIEW:
        return None
    return heading, pitch


def _angle(a: float, b: float) -> float:
    d = abs(a - b) % 360
    return min(d, 360 - d)


def facing_actions(pose: Pose, instance: Instance, camera: Camera) -> list[str] | None:
    """Turns and looks from `pose` (without moving) that bring the instance into the view's centre."""
    face = facing(pose.x, pose.z, instance, camera)
    if face is None:
        return None
    heading, pitch = face
    turn = (heading - pose.heading) % 360
    turns = {0: [], 90: ["Turn Right"], 180: ["Turn Right", "Turn Right"], 270: ["Turn Left"]}[turn]
    return turns + _looks(pose.pitch, pitch)


def viewpoints(grid: OccupancyGrid, instance: Instance, reach: float = REACH, max_distance: float = 1.5,
               accept: Callable[[Pose], bool] | None = None, *, camera: Camera) -> list[Pose]:
    """Poses on free cells from which the instance's centroid is in view, its box within `reach` on the floor
    (as DANLI navigated) and within `max_distance` of the camera (the simulator's limit), nearest first;
    `accept` filters them further (the simulator's line-of-sight test, say)."""
    if instance.centroid is None:
        return []
    found = []
    for r, c in cells_within(grid, instance, reach + EDGE_M):  # floor_distance decides near the box
        x, z = grid.centre(r, c)
        if floor_distance(x, z, instance) > reach:
            continue
        distance = box_distance(x, z, instance, camera)
        if distance > max_distance:
            continue
        face = facing(x, z, instance, camera)
        if face is None:
            continue
        pose = Pose(x, z, face[0], face[1])
        found.append((round(distance, 6), r, c, pose))
    found.sort(key=lambda item: item[:3])
    poses = [pose for *_, pose in found]
    return [p for p in poses if accept(p)] if accept is not None else poses


def cells_within(grid: OccupancyGrid, instance: Instance, distance: float) -> list[tuple[int, int]]:
    """The free cells (in `free_cells` order) whose centre lies within `distance` of the instance's box on the
    floor, all cells at once."""
    rows, columns = np.nonzero(grid.free)
    (cx, _, cz), (sx, _, sz) = instance.centroid, instance.size or (0.0, 0.0, 0.0)  # type: ignore[misc]
    dx = np.maximum(np.abs(grid.origin[0] + (columns + 0.5) * grid.cell - cx) - sx / 2, 0.0)
    dz = np.maximum(np.abs(grid.origin[1] + (rows + 0.5) * grid.cell - cz) - sz / 2, 0.0)
    near = np.hypot(dx, dz) <= distance
    return list(zip(rows[near].tolist(), columns[near].tolist(), strict=True))


def plan_to_instance(grid: OccupancyGrid, start: Pose, instance: Instance, reach: float = REACH,
                     accept: Callable[[Pose], bool] | None = None, max_distance: float = 1.5, *,
                     camera: Camera) -> tuple[list[str], Pose] | None:
    """`Goto instance` as primitive actions: the shortest path to any of its viewpoints, and the pose it
    ends at; None when no viewpoint is reachable."""
    goals = viewpoints(grid, instance, reach, max_distance, accept, camera=camera)
    return grid.path_to_any(start, goals) if goals else None
