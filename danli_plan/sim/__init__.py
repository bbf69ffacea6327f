"""The built-in household simulator: seeded scenes on a floor plan, TEACh's actions with AI2-THOR's rules,
egocentric segmentation and depth frames from a ray caster. See docs/simulator.md."""

from danli_plan.sim.floorplan import FloorPlan, FloorPlanError
from danli_plan.sim.png import write_map_png
from danli_plan.sim.scene import Scene, SceneSpecError, generate_scene, scene_from_world
from danli_plan.sim.simulator import Simulator, SimulatorError

__all__ = ["FloorPlan", "FloorPlanError", "Scene", "SceneSpecError", "Simulator", "SimulatorError", "generate_scene",
           "scene_from_world", "write_map_png"]
