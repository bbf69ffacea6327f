"""Scenes from saved world states (danli_plan.sim.scene): a room laid out around the instances."""

from __future__ import annotations

from pathlib import Path

from danli_plan.domain import load_domain
from danli_plan.navigation import OccupancyGrid
from danli_plan.sim import scene_from_world
from danli_plan.world_io import load_world

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def test_a_saved_world_state_becomes_a_scene() -> None:
    world = load_world(EXAMPLES / "kitchen.json", load_domain("teach").ontology)
    scene = scene_from_world(world, "kitchen")
    grid = OccupancyGrid.from_scene(scene.floor_plan, scene.world)
    assert grid.pose_free(scene.start)
    x0, z0, x1, z1 = scene.floor_plan.extent
    for instance in world.instances:
        assert x0 <= instance.centroid[0] <= x1 and z0 <= instance.centroid[2] <= z1
