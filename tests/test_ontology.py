"""Reading an ontology (danli_plan.ontology): the placement facts, and errors that name the field."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.errors import OntologyError
from danli_plan.ontology import load_ontology


def write(tmp_path: Path, placement: Any) -> Path:
    data = {"schema_version": 1, "classes": {
        "Mug": {"affordances": ["pickupable"], "receptacles": ["CounterTop"]},
        "CounterTop": {"affordances": ["receptacle"]}, "Toaster": {"affordances": ["toggleable"]}},
        "placement": placement}
    path = tmp_path / "ontology.json"
    path.write_text(json.dumps(data))
    return path


def test_placement_facts_are_read(tmp_path: Path) -> None:
    placement = load_ontology(write(tmp_path, {"holds": {"on_top": ["CounterTop"]}, "described_on": ["CounterTop"],
                                               "mounts": {"Toaster": ["CounterTop"]}})).placement
    assert placement.holds_on_top == {"CounterTop"} and placement.holds_inside == frozenset()
    assert placement.described_on == {"CounterTop"} and placement.mounts == {("Toaster", "CounterTop")}
    assert placement.set_into == frozenset() and placement.homes == {}


def test_homes_keep_their_order_of_preference(tmp_path: Path) -> None:
    placement = load_ontology(write(tmp_path, {"homes": {"Mug": ["Toaster", "CounterTop"]}})).placement
    assert placement.homes == {"Mug": ("Toaster", "CounterTop")}


def test_the_teach_ontology_says_how_receptacles_hold_things(teach: DomainSpec) -> None:
    placement = teach.ontology.placement
    assert "Cabinet" in placement.holds_inside and "CounterTop" in placement.holds_on_top
    assert "TowelHolder" in placement.holds_hanging and ("Sink", "CounterTop") in placement.set_into


@pytest.mark.parametrize("placement, message", [
    ({"holds": {"inside": ["Cupboard"]}}, r"placement.holds.inside: unknown class `Cupboard`"),
    ({"mounts": {"Toaster": ["CounterTops"]}}, r"placement.mounts.Toaster: unknown class `CounterTops` \(did you mean `CounterTop`\?\)"),
    ({"mounts": {"Toastr": ["CounterTop"]}}, r"placement.mounts: unknown class `Toastr`"),
    ({"described_on": "CounterTop"}, r"placement.described_on: expected a list of class names"),
    ({"homes": {"Mug": ["Counter"]}}, r"placement.homes.Mug: unknown class `Counter`"),
    ({"homes": ["Mug"]}, r"placement.homes: expected an object of class -> classes"),
    ([], r"placement: expected an object"),
])
def test_bad_placement_facts_name_the_field(tmp_path: Path, placement: Any, message: str) -> None:
    with pytest.raises(OntologyError, match=message):
        load_ontology(write(tmp_path, placement))


def test_default_states_are_the_listed_states_a_class_affords(teach: DomainSpec) -> None:
    assert teach.ontology.default_states("Mug") == {"isDirty": False, "isFilledWithLiquid": False}
    assert teach.ontology.default_states("Fridge") == {"isOpen": False}
    assert teach.ontology.default_states("CounterTop") == {}


def test_a_state_of_an_unknown_affordance_names_the_field(tmp_path: Path) -> None:
    path = write(tmp_path, {})
    data = json.loads(path.read_text())
    path.write_text(json.dumps({**data, "affordances": ["openable"], "state_affordances": {"isOpen": "opnable"}}))
    with pytest.raises(OntologyError, match=r"state_affordances.isOpen: unknown affordance `opnable` \(did you mean `openable`\?\)"):
        load_ontology(path)
    path.write_text(json.dumps({**data, "listed_states": ["isOpen"]}))
    with pytest.raises(OntologyError, match="listed_states: `isOpen` has no entry in state_affordances"):
        load_ontology(path)
