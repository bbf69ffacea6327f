"""What an instance's recorded state (`init_state_diff`) says about its objects: classes, receptacles, dirt, water."""

from __future__ import annotations

from dataclasses import replace

from danli_plan.domain import DomainSpec
from danli_plan.teach.scene_objects import SceneObject, in_closed, scene_objects, standing_on

SINK_BASIN, SINK = "Sink|-01.00|+00.90|-01.00|SinkBasin", "Sink|-01.00|+00.90|-01.00"
COUNTER, CABINET = "CounterTop|+00.00|+00.95|+00.00", "Cabinet|+01.80|+00.40|-01.00"


def test_the_record_s_objects_give_their_receptacles_dirt_and_water_and_only_what_it_records(teach: DomainSpec) -> None:
    state = {"objects": {
        "Mug|-01.00|+00.95|-01.00": {"parentReceptacles": [SINK_BASIN, SINK], "isDirty": True},
        "Cup|+00.10|+00.95|+00.00": {"parentReceptacles": [COUNTER], "isFilledWithLiquid": True, "simbotIsFilledWithCoffee": False},
        "Mug|+00.20|+00.95|+00.00": {"isFilledWithLiquid": 1, "simbotIsFilledWithCoffee": 1},
        "Plate|+01.80|+00.40|-01.00": {"parentReceptacles": [CABINET], "distance": 2.0},
        "Bowl|+00.30|+00.95|+00.00": {"visible": True},
        "Gizmo|+00.00|+00.00|+00.00": {"isDirty": True},
    }}
    scene = scene_objects({"init_state_diff": state}, teach.ontology)
    assert [t.oid for t in scene] == list(state["objects"])[:5]
    assert tuple(replace(t, oid="") for t in scene) == (
        SceneObject("Mug", ("SinkBasin", "SinkBasin"), dirty=True), SceneObject("Cup", ("CounterTop",), water=True),
        SceneObject("Mug", water=False), SceneObject("Plate", ("Cabinet",)), SceneObject("Bowl"))
    assert in_closed(scene[3], teach.ontology) and not in_closed(scene[1], teach.ontology)
    assert standing_on(scene, "Cup", teach.free_surfaces, teach.ontology)
    assert not standing_on(scene, "Plate", teach.free_surfaces, teach.ontology)


def test_an_instance_without_a_recorded_state_has_no_scene_objects(teach: DomainSpec) -> None:
    assert scene_objects({}, teach.ontology) == ()
    assert scene_objects({"init_state_diff": {"objects": []}}, teach.ontology) == ()
