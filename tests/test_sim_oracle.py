"""Plans of the PDDL domain execute in the simulator, and the goals they plan for hold afterwards."""

from __future__ import annotations

from dataclasses import replace

import pytest

from danli_plan.domain import load_domain
from danli_plan.plan import PlanStep
from danli_plan.planning import plan_subgoals
from danli_plan.sim import Simulator, generate_scene
from danli_plan.sim.oracle import execute_plan, step_actions
from danli_plan.subgoal import parse_subgoal


@pytest.mark.parametrize("seed, goal, holds", [
    (1, "Mug isFilledWithCoffee",
     lambda w: any(i.class_name == "Mug" and i.state("simbotIsFilledWithCoffee") and not i.state("isDirty") for i in w.instances)),
    (1, "2 BreadSliced isCooked", lambda w: sum(i.class_name == "BreadSliced" and i.state("isCooked") for i in w.instances) >= 2),
    (1, "Potato simbotIsBoiled", lambda w: any(i.class_name == "Potato" and i.state("simbotIsBoiled") for i in w.instances)),
    (3, "HousePlant isFilledWithLiquid", lambda w: all(i.state("isFilledWithLiquid") for i in w.instances if i.class_name == "HousePlant")),
    (4, "Lettuce isSliced", lambda w: any(i.class_name == "LettuceSliced" for i in w.instances)),
])
def test_a_plan_for_the_true_world_executes_and_reaches_its_goal(seed: int, goal: str, holds) -> None:
    domain = load_domain("teach")
    sim = Simulator(generate_scene(seed), frame_size=None)
    world = sim.world()
    known = replace(world, instances=tuple(replace(i, observed=True) for i in world.instances))
    result, _ = plan_subgoals(domain, known, parse_subgoal(goal))
    assert result.solved, result.message
    before = sim.world()
    execution = execute_plan(sim, result.plan)
    assert execution.success, (execution.failed_step, execution.reason)
    assert holds(sim.world()) and sim.world() != before


def test_steps_that_cannot_be_done_have_no_actions() -> None:
    sim = Simulator(generate_scene(0), frame_size=None)
    assert step_actions(sim, PlanStep("Search", ("start", "Mug_dummy"))) is None
    assert step_actions(sim, PlanStep("Dance", ("Mug_0",))) is None
    assert step_actions(sim, PlanStep("Pickup", ("Mug_0",))) is not None
