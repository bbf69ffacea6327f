"""Checks on the checked-in TEACh ontology (domains/teach/ontology.json).

Only the generated file is read; the reference tables under ../shared are never touched.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

ONTOLOGY_PATH = Path(__file__).resolve().parent.parent / "domains" / "teach" / "ontology.json"

# Receptacle-list entries in the source that lack the receptacle affordance. DANLI's table has
# none once the unknown AI2-THOR "Cart" is dropped by scripts/make_teach_ontology.py.
KNOWN_NON_RECEPTACLE_TARGETS: set[str] = set()


@pytest.fixture(scope="module")
def ontology() -> dict[str, Any]:
    with ONTOLOGY_PATH.open(encoding="utf-8") as handle:
        return json.load(handle)


def known_classes(ontology: dict[str, Any]) -> set[str]:
    return set(ontology["classes"]) | set(ontology["structural_classes"])


def test_shape(ontology: dict[str, Any]) -> None:
    assert ontology["schema_version"] == 1
    assert set(ontology) == {"schema_version", "source", "affordances", "states", "classes",
                             "structural_classes", "semantic_classes", "placement", "state_affordances",
                             "listed_states"}
    assert ontology["affordances"] == ["breakable", "cookable", "dirtyable", "fillable",
                                       "moveable", "openable", "pickupable", "receptacle",
                                       "sliceable", "toggleable", "usedup"]
    assert {"isToggled", "isOpen", "isSliced", "simbotIsBoiled"} <= set(ontology["states"])


def test_class_counts(ontology: dict[str, Any]) -> None:
    assert len(ontology["classes"]) == 120
    assert set(ontology["structural_classes"]) == {"Curtains", "Floor", "Painting", "Poster",
                                                   "TargetCircle"}
    assert not set(ontology["classes"]) & set(ontology["structural_classes"])


def test_class_entries(ontology: dict[str, Any]) -> None:
    allowed = set(ontology["affordances"])
    for name, entry in ontology["classes"].items():
        assert entry["affordances"], name
        assert set(entry["affordances"]) <= allowed, name
        assert entry["affordances"] == sorted(entry["affordances"]), name
        assert entry["receptacles"] == sorted(set(entry["receptacles"])), name
        if "pickupable" not in entry["affordances"]:
            assert entry["receptacles"] == [], name
        assert isinstance(entry["words"], str) and entry["words"], name
    assert ontology["classes"]["CoffeeMachine"]["words"] == "coffee machine"


def test_receptacles_have_receptacle_affordance(ontology: dict[str, Any]) -> None:
    classes = ontology["classes"]
    known = known_classes(ontology)
    odd: set[str] = set()
    for name, entry in classes.items():
        for target in entry["receptacles"]:
            assert target in known, f"{name} -> unknown {target}"
            if target not in classes or "receptacle" not in classes[target]["affordances"]:
                odd.add(target)
    assert odd == KNOWN_NON_RECEPTACLE_TARGETS


def test_known_placements(ontology: dict[str, Any]) -> None:
    classes = ontology["classes"]
    assert {"CoffeeMachine", "SinkBasin"} <= set(classes["Mug"]["receptacles"])
    assert "Toaster" in classes["BreadSliced"]["receptacles"]


def test_knives(ontology: dict[str, Any]) -> None:
    assert {"Knife", "ButterKnife"} <= set(ontology["semantic_classes"]["Knives"])
    assert "Knives" in ontology["classes"]["Knife"]["semantic_classes"]
    assert "Knives" in ontology["classes"]["ButterKnife"]["semantic_classes"]
    assert "Tables" in ontology["semantic_classes"]


def test_semantic_members_are_known(ontology: dict[str, Any]) -> None:
    known = known_classes(ontology)
    for semantic, members in ontology["semantic_classes"].items():
        assert members, semantic
        assert members == sorted(set(members)), semantic
        unknown = set(members) - known
        assert not unknown, f"{semantic}: {sorted(unknown)}"


def test_semantic_membership_consistent(ontology: dict[str, Any]) -> None:
    groups = ontology["semantic_classes"]
    for name, entry in ontology["classes"].items():
        expected = sorted(s for s, members in groups.items() if name in members)
        assert entry["semantic_classes"] == expected, name


def test_every_receptacle_holds_its_contents_one_way(ontology: dict[str, Any]) -> None:
    receptacles = {name for name, entry in ontology["classes"].items() if "receptacle" in entry["affordances"]}
    holds = ontology["placement"]["holds"]
    assert set(holds) == {"inside", "on_top", "hanging"}
    listed = [cls for group in holds.values() for cls in group]
    assert sorted(listed) == sorted(receptacles)
    assert {"Cabinet", "Pot", "Mug", "SinkBasin"} <= set(holds["inside"])
    assert {"CounterTop", "Plate", "StoveBurner", "Sofa"} <= set(holds["on_top"])
    # The dialogs say "on" for the surfaces (all but the ottoman, as they always have).
    assert set(ontology["placement"]["described_on"]) == set(holds["on_top"]) - {"Ottoman"}


def test_mounts_and_set_into_name_fixed_classes(ontology: dict[str, Any]) -> None:
    placement = ontology["placement"]
    for table in ("mounts", "set_into"):
        for cls, others in placement[table].items():
            assert "pickupable" not in ontology["classes"][cls]["affordances"]
            assert all("receptacle" in ontology["classes"][o]["affordances"] for o in others if table == "mounts")
    assert placement["mounts"]["SinkBasin"] == ["Sink"] and placement["set_into"] == {"Sink": ["CounterTop"]}


def test_every_listed_state_has_its_affordance(ontology: dict[str, Any]) -> None:
    affordances = ontology["state_affordances"]
    assert set(affordances) <= set(ontology["states"]) and set(affordances.values()) <= set(ontology["affordances"])
    assert set(ontology["listed_states"]) <= set(affordances)
    assert affordances["simbotIsFilledWithCoffee"] == "fillable" and "isBroken" not in ontology["listed_states"]
