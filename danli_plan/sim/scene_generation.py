"""Where simulator scenes come from: a seed (a generated kitchen, living room, bedroom or bathroom of a split)
or a JSON file (a scene, an episode, or a bare world state laid out by `scene_from_world`)."""

from __future__ import annotations

from danli_plan.domain import load_domain
from danli_plan.errors import did_you_mean
from danli_plan.floor_plan import FloorPlan
from danli_plan.sim.kitchen_floor_plans import catalogue, generate_kitchen_scene
from danli_plan.sim.rooms import generate_room
from danli_plan.sim.scene import ROOMS, Scene, SceneSpecError, scene_from_world
from danli_plan.world_io import world_from_dict


def generate_scene(seed: int, room: str = "kitchen", split: str = "seen") -> Scene:
    """A seeded scene of the room on a floor plan of the split (`kitchen_floor_plans`, `rooms`), the agent on
    a seeded free cell of the largest open area. Same seed, same scene."""
    if room not in ROOMS:
        raise SceneSpecError(f"room `{room}`: expected one of {', '.join(ROOMS)}{did_you_mean(room, ROOMS)}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise SceneSpecError(f"seed: expected a non-negative integer, found {seed!r}")
    catalogue(split)  # an unknown split is an error for every room
    if room != "kitchen":
        return generate_room(seed, room, split)
    return generate_kitchen_scene(seed, split)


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
