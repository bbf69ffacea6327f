"""Importing the EDH fixture: ids, classes, states, parents, positions, sizes, the held object, the agent's
pose, and the notes on what the diff leaves out (expected values worked out from the fixture by hand)."""

from __future__ import annotations

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.teach.edh import edh_from_dict, load_edh
from danli_plan.teach.importer import agent_pose, import_edh
from danli_plan.world_io import world_from_dict, world_to_dict
from tests.helpers.teach_edh import KITCHEN, kitchen


@pytest.fixture(scope="module")
def scene(teach: DomainSpec):
    return import_edh(load_edh(KITCHEN, teach.ontology), teach)


def test_object_ids_become_class_numbers_in_object_id_order(scene) -> None:
    ids = scene.object_ids
    assert ids["Cabinet_0"] == "Cabinet|+01.50|+02.00|-01.00" and ids["Cabinet_1"] == "Cabinet|-01.50|+02.00|-01.00"
    assert ids["SinkBasin_0"] == "Sink|-01.00|+00.90|-01.00|SinkBasin"
    assert ids["BreadSliced_0"].endswith("|BreadSliced_0") and ids["BreadSliced_1"].endswith("|BreadSliced_1")
    assert scene.instance_of("Mug|+00.20|+01.00|+00.10") == "Mug_0"
    assert sorted(i.id for i in scene.world.instances) == sorted(ids)
    assert len(ids) == 13  # 12 objects of the diff and the plate that only state_changes names


def test_states_parents_and_geometry(scene) -> None:
    by_id = scene.world.by_id
    assert by_id["Cabinet_0"].states == {"isOpen": True} and by_id["Cabinet_1"].states == {}
    assert by_id["Bread_0"].states == {"isSliced": True} and by_id["Bread_0"].parents == ()
    assert by_id["Mug_0"].parents == ("CounterTop_0",) and by_id["BreadSliced_1"].parents == ("CounterTop_0",)
    assert by_id["Mug_0"].centroid == (0.2, 1.0, 0.1) and by_id["Mug_0"].size == (0.1, 0.12, 0.1)
    assert by_id["BreadSliced_1"].centroid == (-0.8, 0.95, 0.45) and by_id["BreadSliced_1"].size is None
    assert by_id["Tomato_0"].centroid == (0.5, 0.98, 0.2)  # from the objectId: it never moved


def test_a_changed_state_was_the_other_value_at_the_start(scene) -> None:
    by_id = scene.world.by_id
    assert by_id["Mug_0"].states == {"isDirty": True, "isFilledWithLiquid": False}
    assert by_id["Faucet_0"].states == {"isToggled": True}


def test_the_held_object_and_the_pose(scene) -> None:
    agent = scene.world.agent
    assert agent.holding == "Knife_0" and scene.world.by_id["Knife_0"].parents == ()
    assert agent.position == (0.5, 0.9, 1.0) and agent.heading == 90  # TEACh pose (z, -x, y, ., ., yaw -90)
    assert scene.picked_up == frozenset({"Knife_0"})


def test_notes_say_what_the_diff_leaves_out(scene) -> None:
    notes = "\n".join(scene.notes)
    assert "1 objects named by state_changes, parents or actions are missing from init_state_diff" in notes
    assert "Plate|+00.60|+00.96|+00.40" in notes
    assert "7 of 13 objects are listed without changed properties" in notes
    assert "3 states taken as the opposite" in notes


def test_the_world_is_a_valid_world_state(scene, teach: DomainSpec) -> None:
    again = world_from_dict(world_to_dict(scene.world), teach.ontology)
    assert again.by_id["Mug_0"] == scene.world.by_id["Mug_0"]


def test_without_a_pose_before_the_start_the_first_move_is_undone(teach: DomainSpec) -> None:
    data = kitchen()
    data["interactions"] = [{"agent_id": 1, "action_id": 2, "success": 1, "pose": [2.0, 0.0, 0.9, 0, 0, 0]}]
    data["pred_start_idx"] = 0
    position, heading = agent_pose(edh_from_dict(data, teach.ontology))
    assert position == (-0.0, 0.9, 1.75) and heading == 0  # Forward along +z (yaw 0) undone
    data["interactions"] = [{"agent_id": 1, "action_id": 4, "success": 1, "pose": [2.0, 1.0, 0.9, 0, 0, 90]}]
    assert agent_pose(edh_from_dict(data, teach.ontology)) == ((-1.0, 0.9, 2.0), 0)  # Turn Left undone
    data["interactions"] = []
    assert agent_pose(edh_from_dict(data, teach.ontology)) == (None, 0.0)


def test_parents_that_would_form_a_cycle_are_dropped(teach: DomainSpec) -> None:
    data = kitchen()
    objects = data["init_state_diff"]["objects"]
    objects["Cabinet|+01.50|+02.00|-01.00"]["parentReceptacles"] = ["Cabinet|-01.50|+02.00|-01.00"]
    objects["Cabinet|-01.50|+02.00|-01.00"]["parentReceptacles"] = ["Cabinet|+01.50|+02.00|-01.00"]
    scene = import_edh(edh_from_dict(data, teach.ontology), teach)
    assert scene.world.by_id["Cabinet_0"].parents == () and scene.world.by_id["Cabinet_1"].parents == ("Cabinet_0",)
    assert any("would put it inside itself" in n for n in scene.notes)
