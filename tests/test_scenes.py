"""Generated kitchens (danli_plan.scenes): the example kitchen unchanged, seeded variations within range."""

from __future__ import annotations

import importlib.util
import json
from collections import Counter
from pathlib import Path
from typing import Any

import pytest

from danli_plan.errors import DanliError
from danli_plan.scenes import MOUNTS, generate_kitchen, kitchen_json_text
from danli_plan.world_io import world_from_dict

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
RANGE = (60, 130)
SEEDS = range(10)


@pytest.fixture(scope="module")
def generated() -> dict[int, dict[str, Any]]:
    return {seed: generate_kitchen(seed, objects=RANGE) for seed in SEEDS}


def test_example_kitchen_unchanged() -> None:
    for variant, name in (("full", "kitchen.json"), ("unobserved", "kitchen_unobserved.json")):
        path = EXAMPLES / name
        world = generate_kitchen(0, variant)
        assert world == json.loads(path.read_text())
        assert kitchen_json_text(world) == path.read_text()  # byte for byte, as the script writes it


def test_script_writes_the_example_byte_identical(tmp_path: Path) -> None:
    spec = importlib.util.spec_from_file_location("make_example_kitchen", ROOT / "scripts" / "make_example_kitchen.py")
    assert spec and spec.loader
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    out = tmp_path / "kitchen.json"
    assert script.main(["--seed", "0", "--out", str(out)]) == 0
    assert out.read_bytes() == (EXAMPLES / "kitchen.json").read_bytes()
    assert script.main(["--seed", "0", "--variant", "unobserved", "--out", str(out)]) == 0
    assert out.read_bytes() == (EXAMPLES / "kitchen_unobserved.json").read_bytes()
    assert script.main(["--seed", "3", "--objects", "70", "80", "--out", str(out)]) == 0
    assert json.loads(out.read_text()) == generate_kitchen(3, objects=(70, 80))
    assert script.main(["--seed", "3", "--objects", "10", "20", "--out", str(tmp_path / "none.json")]) == 1
    assert not (tmp_path / "none.json").exists()


def test_deterministic_per_seed(generated: dict[int, dict[str, Any]]) -> None:
    assert generate_kitchen(4, objects=RANGE) == generated[4]
    assert generate_kitchen(5) == generate_kitchen(5)
    assert generate_kitchen(1) != generate_kitchen(0)
    texts = {json.dumps(w["instances"]) for w in generated.values()}
    assert len(texts) == len(generated)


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
                    assert (cls.name, receptacle) in MOUNTS, (instance["id"], parent)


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


@pytest.mark.parametrize("arguments, message", [
    ({"objects": (10, 20)}, "at least"),
    ({"objects": (90, 80)}, "lo <= hi"),
    ({"objects": (60,)}, "two integers"),
    ({"variant": "hidden"}, "variant"),
])
def test_bad_requests_are_danli_errors(arguments: dict[str, Any], message: str) -> None:
    with pytest.raises(DanliError, match=message):
        generate_kitchen(0, **arguments)
