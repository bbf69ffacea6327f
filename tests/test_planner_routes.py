"""Every installed planner plans a household problem on its declared route; disagreements are flagged; the route
shows in `danli planners`; unknown options of an engine are one line listing the known ones."""

from __future__ import annotations

import importlib.util
import json
import os
import tempfile

import pytest

from danli_plan.comparison.problems import load_tasks
from danli_plan.comparison.report import DISAGREEMENT, failure_lines, summarize
from danli_plan.comparison.runner import run_comparison
from danli_plan.errors import PlannerError
from danli_plan.planners import get_planner, planner_infos
from danli_plan.planners.features import Feature, RouteKind, ground_route
from danli_plan.planners.up_bridge import engine_log_tail, failure_status
from danli_plan.planning import plan_subgoals
from danli_plan.sandbox import FailureKind
from danli_plan.subgoal import parse_subgoal
from tests.helpers.command import danli
from tests.helpers.worlds import KITCHEN_CORNER, PLATE_IN_THE_SINK, world

ENGINES = ["up-fast-downward", "symk", "symk-opt", "enhsp", "pyperplan", "lpg", "tamer", "aries"]


@pytest.mark.parametrize("name", ENGINES)
def test_each_installed_engine_plans_a_household_problem(teach, name: str) -> None:
    info = planner_infos()[name]
    if importlib.util.find_spec(info.module) is None:
        pytest.skip(f"{name} is not installed (pip install {info.package})")
    planner = get_planner(name)
    result, _ = plan_subgoals(teach, world(teach, *KITCHEN_CORNER), parse_subgoal("Mug isClean"), planner, timeout_s=60)
    assert result.solved, result.message  # solve_task validated the plan against the lifted problem
    assert result.details["ground_s"] > 0 and len(result.plan) >= 4


def _installed(name: str) -> None:
    info = planner_infos()[name]
    if importlib.util.find_spec(info.module) is None:
        pytest.skip(f"{name} is not installed (pip install {info.package})")


@pytest.mark.parametrize("name", ["symk-opt", "up-fast-downward@fast_downward_search_config=astar(hmax())"])
def test_an_optimal_engine_on_the_ground_route_finds_the_lifted_optimum(teach, name: str) -> None:
    _installed(name.split("@")[0])
    corner = world(teach, *KITCHEN_CORNER)
    lifted, _ = plan_subgoals(teach, corner, parse_subgoal("Mug isFilledWithCoffee"), "fast-downward-opt", timeout_s=60)
    ground, _ = plan_subgoals(teach, corner, parse_subgoal("Mug isFilledWithCoffee"), name, timeout_s=60)
    assert lifted.solved and ground.solved, ground.message
    assert ground.cost == lifted.cost


def test_symk_plans_without_the_costs_and_says_so(teach) -> None:
    _installed("symk")
    planner = get_planner("symk")
    assert planner.route().compiled == (Feature.ACTION_COSTS,)
    assert get_planner("symk-opt").route().compiled == ()
    corner = world(teach, *KITCHEN_CORNER)
    result, _ = plan_subgoals(teach, corner, parse_subgoal("Mug isFilledWithCoffee"), planner, timeout_s=60)
    optimum, _ = plan_subgoals(teach, corner, parse_subgoal("Mug isFilledWithCoffee"), "fast-downward-opt", timeout_s=60)
    assert result.solved, result.message  # validated against the lifted problem, costs and all
    assert result.cost >= optimum.cost


def test_a_costs_option_other_than_keep_or_drop_is_refused() -> None:
    with pytest.raises(PlannerError, match=r"planner `symk`: unknown costs `cheap`; known: keep, drop"):
        get_planner("symk@costs=cheap")


@pytest.mark.parametrize(("name", "timeout_s"), [("aries", 60.0), ("symk-opt", 0.5)])
def test_an_engine_leaves_no_file_in_the_temporary_folder(teach, tmp_path, monkeypatch, name: str, timeout_s: float) -> None:
    _installed(name)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # up-aries wrote its server's log as /tmp/aries-PORT.*
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    (tmp_path / "work").mkdir()
    monkeypatch.chdir(tmp_path / "work")  # a killed SymK left its output.sas in the current folder
    plan_subgoals(teach, world(teach, *KITCHEN_CORNER), parse_subgoal("Mug isClean"), name, timeout_s=timeout_s)
    assert os.listdir(tmp_path) == ["work"] and os.listdir(tmp_path / "work") == []


def test_the_route_follows_the_declaration() -> None:
    assert ground_route(frozenset(Feature)).compiled == ()
    assert ground_route(frozenset({Feature.NEGATIVE_CONDITIONS})).compiled == (Feature.CONDITIONAL_EFFECTS, Feature.ACTION_COSTS)
    assert get_planner("fast-downward").route().kind is RouteKind.SAS
    assert get_planner("up-fast-downward@route=lifted").route().kind is RouteKind.LIFTED_UP


def test_danli_planners_prints_declaration_and_route() -> None:
    run = danli("planners", "--json")
    assert run.returncode == 0
    rows = {r["name"]: r for r in json.loads(run.stdout)}
    assert rows["fast-downward"]["route"] == "ground by danli, as SAS+ with conditional effects"
    assert rows["up-fast-downward"]["route"] == "ground by danli, nothing to compile"
    if rows["pyperplan"]["installed"]:
        assert rows["pyperplan"]["declares"] == []
        assert rows["pyperplan"]["route"] == ("ground by danli, conditional effects compiled, negative conditions compiled, "
                                              "action costs dropped by danli")
    text = danli("planners").stdout
    assert "route: ground by danli, as SAS+ with conditional effects" in text


def test_enhsp_runs_its_complete_search_where_its_pruned_search_claims_unsolvable(teach) -> None:
    _installed("enhsp")
    sink = world(teach, *PLATE_IN_THE_SINK)
    result, _ = plan_subgoals(teach, sink, parse_subgoal("Kettle isFilledWithLiquid"), "enhsp", timeout_s=60)
    assert result.solved, result.message  # validated against the lifted problem
    assert "enhsp with -planner sat-hmrphj claimed unsolvable_proven, so its complete search (-planner sat-hmrp) ran" in result.message
    assert ("Pickup", ("Plate_0",)) in [(s.action, s.args) for s in result.plan]  # the shape: the plate leaves the sink first


def test_options_that_set_the_search_leave_out_the_complete_one() -> None:
    assert get_planner("enhsp").complete_params == {"params": "-planner sat-hmrp"}
    assert get_planner("enhsp@params=-planner sat-hadd").complete_params is None
    assert get_planner("pyperplan").complete_params is None


def test_a_failure_keeps_the_end_of_the_engines_own_log(tmp_path) -> None:
    assert engine_log_tail(str(tmp_path)) == ""
    (tmp_path / "aries-4711.x1").write_text("Solving with depth 1\nmemory allocation of 8589934592 bytes failed\n")
    tail = engine_log_tail(str(tmp_path))
    assert tail == "; its log ends: Solving with depth 1 memory allocation of 8589934592 bytes failed"
    assert failure_status(FailureKind.RAISED, tail) == "memout"  # aries' client saw only a closed socket
    assert failure_status(FailureKind.RAISED, "; its log ends: Solving with depth 1") == "error"


def test_an_unknown_engine_option_lists_the_known_ones() -> None:
    with pytest.raises(PlannerError, match=r"planner `enhsp`: unknown option `param` \(did you mean `params`\?\); known: costs, params, route"):
        get_planner("enhsp@param=-h hadd")


def test_a_claim_of_unsolvable_against_a_plan_is_a_disagreement(tmp_path, corner) -> None:
    tasks, _ = load_tasks([str(corner)], ["Mug isClean"])
    planners = ["fast-downward", "tests.helpers.planners:UnsolvablePlanner", "tests.helpers.planners:GarbagePlanner"]
    records = run_comparison(tasks, planners, tmp_path / "out", progress=False)
    rows = {r["planner"]: r for r in summarize(records, planners)}
    assert rows["tests.helpers.planners:UnsolvablePlanner"]["failures"] == f"1 {DISAGREEMENT}"
    assert rows["tests.helpers.planners:GarbagePlanner"]["failures"] == "1 error"
    lines = failure_lines(records, planners)
    assert any("disagreement: claims unsolvable, but fast-downward solved it" in line for line in lines)
    assert any("returned a plan that does not fit the problem" in line or "invalid plan" in line for line in lines)
