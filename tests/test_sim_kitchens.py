"""The kitchens' entry point (danli_plan.sim.kitchens): the example kitchen unchanged, its file text, the
script that writes it, determinism, and bad requests."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from typing import Any

import pytest

from danli_plan.errors import DanliError
from danli_plan.sim.kitchens import generate_kitchen, kitchen_json_text

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
RANGE = (60, 130)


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


def test_deterministic_per_seed() -> None:
    assert generate_kitchen(4, objects=RANGE) == generate_kitchen(4, objects=RANGE)
    assert generate_kitchen(5) == generate_kitchen(5)
    assert generate_kitchen(1) != generate_kitchen(0)
    texts = {json.dumps(generate_kitchen(seed, objects=RANGE)["instances"]) for seed in range(3)}
    assert len(texts) == 3


@pytest.mark.parametrize("arguments, message", [
    ({"objects": (10, 20)}, "at least"),
    ({"objects": (90, 80)}, "lo <= hi"),
    ({"objects": (60,)}, "two integers"),
    ({"variant": "hidden"}, "variant"),
])
def test_bad_requests_are_danli_errors(arguments: dict[str, Any], message: str) -> None:
    with pytest.raises(DanliError, match=message):
        generate_kitchen(0, **arguments)
