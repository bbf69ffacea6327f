"""The rules a built kitchen keeps (danli_plan.sim.scene_checks): each broken rule is a SceneError naming it."""

from __future__ import annotations

import random

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.sim.kitchen_example import build_example_scene
from danli_plan.sim.placement import SceneBuilder, SceneError
from danli_plan.sim.scene_checks import (
    check_geometry,
    check_ids,
    check_knobs,
    check_scene,
    check_sink,
    check_states,
)


@pytest.fixture()
def example(teach: DomainSpec) -> SceneBuilder:
    return build_example_scene(0, "full", teach.ontology)


def test_the_example_kitchen_keeps_every_rule(example: SceneBuilder) -> None:
    check_scene(example, (110, 130))
    with pytest.raises(SceneError, match="instances; expected 10 to 20"):
        check_scene(example, (10, 20))


def test_a_bad_id_is_an_error(example: SceneBuilder) -> None:
    example.bodies["Mug_0"].id = "Cup_9"
    with pytest.raises(SceneError, match="bad id `Mug_0` for class Mug"):
        check_ids(example)


def test_states_need_their_affordance_and_one_liquid(example: SceneBuilder) -> None:
    example.bodies["CounterTop_0"].states["isOpen"] = False
    with pytest.raises(SceneError, match="CounterTop_0: state isOpen needs affordance openable"):
        check_states(example)
    del example.bodies["CounterTop_0"].states["isOpen"]
    example.bodies["Cup_0"].states["isFilledWithLiquid"] = True
    with pytest.raises(SceneError, match="Cup_0: isFilledWithLiquid must go with exactly one"):
        check_states(example)


def test_stray_intersections_and_objects_off_their_parent_are_errors(teach: DomainSpec) -> None:
    scene = SceneBuilder(teach.ontology, random.Random(0))
    scene.add("CounterTop", (2.1, 0.9, 0.325), (2.4, 0.05, 0.65))
    scene.add("Sink", (2.1, 0.9, 0.33), (0.8, 0.45, 0.6))  # set into the countertop: allowed
    check_geometry(scene)
    scene.add("Fridge", (2.1, 0.9, 0.33), (0.5, 1.8, 0.5))
    with pytest.raises(SceneError, match="intersect"):
        check_geometry(scene)
    del scene.bodies["Fridge_0"]
    scene.add("Mug", (5.0, 0.95, 3.0), (0.1, 0.1, 0.1), parent="CounterTop_0")
    with pytest.raises(SceneError, match=r"Mug_0 at .* is not in/on CounterTop_0"):
        check_geometry(scene)
    del scene.bodies["Mug_0"]
    scene.add("Fridge", (7.0, 0.9, 0.4), (0.85, 1.8, 0.78))
    with pytest.raises(SceneError, match="Fridge_1 is outside the kitchen"):
        check_geometry(scene)


def test_knobs_pair_with_burners_and_the_basin_holds_one_dirty_plate(example: SceneBuilder) -> None:
    del example.bodies["StoveKnob_0"]
    with pytest.raises(SceneError, match="3 knobs for 4 burners"):
        check_knobs(example)
    plate = next(b for b in example.bodies.values() if b.parents == ["SinkBasin_0"])
    plate.states["isDirty"] = False
    with pytest.raises(SceneError, match="SinkBasin_0 must hold exactly one dirty Plate"):
        check_sink(example)
    with pytest.raises(SceneError, match="SinkBasin_0 must hold at most one dirty dish"):
        check_sink(example, example=False)
