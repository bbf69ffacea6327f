"""Joint planning in the agent (danli_plan.agent.joint_planning): the decision and its fallback are traced,
joint plans achieve every subgoal in the true world and validate on generated scenes, what a joint plan
achieves early counts for the later subgoals, and a subgoal that refers back to an earlier one ends the joint
problem (coreference binds it only once the earlier one is done)."""

from __future__ import annotations

from typing import Any

import pytest

from danli_plan.agent.coreference import Coreference
from danli_plan.agent.environments import FRAME_SIZE
from danli_plan.agent.executor import AgentConfig, EpisodeRun, Executor
from danli_plan.agent.joint_planning import JointConfig, JointPlan, claimed, joint_horizon
from danli_plan.agent.navigator import Navigator
from danli_plan.agent.pap import ProcedurePlanner
from danli_plan.agent.perception import OraclePerception
from danli_plan.agent.plan_source import DanliPlanner
from danli_plan.plan import PlanStep, parse_plan
from danli_plan.planning import plan_subgoals
from danli_plan.sim import generate_scene
from danli_plan.sim.simulator import Simulator
from danli_plan.subgoal import Subgoal
from danli_plan.validate import validate_plan
from tests.helpers.sim_worlds import kitchen_scene

TWO_DISHES = (Subgoal("Mug", "isClean"), Subgoal("Plate", "isClean"))


JOINT = AgentConfig(joint=JointConfig(enabled=True))


def _run(teach, subgoals: tuple[Subgoal, ...], config: AgentConfig = JOINT, planner: Any = None) -> tuple[EpisodeRun, Simulator]:
    sim = Simulator(kitchen_scene(), frame_size=FRAME_SIZE)
    executor = Executor(sim, teach, planner or DanliPlanner(teach), OraclePerception(), Navigator(teach.ontology), config)
    return executor.run(subgoals), sim


def _events(run: EpisodeRun, kind: str) -> list[dict[str, Any]]:
    return [e for e in run.trace.events if e["event"] == kind]


def test_the_remaining_subgoals_are_planned_together_and_all_achieved(teach) -> None:
    run, sim = _run(teach, TWO_DISHES)
    assert _events(run, "joint")[0]["scope"] == "joint"
    assert [o.achieved for o in run.outcomes] == [True, True]
    truth = sim.world().by_id
    assert not truth["Mug_0"].state("isDirty") and not truth["Plate_0"].state("isDirty")
    assert run.outcomes[1].plans == 0, "the plate was cleaned by the rest of the joint plan, without a plan of its own"


def test_a_budget_too_small_falls_back_to_per_subgoal_planning_and_says_so(teach) -> None:
    run, _ = _run(teach, TWO_DISHES, AgentConfig(joint=JointConfig(enabled=True, budget_s=1e-4)))
    joint = _events(run, "joint")
    assert joint and all(e["scope"] == "per-subgoal" and "planning the subgoal alone" in e["reason"] for e in joint)
    assert [o.achieved for o in run.outcomes] == [True, True]
    assert not any(e["joint"] for e in _events(run, "plan"))


def test_without_the_fallback_a_failed_joint_plan_is_a_failed_plan(teach) -> None:
    run, _ = _run(teach, TWO_DISHES, AgentConfig(joint=JointConfig(enabled=True, budget_s=1e-4, fallback=False)))
    assert "no fallback" in _events(run, "joint")[0]["reason"]
    assert not run.outcomes[0].achieved and run.outcomes[0].category == "no plan"
    assert run.outcomes[1].achieved, "the last subgoal is planned alone"


def test_by_default_each_subgoal_is_planned_alone(teach) -> None:
    run, _ = _run(teach, TWO_DISHES, AgentConfig())
    assert not _events(run, "joint") and not any(e["joint"] for e in _events(run, "plan"))
    assert [o.achieved for o in run.outcomes] == [True, True] and run.outcomes[1].plans >= 1


def test_a_plan_source_without_joint_plans_is_planned_per_subgoal(teach) -> None:
    run, _ = _run(teach, TWO_DISHES, planner=ProcedurePlanner(teach))
    assert "one subgoal at a time" in _events(run, "joint")[0]["reason"]


def test_a_subgoal_that_refers_back_ends_the_joint_problem(teach) -> None:
    classes = Coreference(teach).classes
    cook, clean = Subgoal("PotatoSliced", "isCooked"), Subgoal("Bowl", "isClean")
    serve = Subgoal("PotatoSliced", "parentReceptacles", "Bowl")
    assert joint_horizon((cook, clean, serve), (), classes) == (cook, clean)
    assert joint_horizon((clean, Subgoal("Mug", "isClean")), (), classes) == (clean, Subgoal("Mug", "isClean"))
    assert joint_horizon((serve, serve), (), classes) == (serve,), "all in one bowl: the second follows the first's"
    assert joint_horizon((cook, clean, Subgoal("Mug", "isClean")), (), classes, horizon=2) == (cook, clean)
    assert joint_horizon((clean, serve), (cook,), classes) == (clean,), "an earlier subgoal done before counts too"


def test_a_class_subgoal_claims_one_of_the_instances_it_achieved() -> None:
    two = frozenset({"PotatoSliced_1", "PotatoSliced_2"})
    assert claimed(Subgoal("PotatoSliced", "isCooked"), two) == frozenset({"PotatoSliced_1"})
    assert claimed(Subgoal("Bread_0", "isSliced"), two) == two
    plan = JointPlan((Subgoal("PotatoSliced", "isCooked"),) * 3, (PlanStep("Pickup", ("Mug_0",)),), (frozenset(),) * 3)
    rest = plan.after(frozenset({"PotatoSliced_1"}), [])
    assert rest.subgoals == plan.subgoals[1:] and rest.steps == () and rest.baseline() == frozenset({"PotatoSliced_1"})


@pytest.mark.parametrize("seed", [1, 4, 7])
def test_joint_plans_validate_on_generated_scenes(teach, seed: int) -> None:
    world = generate_scene(seed).world
    classes = {i.class_name for i in world.instances}
    wanted = [s for s in (Subgoal("Mug", "isClean"), Subgoal("Bowl", "isClean"), Subgoal("Apple", "isPickedUp"),
                          Subgoal("Pan", "isClean"), Subgoal("Plate", "isClean"), Subgoal("Potato", "isCooked")) if s.patient in classes]
    assert len(wanted) >= 2
    result, compiled = plan_subgoals(teach, world, wanted[:3])
    assert result.solved
    pddl = {ident: name for name, ident in compiled.names.items()}
    steps = parse_plan("\n".join(f"({s.action} {' '.join(pddl[a] for a in s.args)})" for s in result.plan), "<joint plan>")
    verdict = validate_plan(teach.pddl, compiled.problem, steps)
    assert verdict.valid, verdict.reason
    assert len(compiled.subgoals) == len(wanted[:3])
