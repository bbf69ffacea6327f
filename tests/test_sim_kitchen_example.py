"""The example kitchen (danli_plan.sim.kitchen_example): the objects tasks need, where the example has them."""

from __future__ import annotations

from danli_plan.domain import DomainSpec
from danli_plan.sim.kitchen_example import (
    MAX_INSTANCES,
    MIN_INSTANCES,
    TOTAL_INSTANCES,
    build_example_scene,
)


def test_the_example_has_the_task_objects_where_it_says(teach: DomainSpec) -> None:
    scene = build_example_scene(0, "full", teach.ontology)
    assert MIN_INSTANCES <= len(scene.bodies) == TOTAL_INSTANCES <= MAX_INSTANCES
    assert scene.bodies["Pot_0"].parents == ["StoveBurner_0"] and scene.bodies["Kettle_0"].parents == ["StoveBurner_3"]
    assert scene.bodies["Pan_0"].parents == ["Cabinet_7"]
    basin = [scene.bodies[c] for c in scene.children("SinkBasin_0")]
    assert [(b.cls, b.states["isDirty"]) for b in basin] == [("Plate", True)]
    in_fridge = {scene.bodies[c].cls for c in scene.children("Fridge_0")}
    assert {"Lettuce", "Tomato", "Egg", "Potato", "Apple", "Bottle"} <= in_fridge


def test_unobserved_variant_is_smaller_and_hides_ten(teach: DomainSpec) -> None:
    scene = build_example_scene(0, "unobserved", teach.ontology)
    assert not scene.of_class("CoffeeMachine") and not scene.of_class("Mug")
    assert sum(not b.observed for b in scene.bodies.values()) == 10
