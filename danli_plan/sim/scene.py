"""Scenes for the simulator: a floor plan and the world state in it, generated from a seed or built from a
saved world state.

Generated kitchens take their objects from `danli_plan.scenes.generate_kitchen` (60 to 130 instances) and
their floor plan from a catalogue of layouts: the base 6 x 5 m kitchen turned by 0, 90, 180 or 270 degrees,
with 0 to 1.5 m more floor on the side away from the counters, part of which may be cut off (an L-shaped
room). Seen scenes use the layouts as they are; unseen scenes use their mirror images, which no seen scene
uses. Everything is deterministic for the seed.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from danli_plan.domain import load_domain
from danli_plan.environment import Pose
from danli_plan.errors import DanliError, did_you_mean
from danli_plan.floor_plan import CELL, FloorPlan, rectangle
from danli_plan.scenes import FLOOR_X, FLOOR_Z, generate_kitchen
from danli_plan.world import Agent, WorldState
from danli_plan.world_io import world_from_dict

SPLITS = ("seen", "unseen")
ROOMS = ("kitchen", "living_room", "bedroom", "bathroom")
OBJECT_RANGE = (60, 130)
PADS = (0.0, 0.5, 1.0, 1.5)  # extra floor beyond the base kitchen's far wall (metres)
NOTCHES = ("none", "left", "right")  # which far corner of the extra floor is cut off (pads of 1 m or more)
AGENT_Y = 0.9  # the agent's y in world states, as AI2-THOR reports it
SCENE_FORMAT = "danli-scene"


class SceneSpecError(DanliError):
    """A scene request that cannot be honoured (unknown split or room, bad seed)."""


@dataclass(frozen=True)
class Scene:
    """A floor plan and the true world state in it; the agent starts at the world's agent position (snapped
    to the grid), facing its heading rounded to 90 degrees, with the camera level."""

    floor_plan: FloorPlan
    world: WorldState
    name: str = "scene"
    split: str | None = None
    seed: int | None = None

    @property
    def start(self) -> Pose:
        agent = self.world.agent
        x, z = (agent.position[0], agent.position[2]) if agent.position else (0.0, 0.0)
        row, column = self.floor_plan.cell_of(x, z)
        cx, cz = self.floor_plan.centre(row, column)
        return Pose(cx, cz, round(agent.heading / 90.0) % 4 * 90, 0)


@dataclass(frozen=True)
class Layout:
    """One entry of the floor-plan catalogue."""

    turns: int
    mirrored: bool
    pad: float
    notch: str

    @property
    def name(self) -> str:
        return f"kitchen{'-mirrored' if self.mirrored else ''}-turn{self.turns * 90}-pad{self.pad:g}-{self.notch}"

    @property
    def base_size(self) -> tuple[float, float]:
        return FLOOR_X[1] - FLOOR_X[0], FLOOR_Z[1] - FLOOR_Z[0] + self.pad

    @property
    def size(self) -> tuple[float, float]:
        w, d = self.base_size
        return (d, w) if self.turns % 2 else (w, d)

    def point(self, x: float, z: float) -> tuple[float, float]:
        """A base-kitchen point (x, z) in this layout's room."""
        w, d = self.base_size
        if self.mirrored:
            x = w - x
        return [(x, z), (d - z, x), (w - x, d - z), (z, w - x)][self.turns]

    def box_size(self, sx: float, sz: float) -> tuple[float, float]:
        return (sz, sx) if self.turns % 2 else (sx, sz)

    def rows(self) -> tuple[str, ...]:
        w, d = self.base_size
        columns, rows = round(w / CELL), round(d / CELL)
        inside = np.ones((rows, columns), dtype=bool)
        if self.notch != "none":
            depth = round((self.pad - 0.5) / CELL)
            width = round(2.0 / CELL)
            cut = slice(0, width) if self.notch == "left" else slice(columns - width, columns)
            inside[rows - depth:, cut] = False
        if self.mirrored:
            inside = inside[:, ::-1]
        inside = [inside, inside.T[:, ::-1], inside[::-1, ::-1], inside.T[::-1, :]][self.turns]
        return tuple("".join("." if v else "#" for v in row) for row in inside)


def catalogue(split: str) -> tuple[Layout, ...]:
    """The kitchen layouts of a split: seen ones as designed, unseen ones mirrored."""
    if split not in SPLITS:
        raise SceneSpecError(f"split `{split}`: expected one of {', '.join(SPLITS)}{did_you_mean(split, SPLITS)}")
    mirrored = split == "unseen"
    return tuple(Layout(t, mirrored, p, n) for t in range(4) for p in PADS for n in NOTCHES
                 if n == "none" or p >= 1.0)


def generate_scene(seed: int, room: str = "kitchen", split: str = "seen") -> Scene:
    """A seeded scene: a kitchen of 60 to 130 instances on a floor plan of the split's catalogue, the agent
    on a seeded free cell of the largest open area. Same seed, same scene."""
    from danli_plan.navigation import OccupancyGrid

    if room not in ROOMS:
        raise SceneSpecError(f"room `{room}`: expected one of {', '.join(ROOMS)}{did_you_mean(room, ROOMS)}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise SceneSpecError(f"seed: expected a non-negative integer, found {seed!r}")
    layouts = catalogue(split)
    if room != "kitchen":
        from danli_plan.sim.rooms import generate_room

        return generate_room(seed, room, split)
    rng = random.Random(f"scene-{room}-{split}-{seed}")
    layout = rng.choice(layouts)
    domain = load_domain("teach")
    data = generate_kitchen(2 * seed + (split == "unseen"), objects=OBJECT_RANGE)
    plan = FloorPlan(layout.rows(), (0.0, 0.0), CELL, layout.name, room)
    data["instances"] = [_moved(entry, layout) for entry in data["instances"]]
    world = world_from_dict(data, domain.ontology, f"generated {room} {seed}")
    grid = OccupancyGrid.from_scene(plan, world, domain.ontology)
    cells = grid.largest_region()
    row, column = rng.choice(cells)
    x, z = grid.centre(row, column)
    agent = Agent((x, AGENT_Y, z), float(rng.choice((0, 90, 180, 270))), None)
    return Scene(plan, replace(world, agent=agent), f"{split}_{room}_{seed:04d}", split, seed)


def _moved(entry: dict[str, Any], layout: Layout) -> dict[str, Any]:
    """A world-state instance entry of the base kitchen moved into the layout's room."""
    x, y, z = entry["centroid"]
    sx, sy, sz = entry["size"]
    nx_, nz = layout.point(x, z)
    bx, bz = layout.box_size(sx, sz)
    return {**entry, "centroid": [round(nx_, 4), y, round(nz, 4)], "size": [bx, sy, bz]}


def scene_from_world(world: WorldState, name: str = "imported", margin: float = 0.5) -> Scene:
    """A scene for a saved world state: a rectangular room around every instance's box (and the agent),
    `margin` metres wider on each side, snapped to the 0.25 m grid. The agent starts where the world puts
    it, or on the free cell nearest the room's centre."""
    from danli_plan.navigation import OccupancyGrid

    boxes = [(i.centroid, i.size or (0.0, 0.0, 0.0)) for i in world.instances if i.centroid is not None]
    if not boxes:
        raise SceneSpecError(f"{name}: no instance has a centroid; a scene needs positions to lay out a room")
    xs = [c[0] - s[0] / 2 for c, s in boxes] + [c[0] + s[0] / 2 for c, s in boxes]
    zs = [c[2] - s[2] / 2 for c, s in boxes] + [c[2] + s[2] / 2 for c, s in boxes]
    if world.agent.position is not None:
        xs.append(world.agent.position[0])
        zs.append(world.agent.position[2])
    x0 = math.floor((min(xs) - margin) / CELL) * CELL
    z0 = math.floor((min(zs) - margin) / CELL) * CELL
    plan = rectangle(x0, z0, max(xs) + margin, max(zs) + margin, name)
    grid = OccupancyGrid.from_scene(plan, world)
    cells = grid.largest_region()
    if not cells:
        raise SceneSpecError(f"{name}: the furniture leaves no free floor cell for the agent")
    position = world.agent.position
    if position is not None and grid.pose_free(Pose(position[0], position[2])):
        x, z = position[0], position[2]
    else:
        ox, oz = (position[0], position[2]) if position else ((x0 + plan.extent[2]) / 2, (z0 + plan.extent[3]) / 2)
        row, column = min(cells, key=lambda rc: (math.dist(grid.centre(*rc), (ox, oz)), rc))
        x, z = grid.centre(row, column)
    agent = Agent((x, AGENT_Y if position is None else position[1], z), world.agent.heading, world.agent.holding)
    return Scene(plan, replace(world, agent=agent), name)



def scene_to_dict(scene: Scene) -> dict[str, Any]:
    """The scene as JSON: `{"format": "danli-scene", "name", "split", "seed", "floor_plan", "world"}`."""
    from danli_plan.world_io import world_to_dict

    return {"format": SCENE_FORMAT, "version": 1, "name": scene.name, "split": scene.split, "seed": scene.seed,
            "floor_plan": scene.floor_plan.to_dict(), "world": world_to_dict(scene.world)}


def load_scene(spec: str, split: str = "seen", room: str = "kitchen") -> Scene:
    """A scene named on a command line: a seed (`7`), or a JSON file holding a scene or an episode (both have
    `floor_plan` and `world`) or a bare world state (laid out by `scene_from_world`)."""
    from pathlib import Path

    from danli_plan.world_io import read_world_json

    if spec.isdigit():
        return generate_scene(int(spec), room, split)
    path = Path(spec)
    if not path.exists():
        raise SceneSpecError(f"{spec}: no such file, and not a seed; give a non-negative integer or a JSON file")
    data = read_world_json(path)
    ontology = load_domain("teach").ontology
    if isinstance(data, dict) and "floor_plan" in data:
        if "world" not in data:
            raise SceneSpecError(f"{path}: world: missing; a file with a `floor_plan` needs the `world` in it")
        plan = FloorPlan.from_dict(data["floor_plan"], f"{path}: floor_plan")
        world = world_from_dict(data["world"], ontology, f"{path}: world")
        seed = data.get("seed")
        return Scene(plan, world, str(data.get("name", data.get("instance_id", path.stem))),
                     data.get("split") if isinstance(data.get("split"), str) else None, seed if isinstance(seed, int) else None)
    world = world_from_dict(data, ontology, str(path))
    return scene_from_world(world, path.stem)
