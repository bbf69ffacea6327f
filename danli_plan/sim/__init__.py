"""The built-in household simulator: seeded scenes on a floor plan, TEACh's actions with AI2-THOR's rules,
egocentric segmentation and depth frames from a ray caster. See docs/simulator.md.

The names below are imported on first use, so that importing one part does not load the ray caster.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "Scene": "scene", "SceneSpecError": "scene", "generate_scene": "scene_generation",
    "load_scene": "scene_generation",
    "scene_from_world": "scene", "scene_to_dict": "scene",
    "Simulator": "simulator", "SimulatorError": "simulator",
    "write_map_png": "png",
}
__all__ = ["Scene", "SceneSpecError", "Simulator", "SimulatorError", "generate_scene", "load_scene", "scene_from_world",
           "scene_to_dict", "write_map_png"]


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'danli_plan.sim' has no attribute {name!r}")
    return getattr(importlib.import_module(f"danli_plan.sim.{_EXPORTS[name]}"), name)
