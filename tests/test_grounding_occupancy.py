"""The navigation grid from frames: floor seen is free, objects block within the agent's radius, walls
block their own cell, where the agent stood is free."""

from __future__ import annotations

import numpy as np

from danli_plan.environment import Action, Observation, Pose
from grounding.camera import frame_camera
from grounding.occupancy import FloorMap
from grounding.pointcloud import point_cloud
from tests.helpers.sim_worlds import kitchen_sim


def test_floor_objects_walls_and_where_the_agent_stood() -> None:
    floor = FloorMap((0.0, 0.0), (8, 8), 0.25)
    pose = Pose(1.125, 0.125, heading=0, pitch=45)
    depth = np.zeros((3, 3), dtype=np.float32)
    depth[1, 1] = 1.5 * np.sqrt(2)  # the centre ray meets the floor at z = 1.625
    objects = np.zeros((3, 3), dtype=bool)
    observation = Observation(pose, None)
    floor.update(point_cloud(frame_camera(observation, depth.shape), depth), objects, pose)
    grid = floor.grid()
    assert grid.is_free(*grid.cell_of(1.125, 1.625)) and grid.is_free(*grid.cell_of(1.125, 0.125))
    assert grid.is_free(*grid.cell_of(1.125, 0.875))  # unseen, but between floor seen and where it stood
    assert not grid.is_free(*grid.cell_of(1.875, 1.875))  # outside the box of the floor seen and the cells stood on
    # an object point near the east edge of cell (1.125, 1.125) blocks it and the cell east of it, whose
    # centre is 0.15 m away, not the cell south of it (0.27 m away)
    floor._block(np.array([1.225]), np.array([1.125]))
    floor.wall_points[2, 6] = 1  # a point above the floor in the cell at x = 1.625, z = 0.625, none on it
    floor.floor[6, 7] = True  # floor seen at x = 1.875, z = 1.625: the box now spans x from 1.0 to 2.0
    floor.version += 1
    grid = floor.grid()
    assert not grid.is_free(*grid.cell_of(1.125, 1.125))
    assert not grid.is_free(*grid.cell_of(1.375, 1.125)) and grid.is_free(*grid.cell_of(1.125, 1.375))
    assert not grid.is_free(*grid.cell_of(1.625, 0.625))  # the wall's own cell
    assert grid.is_free(*grid.cell_of(1.375, 0.625))  # next to the wall
    assert grid.is_free(*grid.cell_of(1.125, 0.125))


def test_the_grid_of_a_look_around_agrees_with_the_simulator() -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(64, 64))
    floor = FloorMap((-1.0, -1.0), (24, 24), 0.25)
    observation = sim.observation()
    for _ in range(4):
        labels = observation.segmentation >= 0
        floor.update(point_cloud(frame_camera(observation, observation.depth.shape), observation.depth), labels, observation.pose)
        observation = sim.step(Action("Turn Left")).observation
    grid = floor.grid()
    free = {grid.centre(r, c) for r, c in grid.free_cells()}
    reachable = [p for p in free if sim.grid.is_free(*sim.grid.cell_of(*p))]
    assert len(reachable) >= 0.9 * len(free) and len(reachable) >= 0.5 * len(sim.grid.free_cells())


def test_spots_seen_again_block_nothing_new() -> None:
    rng = np.random.default_rng(2)
    first, second = rng.uniform(0.0, 4.0, (300, 2)), rng.uniform(0.0, 4.0, (300, 2))
    again = FloorMap((0.0, 0.0), (16, 16), 0.25)
    again._block(*first.T)
    again._block(*np.vstack([second, first[:100]]).T)
    once = FloorMap((0.0, 0.0), (16, 16), 0.25)
    once._block(*np.vstack([first, second]).T)
    assert np.array_equal(again.blocked, once.blocked) and again.blocked.any()


def test_noisy_depth_readings_of_the_floor_do_not_raise_walls() -> None:
    sim = kitchen_sim(1.625, pitch=30, frame_size=(64, 64))
    exact, noisy = FloorMap((-1.0, -1.0), (24, 24), 0.25), FloorMap((-1.0, -1.0), (24, 24), 0.25)
    rng = np.random.default_rng(0)
    observation = sim.observation()
    for _ in range(4):
        labels = observation.segmentation >= 0
        camera = frame_camera(observation, observation.depth.shape)
        exact.update(point_cloud(camera, observation.depth), labels, observation.pose)
        depth = observation.depth * (1.0 + rng.normal(0.0, 0.02, observation.depth.shape))  # DANLI-like noise
        noisy.update(point_cloud(camera, np.where(observation.depth > 0, depth, 0.0)), labels, observation.pose)
        observation = sim.step(Action("Turn Left")).observation
    assert (noisy.walls & exact.walls).sum() == exact.walls.sum()  # every wall stays
    # a wall wherever one reading rose above FLOOR_Y made more than half the floor seen walls (114 of 203)
    assert (noisy.walls & exact.floor).sum() < 0.25 * exact.floor.sum()
