"""The built-in simulator: TEACh's actions on a scene, with the rules of danli_plan.sim.rules, egocentric
frames from the ray caster, and the `Environment` protocol of danli_plan.environment.

Interactions are addressed by a point (y, x) in [0, 1] of the view, which selects the instance under it, or
by instance id (`Action.instance`) for oracles. The target must be visible (in view, not inside a closed
container, and not hidden behind furniture or a wall from the camera) and within `reach` (1.5 m from the
camera to the nearest point of its box). `step` never raises: a bad action fails with a reason and leaves
the world unchanged.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import replace
from functools import partial

import numpy as np

from danli_plan.camera import Camera, basis
from danli_plan.domain import DomainSpec, load_domain
from danli_plan.environment import (
    INTERACTION_ACTIONS,
    Action,
    Observation,
    Pose,
    StepResult,
)
from danli_plan.errors import DanliError
from danli_plan.navigation import MOVES, OccupancyGrid, move_offset, plan_to_instance
from danli_plan.navigation import REACH as NAVIGATION_REACH
from danli_plan.sim.household import Household
from danli_plan.sim.render import cast, draw_order, render
from danli_plan.sim.rendered_observation import RenderedObservation
from danli_plan.sim.rules import interact
from danli_plan.sim.scene import AGENT_Y, Scene
from danli_plan.world import Agent, Instance, WorldState

REACH = 1.5
LINE_OF_SIGHT_SLACK = 0.03  # blockers shrink by this much, so that grazing an edge does not hide a thing
_CACHE_LIMIT = 20000


class SimulatorError(DanliError):
    """A simulator set up with bad arguments (a frame size that is not two positive integers)."""


class Simulator:
    """One episode's world: `reset` restores the scene, `step` acts, `observation` perceives."""

    def __init__(self, scene: Scene, frame_size: tuple[int, int] | None = (150, 150), reach: float = REACH,
                 domain: DomainSpec | None = None) -> None:
        if frame_size is not None and not (
                isinstance(frame_size, (tuple, list)) and len(frame_size) == 2
                and all(isinstance(v, int) and not isinstance(v, bool) and v > 0 for v in frame_size)):
            raise SimulatorError(f"frame_size: expected (height, width), two positive integers, or None; found {frame_size!r}")
        self.scene = scene
        self.frame_size = None if frame_size is None else (int(frame_size[0]), int(frame_size[1]))
        self.camera = Camera(image_size=self.frame_size)
        self.reach = reach
        self.domain = domain or load_domain(scene.world.domain)
        self.grid = OccupancyGrid.from_scene(scene.floor_plan, scene.world, self.domain.ontology)
        x0, z0, x1, z1 = scene.floor_plan.extent
        self._room_lo = np.array([x0, 0.0, z0])
        self._room_hi = np.array([x1, scene.floor_plan.wall_height, z1])
        notches = scene.floor_plan.wall_boxes[4:]  # the first four are the border, the room box's inside
        self._wall_lo = np.array([b[0] for b in notches], dtype=float).reshape(-1, 3)
        self._wall_hi = np.array([b[1] for b in notches], dtype=float).reshape(-1, 3)
        self._unsettled: list[weakref.ref[RenderedObservation]] = []
        """The observations whose visible instances may not be found yet: found before the geometry changes."""
        self.reset()

    # -- the Environment protocol ------------------------------------------------------------------
    def reset(self) -> Observation:
        """Back to the scene's start: its world state, the agent at its start pose, counters at zero."""
        self._settle()
        self.house = Household(self.scene.world, self.domain, self.scene.floor_plan)
        self._cutouts = _sink_cutouts(self.house)
        start = self.scene.start
        if not self.grid.pose_free(start):
            cells = self.grid.largest_region()
            if cells:
                row, column = min(cells, key=lambda rc: (math.dist(self.grid.centre(*rc), (start.x, start.z)), rc))
                start = replace(start, x=self.grid.centre(row, column)[0], z=self.grid.centre(row, column)[1])
        self.pose = start
        self.steps = 0
        self.failed_actions = 0
        self.path: list[Pose] = [start]
        self._version = self._geometry = -1
        self._visible_cache: dict[tuple[Pose, int], np.ndarray] = {}
        self._sight_cache: dict[tuple[float, float, int], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self._observation: tuple[tuple[Pose, int, int], Observation] | None = None
        return self.observation()

    def step(self, action: Action) -> StepResult:
        """Do one action; a failed one changes nothing and says why."""
        self.steps += 1
        reason = self._act(action)
        if reason is not None:
            self.failed_actions += 1
        return StepResult(self.observation(), reason is None, reason)

    def observation(self) -> Observation:
        """What the agent sees now: the instances in view with their true states, and frames if rendered
        (the same object until the next step)."""
        key = (self.pose, self.house.version, self.steps)
        if self._observation is not None and self._observation[0] == key:
            return self._observation[1]
        observation = self._observe()
        self._observation = (key, observation)
        return observation

    def _observe(self) -> Observation:
        self._refresh()
        if self.frame_size is None:
            return Observation(self.pose, self.house.holding, self._sights(self.pose, self._perceived), extras={"step": self.steps},
                               camera=self.camera, floor_plan=self.scene.floor_plan)
        frames = partial(render, self.camera, self.pose, self.frame_size, *self._scene_boxes, self._room_lo, self._room_hi)
        observation = RenderedObservation(self.pose, self.house.holding, (), self._ids, extras={"step": self.steps},
                                          camera=self.camera, floor_plan=self.scene.floor_plan, frames=frames,
                                          sights=partial(self._sights, self.pose, self._perceived))
        self._unsettled = [ref for ref in self._unsettled if (kept := ref()) is not None and not kept.settled]
        self._unsettled.append(weakref.ref(observation))
        return observation

    def _sights(self, pose: Pose, perceived: list[Instance]) -> tuple[Instance, ...]:
        """The instances visible from `pose`, as `perceived` (the records at the step) holds them."""
        return tuple(map(perceived.__getitem__, self._visible(pose).tolist()))

    def _settle(self) -> None:
        """Find the visible instances of every observation that has not read them, before the geometry they
        depend on changes."""
        for ref in self._unsettled:
            observation = ref()
            if observation is not None:
                observation.settle()
        self._unsettled = []

    # -- more than the protocol --------------------------------------------------------------------
    def world(self) -> WorldState:
        """The true state now (sliced wholes included, with isSliced), with the agent's pose."""
        self._refresh()
        return WorldState(self._instances, self._agent(), self.scene.world.domain)

    @property
    def holding(self) -> str | None:
        return self.house.holding

    def visible_from(self, pose: Pose, instance: str) -> bool:
        """Whether the instance would be visible from `pose` (the rule interactions use)."""
        self._refresh()
        index = self._index.get(instance)
        return index is not None and bool((self._visible(pose) == index).any())

    def distance(self, instance: str, pose: Pose | None = None) -> float:
        """From the camera to the nearest point of the instance's box, in metres."""
        body = self.house.bodies[instance]
        if body.lo is None or body.hi is None:
            return math.inf
        o = self.camera.origin(pose or self.pose)
        nearest = np.clip(o, body.lo, body.hi)
        return float(np.linalg.norm(o - nearest))

    def can_interact(self, instance: str, pose: Pose | None = None) -> bool:
        """Visible and within reach from `pose` (now, by default)."""
        pose = pose or self.pose
        return (instance in self.house.bodies and instance not in self.house.gone
                and self.visible_from(pose, instance) and self.distance(instance, pose) <= self.reach)

    def route_to(self, instance: str, reach: float = NAVIGATION_REACH) -> list[str] | None:
        """`Goto instance` for an oracle: the fewest primitive actions from the agent's pose to a pose from which
        the instance can be handled by id and by a view point (visible, within the simulator's reach, its box
        within `reach` on the floor as DANLI navigated); None when there is none (in a closed container, say)."""
        if instance not in self.house.bodies or instance in self.house.gone:
            return None
        self._refresh()
        target = self._instances[self._index[instance]]
        def handy(pose: Pose) -> bool:
            return self.can_interact(instance, pose) and self.point_for(instance, pose) is not None

        found = plan_to_instance(self.grid, self.pose, target, reach, handy, self.reach, camera=self.camera)
        return None if found is None else found[0]

    def teleport(self, pose: Pose) -> bool:
        """Put the agent at a pose (snapped to its cell's centre) if the cell is free and the heading and pitch
        are allowed; not a step. For oracles and tests, like AI2-THOR's TeleportFull."""
        lowest, highest = self.camera.pitch_limits
        if pose.heading % 90 or pose.pitch % 30 or not lowest <= pose.pitch <= highest:
            return False
        if not self.grid.pose_free(pose):
            return False
        x, z = self.grid.centre(*self.grid.cell_of(pose.x, pose.z))
        self.pose = Pose(x, z, pose.heading % 360, pose.pitch)
        self.path.append(self.pose)
        return True

    # -- acting ------------------------------------------------------------------------------------
    def _act(self, action: object) -> str | None:
        if not isinstance(action, Action) or not isinstance(action.name, str):
            return "unknown action"
        name = action.name
        if name == "Stop":
            return None
        if name in MOVES:
            return self._move(name)
        if name in ("Turn Left", "Turn Right"):
            pose = self.pose
            self.pose = Pose(pose.x, pose.z, (pose.heading + (90 if name == "Turn Right" else -90)) % 360, pose.pitch)
            self.path.append(self.pose)
            return None
        if name in ("Look Up", "Look Down"):
            pitch = self.pose.pitch + (30 if name == "Look Down" else -30)
            lowest, highest = self.camera.pitch_limits
            if not lowest <= pitch <= highest:
                return "pitch limit"
            self.pose = Pose(self.pose.x, self.pose.z, self.pose.heading, pitch)
            self.path.append(self.pose)
            return None
        if name not in INTERACTION_ACTIONS:
            return "unknown action"
        target, reason = self._target(action)
        if reason is not None:
            return reason
        return interact(self.house, name, target)  # type: ignore[arg-type]

    def _move(self, name: str) -> str | None:
        dx, dz = move_offset(name, self.pose.heading)
        x, z = self.pose.x + dx * self.grid.cell, self.pose.z + dz * self.grid.cell
        if not self.grid.pose_free(Pose(x, z)):
            return "blocked"
        self.pose = Pose(round(x, 4), round(z, 4), self.pose.heading, self.pose.pitch)
        self.path.append(self.pose)
        return None

    def _target(self, action: Action) -> tuple[str | None, str | None]:
        """The instance an interaction addresses, or the reason there is none the agent can reach."""
        if action.instance is not None:
            ident = action.instance
            if not isinstance(ident, str) or ident not in self.house.bodies or ident in self.house.gone:
                return None, "no such instance"
            if not self.visible_from(self.pose, ident):
                return None, "not visible"
        elif action.point is not None:
            point = _valid_point(action.point)
            if point is None:
                return None, "point outside the view"
            hit = self.instance_at(point)
            if hit is None:
                return None, "nothing there"
            ident = hit
        else:
            return None, "no target"
        if self.distance(ident) > self.reach:
            return None, "too far"
        return ident, None

    def instance_at(self, point: tuple[float, float], pose: Pose | None = None) -> str | None:
        """The instance the ray through a view point hits first (the one the segmentation shows there), from
        `pose` (now, by default)."""
        self._refresh()
        pose = pose or self.pose
        direction = self.camera.point_ray(pose, point)
        lo, hi, labels, hollow = self._scene_boxes
        size = self.frame_size
        order = None if size is None else (lambda boxes: draw_order(self.camera, pose, size, lo[boxes], hi[boxes]))
        k, t = cast(self.camera.origin(pose), direction, lo, hi, hollow, order)
        room = _room_exit(self.camera.origin(pose), direction, self._room_lo, self._room_hi)
        if k < 0 or labels[k] < 0 or t > room:
            return None
        return self._ids[labels[k]]

    # -- derived tables ----------------------------------------------------------------------------
    def point_for(self, instance: str, pose: Pose | None = None) -> tuple[float, float] | None:
        """A view point (y, x) at which the view from `pose` (now, by default) shows the instance, so that an
        interaction at that point acts on it: the projection of its centre if that shows it, else the first of
        a 7 x 7 lattice over its image, centre outwards, else (with frames, now) a pixel of its mask; None when
        nothing of it shows. What an oracle records for TEACh-style replay."""
        self._refresh()
        pose = pose or self.pose
        k = self._index.get(instance)
        if k is None or not np.any(self._labels == k):
            return None
        pieces = np.flatnonzero(self._labels == k)
        in_view, rects, _ = self.camera.box_view_rects(pose, self._lo[pieces], self._hi[pieces])
        (cy, cx), depth = self.camera.project(pose, self._centre[pieces[0]])
        candidates = [(float(cy), float(cx))] if depth > self.camera.near else []
        for (y0, x0, y1, x1), shown in zip(rects, in_view, strict=False):
            if shown:
                ys = np.linspace(max(y0, 0.0), min(y1, 1.0), 9)[1:-1]
                xs = np.linspace(max(x0, 0.0), min(x1, 1.0), 9)[1:-1]
                middle = ((y0 + y1) / 2, (x0 + x1) / 2)
                candidates += sorted(((float(y), float(x)) for y in ys for x in xs),
                                     key=lambda p: (p[0] - middle[0]) ** 2 + (p[1] - middle[1]) ** 2)
        for point in candidates:
            if 0.0 <= point[0] <= 1.0 and 0.0 <= point[1] <= 1.0 and self.instance_at(point, pose) == instance:
                return point
        if self.frame_size is not None and pose == self.pose:
            from danli_plan.view_point import point_on

            return point_on(self.observation(), instance)
        return None

    def _refresh(self) -> None:
        """Rebuild the box tables after the household changed."""
        house = self.house
        if self._version == house.version:
            return
        self._instances = house.instances()
        self._perceived = [i if i.observed else replace(i, observed=True) for i in self._instances]
        self._version = house.version
        if self._geometry == house.geometry:
            return  # only states changed: boxes, visibility and lines of sight stay
        self._settle()
        self._ids = tuple(house.bodies)
        self._index = {ident: k for k, ident in enumerate(self._ids)}
        lo, hi, labels, hollow, solid = [], [], [], [], []
        for k, ident in enumerate(self._ids):
            body = house.bodies[ident]
            cls = house.ontology.classes.get(body.cls)
            if (body.lo is None or cls is None or cls.structural or ident in house.gone or house.with_agent(ident)
                    or house.enclosed(ident)):
                continue
            is_hollow = house.hollow(body)
            blocks = not is_hollow and "pickupable" not in cls.affordances
            for plo, phi in self._cutouts.get(ident, [(body.lo, body.hi)]):
                lo.append(plo)
                hi.append(phi)
                labels.append(k)
                hollow.append(is_hollow)
                solid.append(blocks)
        self._lo = np.array(lo, dtype=float).reshape(-1, 3)
        self._hi = np.array(hi, dtype=float).reshape(-1, 3)
        self._labels = np.array(labels, dtype=np.int32)
        self._hollow = np.array(hollow, dtype=bool)
        self._solid = np.array(solid, dtype=bool)
        shrink = np.minimum(LINE_OF_SIGHT_SLACK, (self._hi - self._lo) * 0.4)
        block_lo = np.vstack([(self._lo + shrink)[self._solid], self._wall_lo])
        block_hi = np.vstack([(self._hi - shrink)[self._solid], self._wall_hi])
        self._block_lo, self._block_hi = block_lo, block_hi
        walls = len(self._wall_lo)
        self._scene_boxes = (np.vstack([self._lo, self._wall_lo]), np.vstack([self._hi, self._wall_hi]),
                             np.concatenate([self._labels, np.full(walls, -1, dtype=np.int32)]),
                             np.concatenate([self._hollow, np.zeros(walls, dtype=bool)]))
        self._block_related = np.concatenate([self._labels[self._solid], np.full(len(self._wall_lo), len(self._ids), dtype=np.int32)])
        self._block_centre = (block_lo + block_hi) / 2
        self._block_radius = np.sqrt((((block_hi - block_lo) / 2) ** 2).sum(axis=1))
        inset = np.minimum(0.02, (self._hi - self._lo) / 4)
        self._centre = (self._lo + self._hi) / 2
        self._inset_lo, self._inset_hi = self._lo + inset, self._hi - inset
        n = len(self._ids)
        related = np.eye(n + 1, dtype=bool)  # the last row and column stand for walls
        for k, ident in enumerate(self._ids):
            for a in house.ancestors(ident):
                j = self._index[a]
                related[k, j] = related[j, k] = True
        self._related_pieces, self._related_blockers = np.nonzero(related[self._labels[:, None], self._block_related[None, :]])
        self._candidates = np.unique(self._labels)
        self._visible_cache = {}
        self._sight_cache = {}
        self._geometry = house.geometry

    def _visible(self, pose: Pose) -> np.ndarray:
        """Indices (into the instance table) of the visible instances: some box of theirs in view, and one of
        three points (its centroid, its point nearest the camera, its point nearest the view axis) in view
        with nothing solid between it and the camera but the instance's own containers or contents."""
        key = (pose, self._geometry)  # the geometry of the box tables, which `_settle` reads before they change
        cached = self._visible_cache.get(key)
        if cached is not None:
            return cached
        if len(self._visible_cache) > _CACHE_LIMIT:
            self._visible_cache = {}
        result = self._compute_visible(pose)
        self._visible_cache[key] = result
        return result

    def _compute_visible(self, pose: Pose) -> np.ndarray:
        if not len(self._lo):
            return np.zeros(0, dtype=np.int64)
        frame = basis(pose.heading, pose.pitch)
        o = self.camera.origin(pose)
        closest, clear_centre, clear_closest = self._sight_from(pose.x, pose.z)
        centre = self._centre
        along = np.sqrt(((centre - o) ** 2).sum(axis=1))
        look = np.clip(o + frame[:, 2] * along[:, None], self._inset_lo, self._inset_hi)
        c = (np.stack([centre, closest, look]) - o) @ frame  # (3, pieces, 3)
        z = c[..., 2]
        near = self.camera.near
        half_width, half_height = self.camera.half_extent
        safe = np.where(z > near, z, near)
        in_view = (z > near) & (np.abs(c[..., 0] / safe) <= half_width) & (np.abs(c[..., 1] / safe) <= half_height)
        seen = np.zeros(len(self._ids), dtype=bool)
        seen[self._labels[(in_view[0] & clear_centre) | (in_view[1] & clear_closest)]] = True
        pieces = np.flatnonzero(in_view[2] & ~seen[self._labels])
        if len(pieces):
            # only blockers that reach into the view can stand between the camera and a point in view
            near_view = self.camera.spheres_near_view(pose, self._block_centre, self._block_radius)
            owners = self._labels[pieces]
            seen[owners[self._line_of_sight(o, look[pieces], pieces, np.flatnonzero(near_view))]] = True
        return np.flatnonzero(seen)

    def _sight_from(self, x: float, z: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """From the camera at (x, z): each piece's point nearest the camera, and whether its centre and that
        point are in the line of sight (cached per position; no view direction involved)."""
        key = (x, z, self._geometry)
        cached = self._sight_cache.get(key)
        if cached is not None:
            return cached
        if len(self._sight_cache) > _CACHE_LIMIT:
            self._sight_cache = {}
        o = np.array([x, self.camera.height, z])
        closest = np.clip(o, self._inset_lo, self._inset_hi)
        every, blockers = np.arange(len(self._lo)), np.arange(len(self._block_lo))
        result = (closest, self._line_of_sight(o, self._centre, every, blockers),
                  self._line_of_sight(o, closest, every, blockers))
        self._sight_cache[key] = result
        return result

    def _line_of_sight(self, o: np.ndarray, points: np.ndarray, pieces: np.ndarray, blockers: np.ndarray) -> np.ndarray:
        """For each point (one per piece in `pieces`, no piece twice), whether none of the `blockers` (solid
        boxes, but the piece's own containers and contents) lies between it and the camera."""
        if not len(blockers):
            return np.ones(len(points), dtype=bool)
        d = points - o
        d = np.where(np.abs(d) < 1e-12, 1e-12, d)
        inv = 1.0 / d
        blo, bhi = self._block_lo[blockers], self._block_hi[blockers]
        near = np.full((len(points), len(blo)), -np.inf)
        far = np.full((len(points), len(blo)), np.inf)
        for axis in range(3):
            a = (blo[:, axis] - o[axis])[None, :] * inv[:, axis, None]
            b = (bhi[:, axis] - o[axis])[None, :] * inv[:, axis, None]
            np.maximum(near, np.minimum(a, b), out=near)
            np.minimum(far, np.maximum(a, b), out=far)
        crosses = (far >= near) & (near < 1.0 - 1e-6) & (far > 1e-6)
        row = np.full(len(self._lo), -1)
        row[pieces] = np.arange(len(pieces))
        column = np.full(len(self._block_lo), -1)
        column[blockers] = np.arange(len(blockers))
        r, c = row[self._related_pieces], column[self._related_blockers]
        both = (r >= 0) & (c >= 0)
        crosses[r[both], c[both]] = False  # a container does not hide what is in it, nor its contents it
        return np.asarray(~crosses.any(axis=1), dtype=bool)

    def _agent(self) -> Agent:
        return Agent((self.pose.x, AGENT_Y, self.pose.z), float(self.pose.heading), self.house.holding)


def _valid_point(point: object) -> tuple[float, float] | None:
    if not isinstance(point, (tuple, list)) or len(point) != 2:
        return None
    try:
        y, x = float(point[0]), float(point[1])
    except (TypeError, ValueError):
        return None
    if isinstance(point[0], bool) or isinstance(point[1], bool) or not (0.0 <= y <= 1.0 and 0.0 <= x <= 1.0):
        return None
    return y, x


def _room_exit(origin: np.ndarray, direction: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> float:
    safe = np.where(np.abs(direction) < 1e-12, 1e-12, direction)
    a, b = (lo - origin) / safe, (hi - origin) / safe
    return float(np.maximum(a, b).min())


def _sink_cutouts(house: Household) -> dict[str, list[tuple[tuple[float, float, float], tuple[float, float, float]]]]:
    """Countertops with a sink set into them, as the boxes of the countertop around the sink's hole."""
    result = {}
    sinks = [b for b in house.bodies.values() if b.cls == "Sink" and b.lo is not None]
    for counter in (b for b in house.bodies.values() if b.cls == "CounterTop" and b.lo is not None):
        (x0, y0, z0), (x1, y1, z1) = counter.lo, counter.hi  # type: ignore[misc]
        holes = [s for s in sinks if s.lo[0] < x1 and s.hi[0] > x0 and s.lo[2] < z1 and s.hi[2] > z0  # type: ignore[index]
                 and s.lo[1] < y1 and s.hi[1] > y0]  # type: ignore[index]
        if len(holes) != 1:
            continue
        (sx0, _, sz0), (sx1, _, sz1) = holes[0].lo, holes[0].hi  # type: ignore[misc]
        sx0, sx1, sz0, sz1 = max(sx0, x0), min(sx1, x1), max(sz0, z0), min(sz1, z1)
        pieces = [((x0, y0, z0), (sx0, y1, z1)), ((sx1, y0, z0), (x1, y1, z1)),
                  ((sx0, y0, z0), (sx1, y1, sz0)), ((sx0, y0, sz1), (sx1, y1, z1))]
        result[counter.id] = [(lo, hi) for lo, hi in pieces if all(h - low > 1e-6 for low, h in zip(lo, hi, strict=False))]
    return result
