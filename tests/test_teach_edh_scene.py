"""EDH instances as simulator scenes: positions from objectIds, parents inferred, the agent's pose, the
history applied, the goal conditions, bad input."""

from __future__ import annotations

from typing import Any

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.errors import TeachError
from danli_plan.teach.edh import edh_from_dict
from danli_plan.teach.edh_scene import EdhScene, build_scene
from danli_plan.teach.geometry import Anchor, ClassBox, placed
from danli_plan.teach.pipeline import read_edh
from danli_plan.teach.placement import ParentSource, Placed, infer_parent
from tests.helpers.teach_edh import room_edh

CUP = "Cup|+01.80|+00.30|-01.00"
KNIFE = "Knife|-00.50|+01.10|+01.20"
CABINET = "Cabinet|+01.80|+00.40|-01.00"


def build(teach: DomainSpec, data: dict[str, Any]) -> EdhScene:
    return build_scene(read_edh(edh_from_dict(data, teach.ontology, "room.json"), teach), teach)


def instance(scene: EdhScene, oid: str) -> Any:
    ident = {o: i for i, o in scene.object_ids.items()}[oid]
    return scene.scene.world.by_id[ident]


def parent_oid(scene: EdhScene, oid: str) -> str | None:
    parents = instance(scene, oid).parents
    return scene.object_ids[parents[0]] if parents else None


def test_positions_come_from_the_object_ids_with_the_class_default_box(teach: DomainSpec) -> None:
    scene = build(teach, room_edh())
    mug = instance(scene, "Mug|-00.20|+00.90|-01.00")
    assert mug.centroid[0] == pytest.approx(-0.20) and mug.centroid[2] == pytest.approx(-1.00)
    assert mug.centroid[1] - mug.size[1] / 2 == pytest.approx(0.90)  # a mug's position is the bottom of its box
    apple = instance(scene, "Apple|+00.20|+00.97|-01.00")
    assert apple.centroid[1] == pytest.approx(0.97)  # a fruit's is its centre
    assert instance(scene, KNIFE).centroid[0] == pytest.approx(0.40)  # the record's position wins over the id
    assert scene.summary.positions == {"object id": 10, "position": 1}


def test_parents_are_the_nearest_compatible_receptacle_below(teach: DomainSpec) -> None:
    scene = build(teach, room_edh())
    assert parent_oid(scene, "Plate|+00.20|+00.90|-01.00") == "CounterTop|+00.00|+00.90|-01.00"
    assert parent_oid(scene, "Apple|+00.20|+00.97|-01.00") == "Plate|+00.20|+00.90|-01.00"  # on the plate, not the counter
    assert parent_oid(scene, CUP) == CABINET
    assert parent_oid(scene, "Sink|-01.50|+00.90|-01.00|SinkBasin") == "Sink|-01.50|+00.90|-01.00"
    assert scene.summary.parents[ParentSource.FOOTPRINT.value] == 4


def test_an_object_that_fits_nothing_is_reported_and_keeps_no_parent(teach: DomainSpec) -> None:
    scene = build(teach, room_edh())
    assert parent_oid(scene, "Fork|+01.00|+01.50|+01.00") is None
    assert scene.summary.unplaced == ("Fork|+01.00|+01.50|+01.00",)
    assert any("fit no receptacle" in w and "Fork|+01.00|+01.50|+01.00" in w for w in scene.summary.warnings)


def test_what_is_inside_a_container_is_moved_into_its_box(teach: DomainSpec) -> None:
    data = room_edh()
    data["init_state_diff"]["objects"]["Cup|+01.95|+00.30|-01.00"] = data["init_state_diff"]["objects"].pop(CUP)
    scene = build(teach, data)
    cup, cabinet = instance(scene, "Cup|+01.95|+00.30|-01.00"), instance(scene, CABINET)
    assert cup.parents == (cabinet.id,)
    assert cup.centroid[0] + cup.size[0] / 2 <= cabinet.centroid[0] + cabinet.size[0] / 2 + 1e-9


def test_infer_parent_prefers_the_highest_support_and_knows_the_floor(teach: DomainSpec) -> None:
    counter = Placed("CounterTop_0", "CounterTop", placed((0.0, 0.9, 0.0), ClassBox((1.0, 0.1, 1.0), Anchor.TOP)))
    plate = Placed("Plate_0", "Plate", placed((0.0, 0.9, 0.0), ClassBox((0.2, 0.02, 0.2), Anchor.BOTTOM)))
    apple = Placed("Apple_0", "Apple", placed((0.0, 0.92, 0.0), ClassBox((0.1, 0.1, 0.1), Anchor.BOTTOM)))
    ball = Placed("BasketBall_0", "BasketBall", placed((3.0, 0.0, 3.0), ClassBox((0.2, 0.2, 0.2), Anchor.BOTTOM)))
    inside = frozenset({"Cabinet"})
    assert infer_parent(apple, [counter, plate], teach.ontology, inside).parent == "Plate_0"
    assert infer_parent(apple, [counter, plate], teach.ontology, inside, excluded={"Plate_0"}).parent == "CounterTop_0"
    assert infer_parent(ball, [counter], teach.ontology, inside).source is ParentSource.FLOOR


def test_the_agent_starts_at_its_logged_pose(teach: DomainSpec) -> None:
    scene = build(teach, room_edh())
    agent = scene.scene.world.agent
    assert (agent.position[0], agent.position[2], agent.heading) == (pytest.approx(1.0), pytest.approx(1.0), 180)
    assert scene.summary.agent == "logged pose"


def test_a_pose_outside_the_room_is_a_warning_and_the_agent_starts_inside(teach: DomainSpec) -> None:
    data = room_edh()
    data["interactions"][2]["pose"] = [30.0, -40.0, 0.9, 0, 0, 180]
    scene = build(teach, data)
    x0, z0, x1, z1 = scene.scene.floor_plan.extent
    agent = scene.scene.world.agent
    assert x0 <= agent.position[0] <= x1 and z0 <= agent.position[2] <= z1
    assert any(w.startswith("interactions: the driver's logged pose") for w in scene.summary.warnings)


def test_the_history_is_applied_where_the_diff_is_silent(teach: DomainSpec) -> None:
    scene = build(teach, room_edh())
    assert instance(scene, CABINET).state("isOpen")  # opened in the history; the diff does not say
    assert parent_oid(scene, KNIFE) == "CounterTop|+00.00|+00.90|-01.00"  # placed there in the history
    assert scene.summary.states_from_history == 1 and scene.summary.parents[ParentSource.HISTORY.value] == 1


def test_a_failed_history_action_does_nothing(teach: DomainSpec) -> None:
    data = room_edh()
    data["interactions"].append({"agent_id": 1, "action_id": 202, "time_start": 1.0, "success": 0})
    assert not instance(build(teach, data), CABINET).state("isOpen")


def test_a_history_action_on_a_missing_object_is_a_warning(teach: DomainSpec) -> None:
    data = room_edh()
    data["driver_action_history"].append({"action_name": "Pickup", "oid": "Apple|+00.20|+00.97|-01.00|AppleSliced_1",
                                          "x": 0.5, "y": 0.5, "time_start": 4.0})
    warnings = build(teach, data).summary.warnings
    assert any(w.startswith("driver_action_history[3]: Pickup on Apple|+00.20|+00.97|-01.00|AppleSliced_1") for w in warnings)


def test_the_goal_conditions_at_the_start_match_the_file(teach: DomainSpec) -> None:
    summary = build(teach, room_edh()).summary
    assert (summary.init.total, summary.init.satisfied) == (4, 2)
    assert summary.matches_expected is True


def test_an_instance_without_objects_is_an_error_naming_the_field(teach: DomainSpec) -> None:
    data = room_edh()
    data["init_state_diff"]["objects"] = {}
    data["state_changes"]["objects"] = {}
    data["driver_action_history"] = data["driver_actions_future"] = []
    with pytest.raises(TeachError, match=r"room.json: init_state_diff.objects: no objects"):
        build(teach, data)
