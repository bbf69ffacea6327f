"""The floor plans of generated kitchens: the base 6 x 5 m kitchen turned by 0, 90, 180 or 270 degrees, with
0 to 1.5 m more floor on the side away from the counters, part of which may be cut off (an L-shaped room).
Seen scenes use the layouts as they are; unseen scenes use their mirror images, which no seen scene uses.
Objects come from `danli_plan.sim.kitchens.generate_kitchen` (60 to 130 instances). Everything is
deterministic for the seed.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from danli_plan.domain import load_domain
from danli_plan.errors import did_you_mean
from danli_plan.floor_plan import CELL, FloorPlan
from danli_plan.navigation import OccupancyGrid
from danli_plan.sim.kitchen_layout import FLOOR_X, FLOOR_Z
from danli_plan.sim.kitchens import generate_kitchen
from danli_plan.sim.scene import AGENT_Y, SPLITS, Scene, SceneSpecError
from danli_plan.world import Agent
from danli_plan.world_io import world_from_dict

OBJECT_RANGE = (60, 130)
PADS = (0.0, 0.5, 1.0, 1.5)  # extra floor beyond the base kitchen's far wall (metres)
NOTCHES = ("none", "left", "right")  # which far corner of the extra floor is cut off (pads of 1 m or more)


@dataclass(frozen=True)
class FloorLayout:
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


def catalogue(split: str) -> tuple[FloorLayout, ...]:
    """The kitchen layouts of a split: seen ones as designed, unseen ones mirrored."""
    if split not in SPLITS:
        raise SceneSpecError(f"split `{split}`: expected one of {', '.join(SPLITS)}{did_you_mean(split, SPLITS)}")
    mirrored = split == "unseen"
    return tuple(FloorLayout(t, mirrored, p, n) for t in range(4) for p in PADS for n in NOTCHES
                 if n == "none" or p >= 1.0)


def generate_kitchen_scene(seed: int, split: str) -> Scene:
    """A seeded kitchen of 60 to 130 instances on a floor plan of the split's catalogue, the agent on a seeded
    free cell of the largest open area. Same seed, same scene."""
    room = "kitchen"
    layouts = catalogue(split)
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


def _moved(entry: dict[str, Any], layout: FloorLayout) -> dict[str, Any]:
    """A world-state instance entry of the base kitchen moved into the layout's room."""
    x, y, z = entry["centroid"]
    sx, sy, sz = entry["size"]
    nx_, nz = layout.point(x, z)
    bx, bz = layout.box_size(sx, sz)
    return {**entry, "centroid": [round(nx_, 4), y, round(nz, 4)], "size": [bx, sy, bz]}
