"""Export of episodes in the EDH layout, and the round trip: importing the export gives the episode's world."""

from __future__ import annotations

import json

from danli_plan.domain import DomainSpec
from danli_plan.episode import ActionRecord, Episode
from danli_plan.floor_plan import rectangle
from danli_plan.subgoal import Subgoal
from danli_plan.tasks.families import Task
from danli_plan.teach.annotate import annotate_edh
from danli_plan.teach.edh import edh_from_dict
from danli_plan.teach.export import episode_to_edh, state_changes
from danli_plan.teach.importer import import_edh
from danli_plan.world import WorldState
from danli_plan.world_io import world_to_dict
from tests.conftest import obj, world


def _kitchen(teach: DomainSpec) -> WorldState:
    return world(
        teach,
        obj("CounterTop_0", (1.0, 1.0)),
        obj("Cabinet_0", (2.0, 1.0), isOpen=False),
        obj("Mug_0", (2.0, 1.0), ("Cabinet_0",), isDirty=True),
        obj("Plate_0", (1.2, 1.0), ("CounterTop_0",), isDirty=False),
        obj("Bread_0", (1.4, 1.0), ("CounterTop_0",), isSliced=True),
        obj("BreadSliced_from_Bread_0_1", (1.4, 1.1), ("Plate_0",), isCooked=True),
        obj("Knife_0", (1.5, 1.0)),
        holding="Knife_0", position=(1.0, 2.0),
    )


def _episode(teach: DomainSpec, start: WorldState, initial: WorldState | None = None) -> Episode:
    return Episode(
        instance_id="seen_0001", game_id="seen_0_0001", split="seen", seed=0, task=Task("Plate Of Toast"),
        floor_plan=rectangle(0.0, 0.0, 3.0, 3.0), world=start,
        dialog_history=(("Commander", "make a plate of toast"),),
        driver_action_history=(ActionRecord("Pickup", "Knife_0", 0.5, 0.5), ActionRecord("Slice", "Bread_0", 0.5, 0.6)),
        completed_subgoals=(Subgoal("Bread", "isSliced"),), future_subgoals=(Subgoal("Plate", "isClean"),),
        extras={"initial_world": world_to_dict(initial)} if initial is not None else {},
    )


def _same(a: WorldState, b: WorldState) -> None:
    """Equal as world states: ids, classes, the states that hold, parents, places, sizes and the agent."""
    def view(w: WorldState):  # type: ignore[no-untyped-def]
        return {i.id: (i.class_name, {k for k, v in i.states.items() if v}, i.parents, i.centroid, i.size) for i in w.instances}
    assert view(a) == view(b)
    assert (a.agent.position, a.agent.heading, a.agent.holding) == (b.agent.position, b.agent.heading, b.agent.holding)


def test_round_trip_gives_the_same_world(teach: DomainSpec) -> None:
    start = _kitchen(teach)
    edh = json.loads(json.dumps(episode_to_edh(_episode(teach, start), teach)))
    instance = edh_from_dict(edh, teach.ontology, "exported")
    _same(import_edh(instance, teach).world, start)
    assert instance.danli_subgoals == {"completed": [["Bread", "isSliced", None]], "future": [["Plate", "isClean", None]]}


def test_the_layout_is_teach_s(teach: DomainSpec) -> None:
    edh = episode_to_edh(_episode(teach, _kitchen(teach)), teach)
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
    start = _kitchen(teach)
    initial = WorldState(tuple(i if i.id != "Plate_0" else type(i)(i.id, i.class_name, states={"isDirty": True}, parents=i.parents,
                                                                    centroid=i.centroid, size=i.size) for i in start.instances), start.agent)
    edh = episode_to_edh(_episode(teach, start, initial), teach)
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
    _same(import_edh(instance, teach).world, episode.world)
    assert edh["state_changes"]["objects"], "the oracle's future changes something"
    assert edh["expected_init_goal_conditions_satisfied"] < edh["expected_init_goal_conditions_total"]
