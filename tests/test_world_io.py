"""World-state files: validation names the JSON path, what was expected and a hint; save/load round trip."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.errors import WorldStateError
from danli_plan.world_io import load_world, save_world, world_from_dict, world_to_dict
from tests.helpers.worlds import KITCHEN_CORNER, obj, world


def data(*instances, **agent):
    return {"schema_version": 1, "domain": "teach", "agent": {"position": [0, 0.9, 0], "heading": 0, **agent}, "instances": list(instances)}


def error_of(teach, payload) -> str:
    with pytest.raises(WorldStateError) as caught:
        world_from_dict(payload, teach.ontology, "w.json")
    return str(caught.value)


def test_round_trip_keeps_everything(teach, tmp_path: Path) -> None:
    original = world(teach, *KITCHEN_CORNER, position=(3.0, 2.0))
    path = tmp_path / "w.json"
    save_world(original, path)
    loaded = load_world(path, teach.ontology)
    assert world_to_dict(loaded) == world_to_dict(original)
    assert loaded.by_id["Mug_0"].parents == ("Cabinet_0",)
    assert loaded.by_id["Mug_0"].state("isDirty")
    assert not list(tmp_path.glob(".*tmp"))


def test_unknown_class_names_path_and_hint(teach) -> None:
    message = error_of(teach, data({"id": "Mugg_0", "class": "Mugg"}))
    assert message == "w.json: instances[0].class: unknown class `Mugg` (did you mean `Mug`?)"


def test_unknown_state_with_hint(teach) -> None:
    message = error_of(teach, data(obj("Mug_0", isDirrty=True)))
    assert "instances[0].states.isDirrty: unknown state (did you mean `isDirty`?)" in message


def test_parent_that_does_not_exist(teach) -> None:
    message = error_of(teach, data(obj("Mug_0", parents=("Cabinet_9",)), obj("Cabinet_0")))
    assert "instances[0].parents[0]: no instance `Cabinet_9` (did you mean `Cabinet_0`?)" in message


def test_held_object_in_a_receptacle(teach) -> None:
    message = error_of(teach, data(obj("CounterTop_0"), obj("Mug_0", parents=("CounterTop_0",)), holding="Mug_0"))
    assert "agent.holding: `Mug_0` is held but also sits in `CounterTop_0`" in message


def test_duplicate_ids(teach) -> None:
    message = error_of(teach, data(obj("Mug_0"), obj("Mug_0")))
    assert "instances[1].id: duplicate id `Mug_0` (first used at instances[0])" in message


def test_wrong_types(teach) -> None:
    assert "instances[0].states.isDirty: expected true or false, found str" in error_of(teach, data(obj("Mug_0", isDirty="yes")))
    record = obj("Mug_0")
    record["centroid"] = [1, 2]
    assert "instances[0].centroid: expected [x, y, z] in metres" in error_of(teach, data(record))
    assert "instances: expected a list of instances, found dict" in error_of(teach, {"schema_version": 1, "instances": {}})


def test_id_must_start_with_its_class(teach) -> None:
    assert "instances[0].id: expected an id `Mug_<n>`" in error_of(teach, data({"id": "Cup_0", "class": "Mug"}))


def test_schema_version_and_unknown_field(teach) -> None:
    assert "schema_version: expected 1, found 7" in error_of(teach, {**data(), "schema_version": 7})
    assert "instnces: unknown field (did you mean `instances`?)" in error_of(teach, {**data(), "instnces": []})


def test_parent_cycle(teach) -> None:
    message = error_of(teach, data(obj("Bowl_0", parents=("Plate_0",)), obj("Plate_0", parents=("Bowl_0",))))
    assert "is inside itself through its parents" in message


def test_malformed_json_names_line(tmp_path: Path, teach) -> None:
    path = tmp_path / "bad.json"
    path.write_text('{"schema_version": 1,\n "instances": [}\n')
    with pytest.raises(WorldStateError, match=r"bad.json:2:\d+: malformed JSON"):
        load_world(path, teach.ontology)


def test_missing_file(tmp_path: Path, teach) -> None:
    with pytest.raises(WorldStateError, match="cannot read the world-state file"):
        load_world(tmp_path / "none.json", teach.ontology)


def test_saved_file_is_plain_json(teach, tmp_path: Path) -> None:
    path = tmp_path / "w.json"
    save_world(world(teach, *KITCHEN_CORNER), path)
    assert json.loads(path.read_text())["schema_version"] == 1
