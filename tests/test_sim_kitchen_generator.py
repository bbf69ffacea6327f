"""Seeded kitchen variations (danli_plan.sim.kitchen_generator): counts within range, compatible parents,
valid worlds, varied initial states, the unobserved variant."""

from __future__ import annotations

from collections import Counter
from typing import Any

import pytest

from danli_plan.sim.kitchens import generate_kitchen
from danli_plan.world_io import world_from_dict

RANGE = (60, 130)
SEEDS = range(10)


@pytest.fixture(scope="module")
def generated() -> dict[int, dict[str, Any]]:
    return {seed: generate_kitchen(seed, objects=RANGE) for seed in SEEDS}


def test_counts_within_range(generated: dict[int, dict[str, Any]]) -> None:
    counts = [len(w["instances"]) for w in generated.values()]
    assert all(RANGE[0] <= n <= RANGE[1] for n in counts), counts
    assert max(counts) - min(counts) >= 30, counts  # the seeds span the range
    for lohi in ((60, 60), (100, 110), (130, 130)):
        assert lohi[0] <= len(generate_kitchen(2, objects=lohi)["instances"]) <= lohi[1]


def test_every_parent_is_compatible(teach, generated: dict[int, dict[str, Any]]) -> None:
    ontology = teach.ontology
    for world in [*generated.values(), generate_kitchen(0), generate_kitchen(0, "unobserved"),
                  generate_kitchen(1, "unobserved", objects=RANGE)]:
        classes = {i["id"]: i["class"] for i in world["instances"]}
        for instance in world["instances"]:
            cls = ontology.classes[instance["class"]]
            for parent in instance.get("parents", []):
                receptacle = classes[parent]
                assert ontology.affords(receptacle, "receptacle"), (instance["id"], parent)
                if "pickupable" in cls.affordances:
                    assert receptacle in cls.receptacles, (instance["id"], parent)
                else:
                    assert (cls.name, receptacle) in ontology.placement.mounts, (instance["id"], parent)


def test_worlds_validate(teach, generated: dict[int, dict[str, Any]]) -> None:
    for seed, world in generated.items():
        w = world_from_dict(world, teach.ontology, f"<seed {seed}>")
        assert len(w.instances) == len(world["instances"])
        assert world["schema_version"] == 1 and world["domain"] == "teach"


def test_initial_states_vary(generated: dict[int, dict[str, Any]]) -> None:
    seen: Counter[str] = Counter()
    for world in generated.values():
        instances = world["instances"]
        by_id = {i["id"]: i for i in instances}
        states = [i.get("states", {}) for i in instances]
        seen["dirty"] += any(s.get("isDirty") for s in states)
        seen["filled cup"] += any(i["class"] == "Cup" and i.get("states", {}).get("isFilledWithLiquid") for i in instances)
        seen["unobserved"] += any(i.get("observed") is False for i in instances)
        seen["in closed cabinet"] += any(by_id[p]["class"] == "Cabinet" and not by_id[p]["states"]["isOpen"]
                                         for i in instances for p in i.get("parents", []))
        seen["agent moved"] += world["agent"]["position"] != [3.0, 0.9, 2.5]
        # the classes tasks need are always there
        classes = {i["class"] for i in instances}
        assert {"Mug", "Knife", "Bread", "Potato", "Egg", "Pot", "Pan", "CoffeeMachine", "Toaster", "Faucet"} <= classes
    assert seen["dirty"] == len(generated) and seen["in closed cabinet"] == len(generated)
    assert seen["filled cup"] >= 2 and seen["unobserved"] >= 2 and seen["agent moved"] == len(generated)
    dirty = {tuple(sorted(i["id"] for i in w["instances"] if i.get("states", {}).get("isDirty"))) for w in generated.values()}
    assert len(dirty) >= 5


def test_unobserved_variant_of_a_generated_kitchen() -> None:
    world = generate_kitchen(6, "unobserved", objects=RANGE)
    classes = {i["class"] for i in world["instances"]}
    assert not classes & {"CoffeeMachine", "Knife", "ButterKnife", "Mug"}
    assert RANGE[0] <= len(world["instances"]) <= RANGE[1]


def test_an_optional_object_without_room_is_left_out(teach) -> None:
    # seed 1769868 (the seen scene 884934 of `danli sim generate --seed 7`, episode 266) draws an optional statue
    # whose only home, the shelf, is full: the kitchen is built without it instead of failing with NoRoom
    world = generate_kitchen(1769868, objects=RANGE)
    assert RANGE[0] <= len(world["instances"]) <= RANGE[1]
    assert len(world_from_dict(world, teach.ontology, "<seed 1769868>").instances) == len(world["instances"])
