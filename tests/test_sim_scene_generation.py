"""Where scenes come from (danli_plan.sim.scene_generation): the same seed gives the same scene in every
process, bad requests are clear errors, load_scene reads seeds, scene files and world states."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.errors import DanliError
from danli_plan.sim import generate_scene, load_scene, scene_to_dict

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def test_same_seed_same_scene_and_splits_differ() -> None:
    a, b = generate_scene(5), generate_scene(5)
    assert a == b and scene_to_dict(a) == scene_to_dict(b)
    assert generate_scene(5, split="unseen").floor_plan.name != a.floor_plan.name
    assert generate_scene(6) != a


def test_bad_requests_are_clear_errors() -> None:
    with pytest.raises(DanliError, match=r"split `unsen`.*did you mean `unseen`"):
        generate_scene(0, split="unsen")
    with pytest.raises(DanliError, match=r"room `bedrom`.*did you mean `bedroom`"):
        generate_scene(0, room="bedrom")
    with pytest.raises(DanliError, match="seed"):
        generate_scene(-1)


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
