"""The custom-planner example (examples/planners/bfs_planner.py, docs/adding-a-planner.md): it loads by
`package.module:Class`, plans optimally, honours its time-out, and works from the command line."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from danli_plan.domain import DomainSpec
from danli_plan.planners import Planner, get_planner
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from examples.planners.bfs_planner import UniformCostPlanner
from tests.helpers.worlds import KITCHEN_CORNER, world

ROOT = Path(__file__).resolve().parent.parent
SPEC = "examples.planners.bfs_planner:UniformCostPlanner"


def test_loads_by_spec() -> None:
    planner = get_planner(SPEC)
    assert isinstance(planner, UniformCostPlanner) and isinstance(planner, Planner)
    assert planner.name == "uniform-cost"


@pytest.mark.parametrize("goal", ["Mug isClean", "Mug isFilledWithCoffee"])
@pytest.mark.parametrize("planner", [SPEC, UniformCostPlanner()], ids=["spec", "instance"])
def test_plans_optimally(teach: DomainSpec, goal: str, planner: str | Planner) -> None:
    w = world(teach, *KITCHEN_CORNER)
    result, _ = plan_subgoals(teach, w, parse_subgoal(goal), planner=planner)
    assert result.solved, result.message
    assert result.planner == "uniform-cost" and result.plan
    optimal, _ = plan_subgoals(teach, w, parse_subgoal(goal), planner="fast-downward-opt")
    assert optimal.solved, optimal.message
    assert result.cost == optimal.cost


def test_tiny_timeout(teach: DomainSpec) -> None:
    w = world(teach, *KITCHEN_CORNER)
    result, _ = plan_subgoals(teach, w, parse_subgoal("Mug isFilledWithCoffee"), planner=UniformCostPlanner(), timeout_s=1e-6)
    assert result.status == "timeout", result.message
    assert not result.plan and "uniform-cost" in result.message


def test_command_line(corner: Path) -> None:
    path = corner
    script = Path(sys.executable).parent / "danli"
    command = [str(script)] if script.exists() else [sys.executable, "-m", "cli.main"]
    run = subprocess.run([*command, "plan", str(path), "--goal", "Mug isClean", "--planner", SPEC, "--json"],
                         check=False, capture_output=True, text=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    assert run.returncode == 0, run.stderr
    data = json.loads(run.stdout)
    assert data["status"] == "solved" and data["planner"] == "uniform-cost"
    assert data["plan"][0].startswith("(Goto start")
