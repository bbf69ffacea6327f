"""The agent's motion layer on its own occupancy map: the room's outline (the floor plan the environment
describes in its observations), minus the footprints of the furniture it has seen, minus cells where it bumped
into something. Goto walks the shortest path (danli_plan.navigation) to a viewpoint of the target; a collision
marks the cell and is reported so that the recovery tree can have the path recomputed. Heights and pitches come
from the camera in the observation: nothing here knows which environment it is in.

With a perception that grounds frames (a FramePerception) the map is the one it builds from depth (no room
outline), an instance is visible when the latest frame showed it, and a click goes to a point of its mask
there; the path is computed again only when a cell on the rest of the way becomes blocked (on the map of the
frames grounded so far: a frame of a walk may wait, grounding.keyframes), and the last frame of a walk is
grounded on arrival. Goto prefers the viewpoints from which the agent's own table leaves a line of sight to
the target (`sight.py`); an instance not in view from the viewpoint Goto reached (hidden behind something
there, or, in frames, too small) is looked for from other viewpoints, with frames first from those where a
grounded frame showed it (`FramePerception.seen_from`: a candle low in a cabinet hides behind the countertop's
edge from close above, which the table's boxes may not tell). With frames, where the map shows no way
at all, walls one cell thick are tried (noisy depth blocks cells for good), and after an interaction on a
target failed, Goto goes nearer to it (a box from noisy depth may reach nearer than the thing)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from danli_plan.agent.actor import Actor
from danli_plan.agent.perception import FramePerception
from danli_plan.agent.sight import Sightlines
from danli_plan.camera import Camera
from danli_plan.environment import Action, Pose
from danli_plan.errors import DanliError
from danli_plan.floor_plan import FloorPlan
from danli_plan.navigation import (
    LOOK_STEP,
    MOVES,
    OccupancyGrid,
    box_distance,
    cells_within,
    facing_actions,
    floor_distance,
    footprints,
    move_offset,
    plan_to_instance,
)
from danli_plan.ontology import Ontology
from danli_plan.view_point import point_on
from danli_plan.world import Instance

TEACH_REACH = 1.5
"""TEACh's interaction limit: where nothing is within DANLI's 1.35 m (low in a cabinet), go this close."""
MAX_LEGS = 6
"""Paths computed again on the way to one target when newly seen furniture blocks the current one."""
BACK_STEPS = 2
"""Steps back from a target not in view (the edge of its cabinet hides it from close above), within TEACH_REACH."""
OTHER_VIEWPOINTS = 3
"""Viewpoints besides the first from which the agent looks for an instance it cannot see."""
VIEW_M = 1.5
"""The farthest a viewpoint's camera may be from the target's box (the simulator's reach)."""
DOOR_M = 1.0
"""With frames, how far from a container the agent opens (by its box, on the floor) the cells free before the Open
stay free: its door or drawer reaches into the aisle, and the frames block the cells around it for good, while the
simulator blocks a container by its closed box (two drawers a search opened cut the way to the fridge)."""
CLOSE_M = 1.0
"""With frames, how near a step closer goes to a target an interaction failed on (the box noisy depth gives may
reach nearer than the thing: `too far` from a viewpoint within VIEW_M of it)."""
CLOSER_M = 0.05
"""With frames, how much nearer than where an interaction on it failed the viewpoints of a target are from then on
(by its box): a thing low in a cabinet or the fridge is never within CLOSE_M of a camera 1.5 m up, and its nearest
viewpoint within VIEW_M may be where the agent stood."""


class NavigatorError(DanliError):
    """An environment whose observations do not describe what navigation needs."""


class Navigator:
    """Implements the Motion protocol (danli_plan.agent.motion) for one episode."""

    def __init__(self, ontology: Ontology) -> None:
        self.floor_plan: FloorPlan | None = None
        self.ontology = ontology
        self.bumped: set[tuple[int, int]] = set()
        self.near: dict[str, float] = {}
        """With frames, id -> the farthest (by its box) a viewpoint may be after an interaction on it failed: Goto
        tries within CLOSE_M of it first, then within this, then within VIEW_M."""
        self._grid: OccupancyGrid | None = None
        self._key: tuple[object, ...] = ()
        self._base: OccupancyGrid | None = None
        """The perception's grid the current one was made from (held: an id of a freed grid may come again)."""
        self.kept_free: set[tuple[int, int]] = set()
        """With frames, cells free before the agent opened something near them (DOOR_M): free unless bumped into."""

    def grid(self, actor: Actor) -> OccupancyGrid:
        """The map from what the agent knows now (rebuilt only when that changed); the agent's own cell is free."""
        memory = actor.memory
        frames = _frames(actor)
        if frames is not None:
            return self._frame_grid(actor, frames)
        outline, origin, cell = self._outline(actor)
        blockers = tuple(sorted(i.id for i in memory.instances.values() if footprints([i], self.ontology)))
        key = (blockers, tuple(sorted(self.bumped)))
        if self._grid is None or key != self._key:
            grid = OccupancyGrid(outline.copy(), origin, cell)
            grid.block(footprints(memory.instances.values(), self.ontology))
            for row, column in self.bumped:
                grid.free[row, column] = False
            if self._grid is None or not np.array_equal(grid.free, self._grid.free):
                self._grid = grid  # else the old grid stays: nothing changed on the floor
            self._key = key
        here = self._grid.cell_of(memory.pose.x, memory.pose.z)
        rows, columns = self._grid.free.shape
        if 0 <= here[0] < rows and 0 <= here[1] < columns and not self._grid.free[here]:
            self._grid.free[here] = True
        return self._grid

    def _frame_grid(self, actor: Actor, frames: FramePerception) -> OccupancyGrid:
        """The perception's grid minus the cells bumped into (a new object only when a cell changed)."""
        base = frames.occupancy()
        if base is None:
            raise NavigatorError("the perception has no map yet: expected a first usable frame before moving")
        key = (len(self.bumped), len(self.kept_free))
        if self._grid is None or self._key != key or base is not self._base:
            grid = OccupancyGrid(base.free.copy(), base.origin, base.cell)
            rows, columns = grid.free.shape
            for row, column in self.kept_free - self.bumped:
                if 0 <= row < rows and 0 <= column < columns:
                    grid.free[row, column] = True
            for row, column in self.bumped:
                if grid.is_free(row, column):
                    grid.free[row, column] = False
            if self._grid is None or not np.array_equal(grid.free, self._grid.free):
                self._grid = grid
            self._key, self._base = key, base
        here = self._grid.cell_of(actor.memory.pose.x, actor.memory.pose.z)
        if not self._grid.is_free(*here):
            rows, columns = self._grid.free.shape
            if 0 <= here[0] < rows and 0 <= here[1] < columns:
                self._grid.free[here] = True
        return self._grid

    def look_around(self, actor: Actor) -> None:
        """Three quarter turns: with the view the agent already has, every direction seen once (a fourth turn
        would only see the first view again)."""
        for _ in range(3):
            actor.act(Action("Turn Left"))

    def goto(self, actor: Actor, instance: Instance, until: Callable[[], bool] | None = None,
             avoid: frozenset[tuple[int, int]] = frozenset(), seen: bool = False) -> str | None:
        """Walk to a viewpoint of the instance (one not on the `avoid` cells; with `seen`, one from which a frame
        showed it if there is one); None on arrival or once `until` holds after a step, else the error."""
        for _ in range(MAX_LEGS):
            grid, opened = self.grid(actor), False
            pose = actor.memory.pose
            found = self._route(actor, grid, instance, avoid, seen=seen)
            if found is None and _frames(actor) is not None:
                grid, opened = self._opened(grid), True
                found = self._route(actor, grid, instance, avoid, seen=seen)
            if found is None:
                return "no_path"
            actions, _ = found
            replanned = False
            cells = _cells_on(grid, pose, actions) if _frames(actor) is not None else []
            for k, name in enumerate(actions):
                result = actor.act(Action(name))
                if not result.success and name in MOVES:
                    self._bump(actor, actor.memory.pose, name)
                    return "collision"
                if until is not None and until():
                    return None
                if name in MOVES and self._blocked(actor, grid, cells[k + 1:], opened):  # plan the rest of the way again
                    replanned = True
                    break
            if not replanned:
                if (frames := _frames(actor)) is not None:
                    frames.refresh()  # the walk's last frame may have been skipped: the agent decides on it next
                return None
        return "no_path"

    def _route(self, actor: Actor, grid: OccupancyGrid, instance: Instance, avoid: frozenset[tuple[int, int]],
               strict: bool = False, seen: bool = False) -> tuple[list[str], Pose] | None:
        """The shortest way on the grid to a viewpoint of the instance, preferring those with a line of sight (and,
        for an instance an interaction failed on, the nearer ones: `near`); `strict`: only those nearer than where
        an interaction on it failed; `seen`: first those from which a frame showed it."""
        camera, pose = self._camera(actor), actor.memory.pose
        sight = Sightlines(actor.memory.instances, self.ontology, camera, instance, actor.memory.holding,
                           open_blocks=_frames(actor) is not None)
        limits = self._limits(instance.id)
        frames = _frames(actor)
        shown = frames.seen_from(instance.id) if seen and frames is not None else ()
        for limit in limits[:-1] if strict and len(limits) > 1 else limits:
            if shown and (found := self._to_seen(grid, pose, instance, shown, avoid, limit, camera)) is not None:
                return found
            for accept in (_avoiding(grid, avoid, sight), _avoiding(grid, avoid)):
                found = (plan_to_instance(grid, pose, instance, accept=accept, max_distance=limit, camera=camera)
                         or plan_to_instance(grid, pose, instance, TEACH_REACH, accept, limit, camera=camera))
                if found is not None:
                    return found
        return None

    @staticmethod
    def _to_seen(grid: OccupancyGrid, pose: Pose, instance: Instance, seen: tuple[Pose, ...], avoid: frozenset[tuple[int, int]],
                 limit: float, camera: Camera) -> tuple[list[str], Pose] | None:
        """The shortest way to one of the poses from which a frame showed the instance, within `limit` of its box
        and TEACH_REACH of it on the floor: what a frame showed from there it shows again, where the agent's own
        table may leave a line of sight that the thing's container does not (a candle low in a cabinet, hidden from
        close above by the countertop's edge)."""
        goals = [p for p in reversed(seen) if grid.is_free(*grid.cell_of(p.x, p.z)) and grid.cell_of(p.x, p.z) not in avoid
                 and floor_distance(p.x, p.z, instance) <= TEACH_REACH and box_distance(p.x, p.z, instance, camera) <= limit]
        return grid.path_to_any(pose, goals) if goals else None

    def _limits(self, ident: str) -> tuple[float, ...]:
        """The farthest a viewpoint of the instance may be, tried in turn (see `near`)."""
        if ident not in self.near:
            return (VIEW_M,)
        nearer = self.near[ident]
        return tuple(sorted({min(CLOSE_M, nearer), nearer, VIEW_M}))

    def _opened(self, grid: OccupancyGrid) -> OccupancyGrid:
        """The map with its walls one cell thick opened (a blocked cell between free ones on opposite sides) where
        the agent has not bumped: with frames, a few noisy depth readings block a cell for good and can cut the
        room in two, so where the map shows no way at all the agent tries these (a collision marks the cell)."""
        padded = np.pad(grid.free, 1, constant_values=False)
        free = (grid.free | (padded[:-2, 1:-1] & padded[2:, 1:-1]) | (padded[1:-1, :-2] & padded[1:-1, 2:]))
        rows, columns = free.shape
        for row, column in self.bumped:
            if 0 <= row < rows and 0 <= column < columns:
                free[row, column] = False
        return OccupancyGrid(free, grid.origin, grid.cell)

    def _blocked(self, actor: Actor, grid: OccupancyGrid, ahead: list[tuple[int, int]], opened: bool = False) -> bool:
        """Whether the path must be computed again: newly seen furniture changed the map (for a perception from
        frames, whose map changes with every frame: blocked a cell still ahead, on the `opened` map when the way
        was found there)."""
        now = self.grid(actor)
        if _frames(actor) is None:
            return now is not grid
        if opened:
            now = self._opened(now)
        return any(not now.is_free(*cell) for cell in ahead)

    def _bump(self, actor: Actor, pose: Pose, action: str) -> None:
        grid = self.grid(actor) if _frames(actor) is not None else OccupancyGrid(*self._outline(actor))
        row, column = grid.cell_of(pose.x, pose.z)
        dc, dr = move_offset(action, pose.heading)
        self.bumped.add((row + dr, column + dc))

    def face(self, actor: Actor, instance: Instance, elsewhere: bool = True) -> bool:
        """Turn to the instance (with frames, also look down and up), and when it still does not show (hidden
        behind something from here, or too small to cover a pixel), walk to up to OTHER_VIEWPOINTS other
        viewpoints (none without `elsewhere`), those from which a frame showed it first (`_to_seen`), and look from
        there. A viewpoint tried is not tried again: both the cell Goto reached and the one a step back from it left
        the agent in."""
        grid = self.grid(actor)
        tried = {grid.cell_of(actor.memory.pose.x, actor.memory.pose.z)}
        if self._face_here(actor, instance):
            return True
        if instance.centroid is None or not elsewhere:
            return False
        for _ in range(OTHER_VIEWPOINTS):
            tried.add(grid.cell_of(actor.memory.pose.x, actor.memory.pose.z))
            if self.goto(actor, instance, avoid=frozenset(tried), seen=True) is not None:
                return False
            tried.add(grid.cell_of(actor.memory.pose.x, actor.memory.pose.z))
            if self._face_here(actor, instance):
                return True
        return False

    def _face_here(self, actor: Actor, instance: Instance) -> bool:
        if self._visible(actor, instance.id):
            return True
        actions = facing_actions(actor.memory.pose, instance, self._camera(actor)) if instance.centroid is not None else None
        for name in actions or ():
            actor.act(Action(name))
        if _frames(actor) is not None:  # a small thing the centre of the view misses may show a look away
            low, high = self._camera(actor).pitch_limits
            for name in ("Look Down", "Look Up", "Look Up"):
                if self._visible(actor, instance.id):
                    break
                pitch = actor.memory.pose.pitch + (LOOK_STEP if name == "Look Down" else -LOOK_STEP)
                if low <= pitch <= high:  # a look past the camera's limits fails and shows nothing new
                    actor.act(Action(name))
        for _ in range(BACK_STEPS):
            if self._visible(actor, instance.id) or not self._step_back(actor, instance):
                break
            for name in facing_actions(actor.memory.pose, instance, self._camera(actor)) or ():
                actor.act(Action(name))
        return self._visible(actor, instance.id)

    def _step_back(self, actor: Actor, instance: Instance) -> bool:
        """One step backward when the cell behind is free and the target stays within reach; whether it was made."""
        grid, pose = self.grid(actor), actor.memory.pose
        dc, dr = move_offset("Backward", pose.heading)
        row, column = grid.cell_of(pose.x, pose.z)
        if (instance.centroid is None or not grid.is_free(row + dr, column + dc)
                or box_distance(pose.x + dc * grid.cell, pose.z + dr * grid.cell, instance, self._camera(actor)) > TEACH_REACH):
            return False
        if actor.act(Action("Backward")).success:
            return True
        self._bump(actor, pose, "Backward")
        return False

    def _outline(self, actor: Actor) -> tuple[np.ndarray, tuple[float, float], float]:
        """The room's free floor, grid origin and cell, from the floor plan the environment describes in its
        observations (read once)."""
        if self.floor_plan is None:
            self.floor_plan = actor.observation.floor_plan if actor.observation is not None else None
            if self.floor_plan is None:
                raise NavigatorError("the environment's observation has no `floor_plan`: expected the room's outline "
                                     "(danli_plan.floor_plan.FloorPlan); hint: put one in every Observation")
        return self.floor_plan.inside, self.floor_plan.origin, self.floor_plan.cell

    @staticmethod
    def _camera(actor: Actor) -> Camera:
        """The camera the environment describes in its latest observation."""
        return actor.observation.camera if actor.observation is not None else Camera()

    def _visible(self, actor: Actor, ident: str) -> bool:
        frames = _frames(actor)
        if frames is not None:
            return frames.sees(ident) and ident in actor.memory.instances
        observation = actor.observation
        return observation is not None and any(i.id == ident for i in observation.visible) and ident in actor.memory.instances

    def step_closer(self, actor: Actor, target: str, elsewhere: bool = True) -> None:
        """With frames, walk to a viewpoint of the target nearer than where the agent stands, within CLOSE_M of it if
        there is one (and go that near from then on: `near`); else (or without frames) one step forward if the cell
        ahead is free; then face the target (from other viewpoints too, with `elsewhere`: see `face`)."""
        instance = actor.memory.instances.get(target)
        pose = actor.memory.pose
        if _frames(actor) is not None and instance is not None and instance.centroid is not None:
            here = box_distance(pose.x, pose.z, instance, self._camera(actor))
            self.near[target] = min(self.near.get(target, VIEW_M), here - CLOSER_M)
            nearer = self._route(actor, self.grid(actor), instance, frozenset(), strict=True)
            if nearer is not None and self.goto(actor, instance) is None:
                self.face(actor, instance, elsewhere)
                return
        grid, pose = self.grid(actor), actor.memory.pose
        row, column = grid.cell_of(pose.x, pose.z)
        dc, dr = move_offset("Forward", pose.heading)
        if grid.is_free(row + dr, column + dc) and not actor.act(Action("Forward")).success:
            self._bump(actor, pose, "Forward")
        instance = actor.memory.instances.get(target)
        if instance is not None:
            self.face(actor, instance, elsewhere)

    def click(self, actor: Actor, action: str, target: str) -> Action:
        """A point inside the target's mask (the projection of its box without frames); the instance id only
        when no point shows it (for a perception from frames, whose ids the environment does not know: no
        target, so that the action fails rather than act on something else). With frames, before an Open, the
        cells free around the container now are kept free (`kept_free`: its opened door is not a wall)."""
        frames = _frames(actor)
        if frames is not None:
            if action == "Open" and (instance := actor.memory.instances.get(target)) is not None and instance.centroid is not None:
                self._keep_free_around(actor, instance)
            return Action(action, point=frames.point_on(target))
        observation = actor.observation
        point = point_on(observation, target) if observation is not None else None
        return Action(action, point=point) if point is not None else Action(action, instance=target)


    def _keep_free_around(self, actor: Actor, instance: Instance) -> None:
        """Keep the cells within DOOR_M of the container that are free now free after it opens."""
        self.kept_free.update(cells_within(self.grid(actor), instance, DOOR_M))

def _frames(actor: Actor) -> FramePerception | None:
    return actor.perception if isinstance(actor.perception, FramePerception) else None


def _cells_on(grid: OccupancyGrid, pose: Pose, actions: list[str]) -> list[tuple[int, int]]:
    """The cell the agent is in after each of the actions, from `pose`."""
    cells = []
    x, z, heading = pose.x, pose.z, pose.heading
    for name in actions:
        if name in MOVES:
            dc, dr = move_offset(name, heading)
            x, z = x + dc * grid.cell, z + dr * grid.cell
        elif name in ("Turn Left", "Turn Right"):
            heading = (heading + (90 if name == "Turn Right" else -90)) % 360
        cells.append(grid.cell_of(x, z))
    return cells


def _avoiding(grid: OccupancyGrid, avoid: frozenset[tuple[int, int]], sight: Sightlines | None = None) -> Callable[[Pose], bool] | None:
    """A viewpoint test that rejects poses on the `avoid` cells and, given `sight`, those without a line of sight
    to the target (None: any viewpoint will do)."""
    if not avoid and sight is None:
        return None
    return lambda pose: grid.cell_of(pose.x, pose.z) not in avoid and (sight is None or sight.clear(pose))
