"""A small hand-laid kitchen for the simulator tests: a 4 m counter along the north wall (z = 0) with the
appliances on it, a drawer and a cabinet under it, a table far away. The agent stands at z = 0.875 facing
north (heading 180), looking down 30 degrees, so the counter is in front of it."""

from __future__ import annotations

from typing import Any

from danli_plan.domain import load_domain
from danli_plan.environment import Pose
from danli_plan.floor_plan import rectangle
from danli_plan.sim.scene import Scene
from danli_plan.sim.simulator import Simulator
from danli_plan.world_io import world_from_dict

COUNTER_Z = 0.3
STAND_Z = 0.875


def item(ident: str, centroid: tuple[float, float, float], size: tuple[float, float, float], parent: str | None = None,
         **states: bool) -> dict[str, Any]:
    return {"id": ident, "class": ident.rsplit("_", 1)[0], "centroid": list(centroid), "size": list(size),
            "parents": [parent] if parent else [], "states": states}


def kitchen_items() -> list[dict[str, Any]]:
    c = "CounterTop_0"
    return [
        item(c, (2.0, 0.875, COUNTER_Z), (4.0, 0.05, 0.6)),
        item("Microwave_0", (0.4, 1.05, COUNTER_Z), (0.5, 0.3, 0.4), c, isOpen=False, isToggled=False),
        item("CoffeeMachine_0", (1.0, 1.075, 0.25), (0.25, 0.35, 0.3), c, isToggled=False),
        item("Mug_0", (1.5, 0.95, COUNTER_Z), (0.1, 0.1, 0.1), c, isDirty=True, isFilledWithLiquid=False),
        item("Cup_0", (1.25, 0.955, 0.45), (0.08, 0.11, 0.08), c, isDirty=False, isFilledWithLiquid=True,
             simbotIsFilledWithWater=True),
        item("SinkBasin_0", (2.0, 0.95, COUNTER_Z), (0.5, 0.1, 0.4)),
        item("Faucet_0", (2.0, 1.1, 0.05), (0.05, 0.2, 0.05), isToggled=False),
        item("StoveBurner_0", (2.6, 0.91, COUNTER_Z), (0.25, 0.02, 0.25), isToggled=False),
        item("StoveKnob_0", (2.6, 0.85, 0.62), (0.05, 0.05, 0.03), isToggled=False),
        item("Pot_0", (2.6, 1.01, COUNTER_Z), (0.3, 0.18, 0.3), "StoveBurner_0", isDirty=False, isFilledWithLiquid=False),
        item("Egg_0", (1.7, 0.955, COUNTER_Z), (0.045, 0.06, 0.045), c, isSliced=False),
        item("Potato_0", (1.8, 0.96, 0.45), (0.1, 0.07, 0.07), c, isCooked=False, isSliced=False),
        item("Bread_0", (3.2, 0.96, COUNTER_Z), (0.28, 0.12, 0.14), c, isSliced=False),
        item("Knife_0", (3.5, 0.91, COUNTER_Z), (0.03, 0.02, 0.3), c),
        item("Toaster_0", (3.75, 1.0, COUNTER_Z), (0.2, 0.2, 0.18), c, isToggled=False),
        item("Drawer_0", (1.5, 0.7, 0.3), (0.4, 0.15, 0.58), isOpen=False),
        item("Spoon_0", (1.5, 0.66, 0.3), (0.04, 0.02, 0.18), "Drawer_0"),
        item("Cabinet_0", (3.2, 0.35, 0.3), (0.5, 0.6, 0.58), isOpen=False),
        item("Plate_0", (3.2, 0.07, 0.3), (0.25, 0.03, 0.25), "Cabinet_0", isDirty=False),
        item("DiningTable_0", (3.4, 0.375, 2.6), (0.8, 0.75, 0.6)),
        item("Apple_0", (3.4, 0.8, 2.6), (0.09, 0.09, 0.09), "DiningTable_0", isSliced=False),
        item("HousePlant_0", (0.4, 0.2, 2.9), (0.3, 0.4, 0.3), isFilledWithLiquid=False),
    ]


def kitchen_scene(items: list[dict[str, Any]] | None = None) -> Scene:
    data = {"schema_version": 1, "domain": "teach", "agent": {"position": [1.625, 0.9, STAND_Z], "heading": 180, "holding": None},
            "instances": kitchen_items() if items is None else items}
    world = world_from_dict(data, load_domain("teach").ontology, "<tiny kitchen>")
    return Scene(rectangle(0.0, 0.0, 4.0, 3.5, "tiny-kitchen"), world, "tiny")


def kitchen_sim(x: float = 1.625, heading: int = 180, pitch: int = 30, frame_size: tuple[int, int] | None = None,
                items: list[dict[str, Any]] | None = None) -> Simulator:
    sim = Simulator(kitchen_scene(items), frame_size=frame_size)
    assert sim.teleport(Pose(x, STAND_Z, heading, pitch))
    return sim
