"""The built-in household simulator: seeded scenes on a floor plan, TEACh's actions with AI2-THOR's rules,
egocentric segmentation and depth frames from a ray caster. See docs/simulator.md."""

from danli_plan.sim.floorplan import FloorPlan, FloorPlanError
from danli_plan.sim.png import write_map_png
from danli_plan.sim.scene import Scene, SceneSpecError, generate_scene, load_scene, scene_from_world, scene_to_dict
from danli_plan.sim.simulator import Simulator, SimulatorError
from danli_plan.sim.view import point_on

__all__ = ["FloorPlan", "FloorPlanError", "Scene", "SceneSpecError", "Simulator", "SimulatorError", "generate_scene",
           "load_scene", "point_on", "scene_from_world", "scene_to_dict", "write_map_png"]
