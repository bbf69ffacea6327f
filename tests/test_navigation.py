"""Navigation: occupancy from furniture, shortest paths as primitive actions that the simulator executes
without collision, and viewpoints from which the instance is visible and within reach."""

from __future__ import annotations

import numpy as np
import pytest

from danli_plan.environment import Action, Pose
from danli_plan.navigation import (
    EDGE_M,
    OccupancyGrid,
    cells_within,
    facing_actions,
    floor_distance,
    plan_to_instance,
    viewpoints,
)
from danli_plan.sim import Simulator, generate_scene

TARGETS = ("Mug", "Faucet", "Fridge", "StoveKnob", "Bread", "CoffeeMachine", "Drawer")


@pytest.fixture(scope="module", params=[("seen", 0), ("seen", 1), ("unseen", 2)])
def sim(request: pytest.FixtureRequest) -> Simulator:
    split, seed = request.param
    return Simulator(generate_scene(seed, split=split), frame_size=None)


def test_furniture_blocks_its_cells(sim: Simulator) -> None:
    grid = sim.grid
    for instance in sim.scene.world.instances:
        if instance.class_name in ("Fridge", "DiningTable") and not instance.parents:
            assert not grid.pose_free(Pose(instance.centroid[0], instance.centroid[2]))
    assert grid.free.sum() > 50


@pytest.mark.parametrize("cls", TARGETS)
def test_paths_are_collision_free_and_end_where_the_instance_can_be_handled(sim: Simulator, cls: str) -> None:
    sim.reset()
    world = sim.world()
    first = next(i for i in world.instances if i.class_name == cls)
    while sim.house.enclosed(first.id):  # go to the closed container that holds it instead
        first = world.by_id[first.parents[0]]
    target = first
    found = plan_to_instance(sim.grid, sim.pose, target, accept=lambda pose: sim.can_interact(target.id, pose),
                             camera=sim.camera)
    assert found is not None, f"no way to {target.id}"
    actions, goal = found
    for name in actions:
        result = sim.step(Action(name))
        assert result.success, (name, result.reason)
        assert sim.grid.pose_free(sim.pose)
    assert sim.pose == goal
    assert sim.can_interact(target.id)
    assert target.id in [i.id for i in sim.observation().visible]


def test_viewpoints_are_free_within_reach_and_nearest_first(sim: Simulator) -> None:
    world = sim.world()
    knob = next(i for i in world.instances if i.class_name == "StoveKnob")
    poses = viewpoints(sim.grid, knob, camera=sim.camera)
    assert poses
    distances = [sim.distance(knob.id, p) for p in poses]
    assert all(sim.grid.pose_free(p) for p in poses) and max(distances) <= 1.5 + 1e-6
    assert all(floor_distance(p.x, p.z, knob) <= 1.35 + 1e-6 for p in poses)
    assert distances[0] <= distances[-1]


def test_unreachable_goals_have_no_path(sim: Simulator) -> None:
    grid = sim.grid
    blocked = next((r, c) for r in range(grid.free.shape[0]) for c in range(grid.free.shape[1]) if not grid.free[r, c])
    x, z = grid.centre(*blocked)
    assert grid.path(sim.scene.start, Pose(x, z)) is None
    assert grid.path(sim.scene.start, sim.scene.start) == []


def test_facing_actions_bring_the_instance_into_view() -> None:
    sim = Simulator(generate_scene(0), frame_size=None)
    world = sim.world()
    target = next(i for i in world.instances if i.class_name == "Fridge")
    found = plan_to_instance(sim.grid, sim.pose, target, accept=lambda p: sim.can_interact(target.id, p),
                             camera=sim.camera)
    assert found is not None
    for name in found[0]:
        sim.step(Action(name))
    for name in ("Turn Left", "Turn Left", "Look Up"):
        sim.step(Action(name))
    turns = facing_actions(sim.pose, target, sim.camera)
    assert turns is not None and any(t.startswith("Turn") for t in turns)
    for name in turns:
        assert sim.step(Action(name)).success
    assert sim.can_interact(target.id)


def test_an_agent_can_map_free_floor_from_depth() -> None:
    sim = Simulator(generate_scene(1), frame_size=(60, 60))
    grid = OccupancyGrid(sim.grid.free & False, sim.grid.origin, sim.grid.cell)
    for _ in range(4):
        obs = sim.step(Action("Turn Left")).observation
        grid.mark_depth(obs.pose, obs.depth, obs.camera)
    inside = sim.scene.floor_plan.inside
    assert grid.free.sum() > 10 and not (grid.free & ~inside).any()


def test_route_to_is_none_for_what_cannot_be_reached() -> None:
    sim = Simulator(generate_scene(0), frame_size=None)
    world = sim.world()
    hidden = next(i for i in world.instances if sim.house.enclosed(i.id))
    assert sim.route_to(hidden.id) is None
    assert sim.route_to("Nothing_0") is None
    fridge = next(i for i in world.instances if i.class_name == "Fridge")
    for name in sim.route_to(fridge.id) or []:
        assert sim.step(Action(name)).success
    assert sim.can_interact(fridge.id)


def test_a_path_follows_the_grid_as_it_is_now() -> None:
    grid = OccupancyGrid(np.ones((3, 5), dtype=bool), (0.0, 0.0), 0.25)
    start, goal = Pose(0.125, 0.375, 90, 0), Pose(1.125, 0.375, 90, 0)  # the middle row, facing +x
    assert grid.path(start, goal) == ["Forward"] * 4
    grid.free[1, 2] = False  # a frame shows a chair in the way: no graph to rebuild, the next search goes round it
    around = grid.path(start, goal)
    assert around is not None and len(around) == 6 and around.count("Forward") == 4
    grid.free[:, 2] = False
    assert grid.path(start, goal) is None


def test_the_cells_within_a_distance_of_a_box_hold_every_cell_floor_distance_finds_there(sim: Simulator) -> None:
    grid = sim.grid
    centres = {(r, c): grid.centre(r, c) for r, c in grid.free_cells()}
    for instance in sim.world().instances[:40]:
        for reach in (0.5, 1.35, 1.5):
            nearby = [cell for cell, (x, z) in centres.items() if floor_distance(x, z, instance) <= reach]
            kept = cells_within(grid, instance, reach + EDGE_M)
            assert set(nearby) <= set(kept) and kept == sorted(kept), instance.id
