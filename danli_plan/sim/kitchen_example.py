"""The example kitchen of ``examples/kitchen.json``: the fixtures of the full layout, the objects TEACh tasks
need where the example has them, and seeded clutter up to 120 instances."""

from __future__ import annotations

import random

from danli_plan.ontology import Ontology
from danli_plan.sim.kitchen_clutter import add_clutter
from danli_plan.sim.kitchen_layout import add_paper_towel_roll, build_fixtures
from danli_plan.sim.kitchen_unobserved import make_unobserved
from danli_plan.sim.placement import SceneBuilder, first_with_room
from danli_plan.sim.scene_checks import check_scene

TOTAL_INSTANCES = 120  # fixtures + required objects + clutter
MIN_INSTANCES, MAX_INSTANCES = 110, 130


def build_objects(scene: SceneBuilder) -> None:
    """The objects TEACh tasks need, where the example kitchen has them."""
    place = scene.place
    lower = [f"Cabinet_{n}" for n in range(7)]
    upper = [f"Cabinet_{n}" for n in range(8, 12)]
    drawers = [f"Drawer_{n}" for n in range(7)]
    counters = ["CounterTop_0", "CounterTop_1", "CounterTop_2"]
    water = {"isFilledWithLiquid": True, "simbotIsFilledWithWater": True}
    add_paper_towel_roll(scene)  # first: it has a fixed spot that later placements must avoid
    # Cookware.
    place("Pot", "StoveBurner_0", center=True)
    place("Kettle", "StoveBurner_3", center=True)
    place("Pan", "Cabinet_7")  # under the sink, the widest cabinet
    first_with_room(scene, "Pot", lower)
    # Dishes.
    place("Plate", "SinkBasin_0", {"isDirty": True}, center=True)
    first_with_room(scene, "Plate", upper)
    place("Plate", "DiningTable_0")
    first_with_room(scene, "Bowl", upper)
    first_with_room(scene, "Bowl", upper)
    first_with_room(scene, "Mug", upper, states={"isDirty": True})
    place("Mug", "CounterTop_0")
    place("Cup", "CounterTop_2")
    # Utensils: knives, cutlery and the sponge in drawers.
    place("Knife", "CounterTop_1")
    for cls in ("Knife", "ButterKnife", "Fork", "Fork", "Spoon", "Spoon", "DishSponge", "Ladle"):
        first_with_room(scene, cls, drawers)
    place("Spatula", "CounterTop_1")
    # Food: one of each in the fridge, the others on countertops.
    place("Bread", "CounterTop_0")
    for cls in ("Lettuce", "Tomato", "Egg", "Egg", "Potato", "Apple"):
        place(cls, "Fridge_0")
    place("Bottle", "Fridge_0", water)
    for cls in ("Apple", "Tomato", "Potato", "Lettuce", "Egg"):
        first_with_room(scene, cls, counters)
    # Condiments, cleaning things and decoration.
    place("SaltShaker", "CounterTop_2")
    place("PepperShaker", "CounterTop_2")
    place("SoapBottle", "CounterTop_0")
    place("WineBottle", "CounterTop_2")
    place("Statue", "Shelf_1")
    place("Vase", "Shelf_0")


def build_example_scene(seed: int, variant: str, ontology: Ontology) -> SceneBuilder:
    """The scene of examples/kitchen.json (seed 0) and its unobserved variant."""
    rng = random.Random(seed)
    scene = SceneBuilder(ontology, rng)
    build_fixtures(scene)
    build_objects(scene)
    add_clutter(scene, TOTAL_INSTANCES)
    check_scene(scene, (MIN_INSTANCES, MAX_INSTANCES))
    if variant == "unobserved":
        make_unobserved(scene, random.Random(f"{seed}-unobserved"))
        check_scene(scene, None)
    return scene
