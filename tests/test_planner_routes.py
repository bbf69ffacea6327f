"""Every installed planner plans a household problem on its declared route; disagreements are flagged; the route
shows in `danli planners`; unknown options of an engine are one line listing the known ones."""

from __future__ import annotations

import importlib.util
import json

import pytest

from danli_plan.comparison.problems import load_tasks
from danli_plan.comparison.report import DISAGREEMENT, failure_lines, summarize
from danli_plan.comparison.runner import run_comparison
from danli_plan.errors import PlannerError
from danli_plan.planners import get_planner, planner_infos
from danli_plan.planners.features import Feature, RouteKind, ground_route
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from tests.helpers.command import danli
from tests.helpers.worlds import KITCHEN_CORNER, world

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


def test_an_unknown_engine_option_lists_the_known_ones() -> None:
    with pytest.raises(PlannerError, match=r"planner `enhsp`: unknown option `param` \(did you mean `params`\?\); known: params, route"):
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
