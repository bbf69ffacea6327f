"""Floor plans: the dict format round-trips, and malformed ones name the field."""

from __future__ import annotations

import pytest

from danli_plan.floor_plan import FloorPlan, FloorPlanError, rectangle
from danli_plan.sim import generate_scene


def test_round_trip() -> None:
    plan = generate_scene(2).floor_plan
    assert FloorPlan.from_dict(plan.to_dict()) == plan


def test_cells_and_centres() -> None:
    plan = rectangle(1.0, 2.0, 3.0, 3.0)
    assert plan.shape == (4, 8)
    assert plan.centre(0, 0) == (1.125, 2.125)
    assert plan.cell_of(1.13, 2.9) == (3, 0)
    assert plan.is_inside(2.9, 2.9) and not plan.is_inside(3.1, 2.9)


def test_outside_cells_are_walls() -> None:
    plan = FloorPlan(("..", "#."))
    assert not plan.is_inside(0.1, 0.3) and plan.is_inside(0.3, 0.3)
    assert ((0.0, 0.0, 0.25), (0.25, plan.wall_height, 0.5)) in plan.wall_boxes


@pytest.mark.parametrize("change, field", [
    ({"format": "other"}, "format"),
    ({"rows": ["..", "."]}, r"rows\[1\]"),
    ({"rows": [".x"]}, r"rows\[0\]"),
    ({"rows": ["##"]}, "rows"),
    ({"origin": [0]}, "origin"),
    ({"cell": 0}, "cell"),
])
def test_malformed_plans_name_the_field(change: dict, field: str) -> None:
    data = {**rectangle(0, 0, 1, 1).to_dict(), **change}
    with pytest.raises(FloorPlanError, match=f"plan.json: {field}: expected"):
        FloorPlan.from_dict(data, "plan.json")
