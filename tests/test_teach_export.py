"""Export of episodes in the EDH layout, and the round trip: importing the export gives the episode's world."""

from __future__ import annotations

import json

from danli_plan.domain import DomainSpec
from danli_plan.teach.annotate import annotate_edh
from danli_plan.teach.edh import edh_from_dict
from danli_plan.teach.export import episode_to_edh, state_changes
from danli_plan.teach.importer import import_edh
from danli_plan.teach.scene_objects import scene_objects
from danli_plan.world import WorldState
from tests.helpers.teach_export import assert_same_world, export_kitchen, plate_of_toast_episode


def test_round_trip_gives_the_same_world(teach: DomainSpec) -> None:
    start = export_kitchen(teach)
    edh = json.loads(json.dumps(episode_to_edh(plate_of_toast_episode(teach, start), teach)))
    instance = edh_from_dict(edh, teach.ontology, "exported")
    assert_same_world(import_edh(instance, teach).world, start)
    assert instance.danli_subgoals == {"completed": [["Bread", "isSliced", None]], "future": [["Plate", "isClean", None]]}


def test_the_layout_is_teach_s(teach: DomainSpec) -> None:
    edh = episode_to_edh(plate_of_toast_episode(teach, export_kitchen(teach)), teach)
    objects = edh["init_state_diff"]["objects"]
    mug = objects["Mug|+02.00|+00.90|+01.00"]
    assert mug["parentReceptacles"] == ["Cabinet|+02.00|+00.90|+01.00"] and mug["isDirty"] is True
    slice_id = "Bread|+01.40|+00.90|+01.00|BreadSliced_0"
    assert objects[slice_id]["parentReceptacles"] == ["Plate|+01.20|+00.90|+01.00", "CounterTop|+01.00|+00.90|+01.00"]
    assert objects["Knife|+01.50|+00.90|+01.00"]["isPickedUp"] is True
    assert edh["danli_instance_ids"][slice_id] == "BreadSliced_from_Bread_0_1"
    assert edh["driver_action_history"][1] == {"action_id": 206, "action_idx": 21, "obj_interaction_action": 1, "action_name": "Slice",
                                               "time_start": 1.0, "oid": "Bread|+01.40|+00.90|+01.00", "x": 0.5, "y": 0.6}
    assert edh["init_state_diff"]["agents"]["1"]["position"] == {"x": 1.0, "y": 0.9, "z": 2.0}


def test_states_the_history_changed_are_written_even_when_false(teach: DomainSpec) -> None:
    start = export_kitchen(teach)
    initial = WorldState(tuple(i if i.id != "Plate_0" else type(i)(i.id, i.class_name, states={"isDirty": True}, parents=i.parents,
                                                                    centroid=i.centroid, size=i.size) for i in start.instances), start.agent)
    edh = episode_to_edh(plate_of_toast_episode(teach, start, initial), teach)
    assert edh["init_state_diff"]["objects"]["Plate|+01.20|+00.90|+01.00"]["isDirty"] is False
    annotation = annotate_edh(edh_from_dict(edh, teach.ontology), teach)
    assert ("Bread", "isSliced", None) in [(s.patient, s.predicate, s.destination) for s in annotation.completed]


def test_state_changes_compare_a_new_slice_with_its_whole() -> None:
    whole = {"objectId": "Apple|+00.00|+00.90|+00.00", "objectType": "Apple", "isCooked": False, "isDirty": False}
    piece = {"objectId": "Apple|+00.00|+00.90|+00.00|AppleSliced_0", "objectType": "AppleSliced", "isCooked": False, "isDirty": False}
    mug_before = {"objectId": "Mug|+01.00|+00.90|+00.00", "objectType": "Mug", "isDirty": True}
    mug_after = {**mug_before, "isDirty": False, "simbotPickedUp": 1}
    assert state_changes([whole, mug_before], [piece, mug_after]) == {
        piece["objectId"]: {"objectType": "AppleSliced"}, mug_before["objectId"]: {"isDirty": False, "simbotPickedUp": 1}}


def test_a_generated_episode_round_trips_and_its_goal_is_the_replayed_future(teach: DomainSpec) -> None:
    from danli_plan.sim.episode_generation import generate_episode
    episode = generate_episode(0, seed=0).episode
    edh = json.loads(json.dumps(episode_to_edh(episode, teach)))
    instance = edh_from_dict(edh, teach.ontology, "generated")
    assert_same_world(import_edh(instance, teach).world, episode.world)
    assert edh["state_changes"]["objects"], "the oracle's future changes something"
    assert edh["expected_init_goal_conditions_satisfied"] < edh["expected_init_goal_conditions_total"]


def test_a_teach_diff_records_only_what_changed_since_the_game_began(teach: DomainSpec) -> None:
    start = export_kitchen(teach)
    before = {"Plate_0": {"isDirty": True}, "Bread_0": {"isSliced": False}}
    initial = WorldState(tuple(type(i)(i.id, i.class_name, states=before.get(i.id, i.states), parents=() if i.id == "Plate_0" else i.parents,
                                       centroid=i.centroid, size=i.size)
                               for i in start.instances if i.class_name != "BreadSliced"), start.agent)
    episode = plate_of_toast_episode(teach, start, initial)
    full, diff = episode_to_edh(episode, teach), episode_to_edh(episode, teach, diff=True)
    objects = diff["init_state_diff"]["objects"]
    assert objects.keys() < full["init_state_diff"]["objects"].keys()
    assert "Mug|+02.00|+00.90|+01.00" not in objects, "a mug dirty since the game began and never moved: not listed"
    plate = objects["Plate|+01.20|+00.90|+01.00"]
    assert plate["isDirty"] is False and plate["parentReceptacles"] == ["CounterTop|+01.00|+00.90|+01.00"] and "position" in plate
    assert objects["Bread|+01.40|+00.90|+01.00"] == {"isSliced": True}
    assert objects["Bread|+01.40|+00.90|+01.00|BreadSliced_0"]["objectType"] == "BreadSliced", "a new slice is recorded"
    scene = {s.class_name: s for s in scene_objects(diff, teach.ontology)}
    assert "Mug" not in scene and scene["Plate"].dirty is False
    assert annotate_edh(edh_from_dict(diff, teach.ontology), teach).to_dict() == annotate_edh(edh_from_dict(full, teach.ontology), teach).to_dict()
    assert diff["state_changes"] == full["state_changes"]
