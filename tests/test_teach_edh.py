"""Reading EDH instances: the parts of the fixture, objectIds, and one clear line for each kind of bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.errors import TeachError
from danli_plan.teach.actions import ACTION_INDEX, BY_NAME
from danli_plan.teach.edh import assign_object_ids, edh_from_dict, format_object_id, load_edh, parse_object_id
from tests.helpers.teach_edh import KITCHEN, MUG, kitchen
from tests.helpers.worlds import obj, world


def test_reads_the_parts_of_an_instance(teach: DomainSpec) -> None:
    edh = load_edh(KITCHEN, teach.ontology)
    assert edh.instance_id == "kitchen.edh1" and edh.game_id == "kitchen"
    assert edh.dialog[1][0] == "Commander"
    assert [a.name for a in edh.history] == ["Text", "Forward", "Pickup", "Slice"]
    assert edh.future[1].oid == MUG and edh.future[1].x == 0.5
    assert edh.classes["Sink|-01.00|+00.90|-01.00|SinkBasin"] == "SinkBasin"
    assert edh.classes["Tomato|+00.50|+00.98|+00.20|TomatoSliced_1"] == "TomatoSliced"
    assert (edh.expected_init_total, edh.expected_init_satisfied, edh.pred_start_idx) == (22, 8, 4)


def test_object_ids_follow_teach() -> None:
    part = parse_object_id("Tomato|+00.51|+00.98|+00.68|TomatoSliced_6")
    assert part is not None and part.class_name == "TomatoSliced" and part.base == "Tomato|+00.51|+00.98|+00.68"
    assert part.position == (0.51, 0.98, 0.68) and part.is_part
    bed = parse_object_id("Bed|-00.84|00.00|-00.36")
    assert bed is not None and bed.class_name == "Bed" and not bed.is_part
    assert parse_object_id("Mug_0") is None
    assert format_object_id("Mug", (1.0, 0.9, -1.2)) == "Mug|+01.00|+00.90|-01.20"


def test_our_instances_get_object_ids_and_slices_their_whole_s(teach: DomainSpec) -> None:
    w = world(teach, obj("Bread_0", (1.0, -1.2)), obj("BreadSliced_from_Bread_0_3", (1.0, -1.1)), obj("Mug_0", (1.0, -1.2)))
    ids = assign_object_ids([w])
    assert ids["Bread_0"] == "Bread|+01.00|+00.90|-01.20"
    assert ids["BreadSliced_from_Bread_0_3"] == "Bread|+01.00|+00.90|-01.20|BreadSliced_2"
    assert ids["Mug_0"] == "Mug|+01.00|+00.90|-01.20"


def test_the_action_table_is_teach_s() -> None:
    assert BY_NAME["Pickup"].action_id == 200 and ACTION_INDEX["Pickup"] == 15
    assert BY_NAME["Turn Left"].pose_delta == (0, 0, 0, 0, 0, 90) and ACTION_INDEX["Text"] == 33


@pytest.mark.parametrize("change, message", [
    (lambda d: d.pop("state_changes"), "kitchen: state_changes: missing key"),
    (lambda d: d["init_state_diff"]["objects"][MUG].update(objectType="Mugg"),
     f'kitchen: init_state_diff.objects["{MUG}"].objectType: unknown object type `Mugg` (did you mean `Mug`?)'),
    (lambda d: d["driver_action_history"][2].update(action_name="Pickupp", action_id=200),
     "kitchen: driver_action_history[2].action_name: unknown TEACh action `Pickupp` (did you mean `Pickup`?)"),
    (lambda d: d["driver_actions_future"][0].update(action_id=200),
     "kitchen: driver_actions_future[0].action_id: `Place` has TEACh action id 201, found int 200"),
    (lambda d: d["driver_actions_future"][0].update(oid="CounterTop_0"),
     "kitchen: driver_actions_future[0].oid: expected an AI2-THOR objectId or null"),
    (lambda d: d["driver_actions_future"][0].update(x=1.5), "kitchen: driver_actions_future[0].x: expected a number in [0, 1]"),
    (lambda d: d["init_state_diff"]["objects"].update({"Mug|1|2": {}}),
     'kitchen: init_state_diff.objects["Mug|1|2"]: expected an AI2-THOR objectId'),
    (lambda d: d.update(dialog_history=[["Driver"]]), "kitchen: dialog_history[0]: expected [speaker, utterance] strings"),
])
def test_bad_input_is_one_line_naming_the_field(teach: DomainSpec, change, message: str) -> None:
    data = kitchen()
    change(data)
    with pytest.raises(TeachError) as caught:
        edh_from_dict(data, teach.ontology, "kitchen")
    assert str(caught.value).startswith(message) and "\n" not in str(caught.value)


def test_files_that_are_not_edh_instances(teach: DomainSpec, tmp_path: Path) -> None:
    with pytest.raises(TeachError, match="not an EDH instance: expected a JSON object"):
        edh_from_dict([1, 2], teach.ontology, "x.json")
    with pytest.raises(TeachError, match=r"none of the keys .* found keys `schema_version`, `instances`"):
        edh_from_dict({"schema_version": 1, "instances": []}, teach.ontology, "x.json")
    with pytest.raises(TeachError, match=r"danli episode, not an EDH instance; .* `danli teach export`"):
        edh_from_dict({"format": "danli-episode"}, teach.ontology, "x.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{\n  \"instance_id\": ,\n}")
    with pytest.raises(TeachError, match=r"bad.json:2:18: malformed JSON"):
        load_edh(bad, teach.ontology)


def test_unknown_classes_can_be_skipped(teach: DomainSpec) -> None:
    data = kitchen()
    data["init_state_diff"]["objects"]["Cart|+01.00|+00.00|+01.00"] = {"distance": 2.0}
    with pytest.raises(TeachError, match=r"unknown object type `Cart` .*; pass --skip-unknown"):
        edh_from_dict(json.loads(json.dumps(data)), teach.ontology, "kitchen")
    edh = edh_from_dict(data, teach.ontology, "kitchen", skip_unknown=True)
    assert "Cart|+01.00|+00.00|+01.00" not in edh.objects
    assert len(edh.skipped) == 1 and edh.skipped[0].startswith('init_state_diff.objects["Cart|+01.00|+00.00|+01.00"]: unknown object type `Cart`')
