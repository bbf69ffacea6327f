"""Plans for every predicate, checked against what a person would do, and always validated."""

from __future__ import annotations

import pytest

from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from tests.helpers.worlds import KITCHEN_CORNER, obj, world


def plan(teach, w, *goals, **options):
    result, _compiled = plan_subgoals(teach, w, [s for g in goals for s in parse_subgoal(g)], **options)
    assert result.solved, result.message
    return [f"{s.action} {' '.join(s.args)}" for s in result.plan], result


def index(steps: list[str], prefix: str) -> int:
    return next(n for n, s in enumerate(steps) if s.startswith(prefix))


def test_coffee_from_a_dirty_mug_rinses_first(teach) -> None:
    steps, result = plan(teach, world(teach, *KITCHEN_CORNER), "Mug isFilledWithCoffee")
    assert index(steps, "Open Cabinet_0") < index(steps, "Pickup Mug_0")
    assert index(steps, "Place Mug_0 SinkBasin_0") < index(steps, "Place Mug_0 CoffeeMachine_0")
    assert "ToggleOn Faucet_0" in steps and steps[-1] == "ToggleOn CoffeeMachine_0"
    assert result.kept_objects == 6 and result.total_objects == 7


def test_unobserved_mug_is_searched_first(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("SinkBasin_0"), obj("Faucet_0"), obj("CoffeeMachine_0", parents=("CounterTop_0",)))
    steps, _ = plan(teach, w, "Mug isFilledWithCoffee")
    searched = index(steps, "Search ")
    assert steps[searched].endswith(" Mug_dummy")
    assert all(searched < n for n, s in enumerate(steps) if "Mug_dummy" in s and not s.startswith("Search"))
    assert "Pickup Mug_dummy" in steps


def test_full_sink_is_cleared_first(teach) -> None:
    w = world(teach, obj("CounterTop_0", (1, 1)), obj("SinkBasin_0", (0.5, 1.2)), obj("Faucet_0", (0.5, 1.4)),
              obj("Plate_0", (0.5, 1.2), ("SinkBasin_0",), isDirty=True), obj("Mug_0", (1, 1), ("CounterTop_0",), isDirty=True))
    steps, _ = plan(teach, w, "Mug isClean")
    assert index(steps, "Pickup Plate_0") < index(steps, "Place Mug_0 SinkBasin_0")
    assert any(s.startswith("Place Plate_0 ") and not s.endswith("SinkBasin_0") for s in steps)


def test_slice_bread_and_toast_two_slices_in_one_plan(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Bread_0", parents=("CounterTop_0",)), obj("Knife_0", parents=("CounterTop_0",)),
              obj("Toaster_0", parents=("CounterTop_0",)))
    steps, _ = plan(teach, w, "Bread isSliced", "2 BreadSliced isCooked")
    slice_at = index(steps, "Slice Bread_0 Knife_0")
    toasted = [s for s in steps if s.startswith("Place BreadSliced_from_Bread_0")]
    assert len({s.split()[1] for s in toasted}) == 2
    assert all(index(steps, s) > slice_at for s in toasted)
    assert steps.count("ToggleOn Toaster_0") >= 1


def test_cook_potato(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Potato_0", parents=("CounterTop_0",)), obj("Microwave_0", parents=("CounterTop_0",), isOpen=False))
    steps, _ = plan(teach, w, "Potato isCooked")
    assert (index(steps, "Open Microwave_0") < index(steps, "Place Potato_0 Microwave_0") < index(steps, "Close Microwave_0")
            < index(steps, "ToggleOn Microwave_0"))


def test_boil_potato_in_a_pot_of_water_on_the_stove(teach) -> None:
    w = world(teach, obj("CounterTop_0", (1, 1)), obj("Potato_0", (1, 1), ("CounterTop_0",)), obj("Pot_0", (1, 1), ("CounterTop_0",)),
              obj("StoveBurner_0", (2, 1)), obj("StoveKnob_0", (2, 1.2)), obj("SinkBasin_0", (0, 1)), obj("Faucet_0", (0, 1.2)))
    steps, _ = plan(teach, w, "Potato simbotIsBoiled")
    filled = index(steps, "Place Pot_0 SinkBasin_0")
    on_stove = index(steps, "Place Pot_0 StoveBurner_0")
    assert index(steps, "ToggleOn Faucet_0") < on_stove and filled < on_stove
    assert index(steps, "ToggleOn StoveKnob_0") < on_stove
    assert "Place Potato_0 Pot_0" in steps


def test_water_the_plant(teach) -> None:
    w = world(teach, obj("CounterTop_0", (1, 1)), obj("Cup_0", (1, 1), ("CounterTop_0",)), obj("SinkBasin_0", (0, 1)), obj("Faucet_0", (0, 1.2)),
              obj("HousePlant_0", (3, 3)))
    steps, _ = plan(teach, w, "HousePlant isFilledWithLiquid")
    assert steps[-1] == "PourToFillable Cup_0 HousePlant_0"


def test_empty_a_full_mug(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Mug_0", parents=("CounterTop_0",), isFilledWithLiquid=True, simbotIsFilledWithWater=True),
              obj("SinkBasin_0"))
    steps, _ = plan(teach, w, "Mug isEmptied")
    assert steps[-1].startswith("PourTo")


def test_pick_up_and_place(teach) -> None:
    w = world(teach, *KITCHEN_CORNER, obj("Plate_0", (3, 3), ("CounterTop_0",)))
    steps, _ = plan(teach, w, "Apple parentReceptacles Plate")
    assert steps[-2:] == ["Goto Apple_0 Plate_0", "Place Apple_0 Plate_0"]
    steps, _ = plan(teach, w, "Apple isPickedUp")
    assert steps == ["Goto start Apple_0", "Pickup Apple_0"]


def test_clear_a_receptacle(teach) -> None:
    w = world(teach, obj("CounterTop_0", (1, 1)), obj("SinkBasin_0", (0, 1)), obj("Plate_0", (0, 1), ("SinkBasin_0",)))
    steps, _ = plan(teach, w, "SinkBasin_0 isClear")
    assert steps[-1].startswith("Place Plate_0 ") and not steps[-1].endswith("SinkBasin_0")


def test_goal_with_no_plan_is_reported(teach) -> None:
    w = world(teach, obj("CounterTop_0"), obj("Mug_0", parents=("CounterTop_0",)), obj("Toaster_0", parents=("CounterTop_0",)))
    result, _ = plan_subgoals(teach, w, parse_subgoal("Mug parentReceptacles Toaster"))
    assert result.status == "unsolvable"
    assert not result.plan


def test_pruning_keeps_what_the_plan_needs(teach) -> None:
    w = world(teach, *KITCHEN_CORNER)
    pruned, _ = plan(teach, w, "Mug isFilledWithCoffee")
    full, _ = plan(teach, w, "Mug isFilledWithCoffee", prune=False)
    assert {a for s in pruned for a in s.split()[1:]} <= {"start"} | {i["id"] for i in KITCHEN_CORNER}
    assert len(full) > 0


@pytest.mark.parametrize("planner", ["fast-downward-opt"])
def test_optimal_planner_is_no_worse(teach, planner: str) -> None:
    w = world(teach, *KITCHEN_CORNER)
    _, fast = plan(teach, w, "Mug isClean")
    _, best = plan(teach, w, "Mug isClean", planner=planner)
    assert best.cost <= fast.cost


def test_unified_planning_engine_through_the_bridge(teach) -> None:
    steps, result = plan(teach, world(teach, *KITCHEN_CORNER), "Mug isClean", planner="up-fast-downward")
    assert result.planner == "up-fast-downward"
    assert "Place Mug_0 SinkBasin_0" in steps


def test_compiled_problem_converts_to_unified_planning(teach) -> None:
    from danli_plan.compiler import compile_problem

    compiled = compile_problem(teach, world(teach, *KITCHEN_CORNER), parse_subgoal("Mug isClean"))
    problem = compiled.to_unified_planning()
    assert {o.name for o in problem.all_objects} == set(compiled.problem.objects)
