"""The built-in household simulator: seeded scenes on a floor plan, TEACh's actions with AI2-THOR's rules,
egocentric segmentation and depth frames from a ray caster. See docs/simulator.md.

The names below are imported on first use, so that `danli_plan.navigation` can use the camera model of
`danli_plan.sim.camera` while the simulator uses navigation.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "FloorPlan": "floorplan", "FloorPlanError": "floorplan",
    "Scene": "scene", "SceneSpecError": "scene", "generate_scene": "scene", "load_scene": "scene",
    "scene_from_world": "scene", "scene_to_dict": "scene",
    "Simulator": "simulator", "SimulatorError": "simulator",
    "point_on": "view", "write_map_png": "png",
}
__all__ = ["FloorPlan", "FloorPlanError", "Scene", "SceneSpecError", "Simulator", "SimulatorError", "generate_scene",
           "load_scene", "point_on", "scene_from_world", "scene_to_dict", "write_map_png"]


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'danli_plan.sim' has no attribute {name!r}")
    return getattr(importlib.import_module(f"danli_plan.sim.{_EXPORTS[name]}"), name)
