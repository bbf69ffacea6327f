"""Generated scenes: sizes, compatibility, floor plans per split, determinism; scenes from world states."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.domain import load_domain
from danli_plan.errors import DanliError
from danli_plan.navigation import OccupancyGrid
from danli_plan.sim import (
    Scene,
    generate_scene,
    load_scene,
    scene_from_world,
    scene_to_dict,
)
from danli_plan.sim.scene import catalogue
from danli_plan.world_io import load_world

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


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


def test_same_seed_same_scene_and_splits_differ() -> None:
    a, b = generate_scene(5), generate_scene(5)
    assert a == b and scene_to_dict(a) == scene_to_dict(b)
    assert generate_scene(5, split="unseen").floor_plan.name != a.floor_plan.name
    assert generate_scene(6) != a


def test_unseen_floor_plans_are_never_used_by_seen_scenes() -> None:
    seen = {layout.name for layout in catalogue("seen")}
    unseen = {layout.name for layout in catalogue("unseen")}
    assert seen and unseen and not seen & unseen
    assert {generate_scene(s, split="unseen").floor_plan.name for s in range(12)} <= unseen
    assert {generate_scene(s).floor_plan.name for s in range(12)} <= seen
    assert len({generate_scene(s).floor_plan.rows for s in range(12)}) > 1


def test_bad_requests_are_clear_errors() -> None:
    with pytest.raises(DanliError, match=r"split `unsen`.*did you mean `unseen`"):
        generate_scene(0, split="unsen")
    with pytest.raises(DanliError, match=r"room `bedrom`.*did you mean `bedroom`"):
        generate_scene(0, room="bedrom")
    with pytest.raises(DanliError, match="seed"):
        generate_scene(-1)


def test_a_saved_world_state_becomes_a_scene() -> None:
    world = load_world(EXAMPLES / "kitchen.json", load_domain("teach").ontology)
    scene = scene_from_world(world, "kitchen")
    grid = OccupancyGrid.from_scene(scene.floor_plan, scene.world)
    assert grid.pose_free(scene.start)
    x0, z0, x1, z1 = scene.floor_plan.extent
    for instance in world.instances:
        assert x0 <= instance.centroid[0] <= x1 and z0 <= instance.centroid[2] <= z1


def test_load_scene_reads_seeds_scene_files_and_world_states(tmp_path: Path) -> None:
    scene = generate_scene(3)
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene_to_dict(scene)))
    again = load_scene(str(path))
    assert again.floor_plan == scene.floor_plan and again.world == scene.world and again.start == scene.start
    assert load_scene("3") == scene
    assert load_scene(str(EXAMPLES / "kitchen.json")).name == "kitchen"
    with pytest.raises(DanliError, match="no such file, and not a seed"):
        load_scene(str(tmp_path / "missing.json"))
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps({"floor_plan": scene.floor_plan.to_dict()}))
    with pytest.raises(DanliError, match=r"broken.json: world: missing"):
        load_scene(str(broken))


DIGEST = """
import hashlib, json
from danli_plan.environment import Action
from danli_plan.sim import Simulator, generate_scene, scene_to_dict
from danli_plan.world_io import world_to_dict
scene = generate_scene(9, split="unseen")
sim = Simulator(scene, frame_size=(20, 20))
for name in ("Turn Left", "Forward", "Look Down", "Pan Right", "Turn Right", "Forward"):
    obs = sim.step(Action(name)).observation
data = json.dumps([scene_to_dict(scene), world_to_dict(sim.world()), obs.segmentation.tolist(), obs.depth.round(5).tolist()],
                  sort_keys=True)
print(hashlib.sha256(data.encode()).hexdigest())
"""


def test_same_seed_same_scene_in_every_process() -> None:
    import os
    import subprocess
    import sys

    root = Path(__file__).resolve().parent.parent
    digests = set()
    for hash_seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": hash_seed, "PYTHONPATH": str(root)}
        out = subprocess.run([sys.executable, "-c", DIGEST], capture_output=True, text=True, env=env, check=True)
        digests.add(out.stdout.strip())
    assert len(digests) == 1


@pytest.mark.parametrize("room", ["living_room", "bedroom", "bathroom"])
def test_other_rooms_are_furnished_reachable_and_split(room: str) -> None:
    from danli_plan.sim import Simulator
    from danli_plan.sim.rooms import ROOMS, sizes_for

    ontology = load_domain("teach").ontology
    assert not set(sizes_for("seen", ROOMS[room])) & set(sizes_for("unseen", ROOMS[room]))
    for split in ("seen", "unseen"):
        scene = generate_scene(1, room=room, split=split)
        assert scene == generate_scene(1, room=room, split=split)
        assert scene.floor_plan.room == room and len(scene.world.instances) >= 15
        by_id = scene.world.by_id
        for instance in scene.world.instances:
            if instance.parents and ontology.affords(instance.class_name, "pickupable"):
                assert by_id[instance.parents[0]].class_name in ontology.classes[instance.class_name].receptacles
        sim = Simulator(scene, frame_size=None)
        assert sim.grid.pose_free(scene.start)
        furniture = [i for i in scene.world.instances if not i.parents and ontology.affords(i.class_name, "receptacle")]
        reached = [i for i in furniture if sim.route_to(i.id) is not None]
        assert len(reached) >= 0.8 * len(furniture)
