"""A simulator scene: a floor plan and the true world state in it, and a scene laid out around a saved world
state. Generated scenes come from `danli_plan.sim.scene_generation`."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

from danli_plan.environment import Pose
from danli_plan.errors import DanliError
from danli_plan.floor_plan import CELL, FloorPlan, rectangle
from danli_plan.navigation import OccupancyGrid
from danli_plan.world import Agent, WorldState

SPLITS = ("seen", "unseen")
ROOMS = ("kitchen", "living_room", "bedroom", "bathroom")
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


def scene_from_world(world: WorldState, name: str = "imported", margin: float = 0.5) -> Scene:
    """A scene for a saved world state: a rectangular room around every instance's box (and the agent),
    `margin` metres wider on each side, snapped to the 0.25 m grid. The agent starts where the world puts
    it, or on the free cell nearest the room's centre."""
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
