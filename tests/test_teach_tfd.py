"""The TfD view of an EDH instance: the game's start, the whole dialog, the whole session's goal."""

from __future__ import annotations

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.errors import TeachError
from danli_plan.teach.edh import edh_from_dict
from danli_plan.teach.edh_scene import build_scene
from danli_plan.teach.pipeline import read_edh
from danli_plan.teach.tfd import game_start_objects, tfd_view
from tests.helpers.teach_edh import room_edh

KNIFE = "Knife|-00.50|+01.10|+01.20"


def test_the_game_starts_before_the_history() -> None:
    view = tfd_view(room_edh(), "room.json")
    assert view["driver_action_history"] == []
    assert [a["action_name"] for a in view["driver_actions_future"]] == ["Open", "Pickup", "Place", "Pickup", "Place", "Stop"]
    assert view["init_state_diff"]["objects"][KNIFE] == {"distance": 1.0}  # moved by the history: back where its id says
    assert view["state_changes"]["objects"]["Cabinet|+01.80|+00.40|-01.00"] == {"isOpen": True}


def test_changed_states_are_turned_back_and_cut_slices_left_out() -> None:
    start = game_start_objects({"Bread|+00.00|+00.90|+00.00": {"isSliced": True, "distance": 1.0},
                                "Bread|+00.00|+00.90|+00.00|BreadSliced_1": {"objectType": "BreadSliced"},
                                "Mug|+01.00|+00.90|+00.00": {"isDirty": False, "simbotPickedUp": 1, "isPickedUp": True}})
    assert start == {"Bread|+00.00|+00.90|+00.00": {"isSliced": False, "distance": 1.0}, "Mug|+01.00|+00.90|+00.00": {"isDirty": True}}


def test_the_dialog_is_every_utterance_of_the_session() -> None:
    assert tfd_view(room_edh(), "room.json")["dialog_history"] == [["Driver", "hi"], ["Commander", "put the mug in the sink"], ["Driver", "done"]]


def test_the_scene_and_goal_of_the_game(teach: DomainSpec) -> None:
    read = read_edh(edh_from_dict(tfd_view(room_edh(), "room.json"), teach.ontology, "room.json"), teach)
    scene = build_scene(read, teach)
    cabinet = next(i for i in scene.scene.world.instances if i.class_name == "Cabinet")
    assert not cabinet.state("isOpen")
    assert [str(s) for s in read.future_subgoals] == ["Knife parentReceptacles CounterTop", "Mug parentReceptacles SinkBasin"]
    assert len(read.edh.future) == 6


def test_a_file_without_the_final_diff_or_exported_by_danli_is_refused() -> None:
    data = room_edh()
    del data["final_state_diff"]
    with pytest.raises(TeachError, match=r"room.json: final_state_diff: missing"):
        tfd_view(data, "room.json")
    with pytest.raises(TeachError, match=r"room.json: danli_instance_ids: this EDH file was exported by danli"):
        tfd_view(room_edh(danli_instance_ids={}), "room.json")
