"""Generated kitchen scenes (danli_plan.sim.kitchen_floor_plans): TEACh sizes, compatible placements, every
instance on the floor plan, varied states, a free start, and split catalogues that never share a floor plan."""

from __future__ import annotations

import pytest

from danli_plan.domain import load_domain
from danli_plan.navigation import OccupancyGrid
from danli_plan.sim import Scene, generate_scene
from danli_plan.sim.kitchen_floor_plans import catalogue


@pytest.fixture(scope="module")
def scenes() -> list[Scene]:
    return [generate_scene(seed, split=split) for split in ("seen", "unseen") for seed in range(4)]


def test_generated_kitchens_have_teach_sizes_and_compatible_placements(scenes: list[Scene]) -> None:
    ontology = load_domain("teach").ontology
    for scene in scenes:
        assert 60 <= len(scene.world.instances) <= 130
        by_id = scene.world.by_id
        for instance in scene.world.instances:
            for parent in instance.parents:
                if ontology.affords(instance.class_name, "pickupable"):
                    assert by_id[parent].class_name in ontology.classes[instance.class_name].receptacles


def test_every_instance_lies_on_the_floor_plan(scenes: list[Scene]) -> None:
    for scene in scenes:
        for instance in scene.world.instances:
            (x, _, z), (sx, _, sz) = instance.centroid, instance.size
            for px in (x - sx / 2 + 1e-3, x + sx / 2 - 1e-3):
                for pz in (z - sz / 2 + 1e-3, z + sz / 2 - 1e-3):
                    assert scene.floor_plan.is_inside(px, pz), (scene.name, instance.id)


def test_scenes_have_closed_containers_with_contents_and_varied_states(scenes: list[Scene]) -> None:
    for scene in scenes:
        by_id = scene.world.by_id
        inside_closed = [i for i in scene.world.instances
                         if any(by_id[p].class_name in ("Cabinet", "Drawer", "Fridge") and not by_id[p].state("isOpen") for p in i.parents)]
        assert inside_closed
        assert all(not i.state("isToggled") for i in scene.world.instances if i.class_name == "StoveBurner")
    states = [i.states for s in scenes for i in s.world.instances]
    assert any(s.get("isDirty") for s in states) and any(s.get("simbotIsFilledWithWater") for s in states)


def test_the_agent_starts_on_a_free_cell(scenes: list[Scene]) -> None:
    for scene in scenes:
        grid = OccupancyGrid.from_scene(scene.floor_plan, scene.world)
        assert grid.pose_free(scene.start)


def test_unseen_floor_plans_are_never_used_by_seen_scenes() -> None:
    seen = {layout.name for layout in catalogue("seen")}
    unseen = {layout.name for layout in catalogue("unseen")}
    assert seen and unseen and not seen & unseen
    assert {generate_scene(s, split="unseen").floor_plan.name for s in range(12)} <= unseen
    assert {generate_scene(s).floor_plan.name for s in range(12)} <= seen
    assert len({generate_scene(s).floor_plan.rows for s in range(12)}) > 1
