"""End-to-end: the `danli` command as a user runs it (a real process, real files, exit statuses)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.helpers.command import ROOT, danli


def test_plan_prints_a_validated_plan(corner: Path) -> None:
    run = danli("plan", str(corner), "--goal", "Mug isFilledWithCoffee")
    assert run.returncode == 0, run.stderr
    assert "13 steps, cost 171 (fast-downward)" in run.stdout
    assert "ToggleOn CoffeeMachine_0" in run.stdout
    assert "kept 6 of 7 instances" in run.stdout


def test_plan_json_explain_and_write_pddl(corner: Path, tmp_path: Path) -> None:
    out = tmp_path / "pddl"
    run = danli("plan", str(corner), "--goal", "(Mug, isClean)", "--json", "--write-pddl", str(out))
    assert run.returncode == 0, run.stderr
    data = json.loads(run.stdout)
    assert data["status"] == "solved" and data["plan"][0].startswith("(Goto start")
    assert set(data["explanation"]["pruned"]) == {"Apple_0", "CoffeeMachine_0"}
    assert sorted(p.name for p in out.iterdir()) == ["domain.pddl", "plan.txt", "problem.pddl"]
    check = danli("validate", str(out / "plan.txt"), "--domain", str(out / "domain.pddl"), "--problem", str(out / "problem.pddl"))
    assert check.returncode == 0 and "valid" in check.stdout
    replan = danli("plan", "--domain", str(out / "domain.pddl"), "--problem", str(out / "problem.pddl"), "--planner", "fast-downward-opt")
    assert replan.returncode == 0, replan.stderr


def test_explain_lists_decisions(corner: Path) -> None:
    run = danli("plan", str(corner), "--goal", "Mug isClean", "--explain", "--no-prune")
    assert run.returncode == 0
    assert "kept 7 of 7 instances" in run.stdout and "pruning is off" in run.stdout


def test_validate_reports_the_failing_step(corner: Path, tmp_path: Path) -> None:
    plan = tmp_path / "plan.txt"
    plan.write_text("(Goto start Mug_0)\n(Pickup Mug_0)\n")
    run = danli("validate", str(plan), str(corner), "--goal", "Mug isClean")
    assert run.returncode == 1
    assert "step 2 (Pickup Mug_0): precondition (not (isblocked mug_0)) does not hold" in run.stdout


@pytest.mark.parametrize("args, message", [
    (["--goal", "Mug isFilledWithCofee"], "unknown predicate `isFilledWithCofee`"),
    (["--goal", "Mugg isClean"], "(did you mean `Mug`?)"),
    (["--goal", "Mug isClean Sink"], "`isClean` takes no destination"),
    (["--goal", "Mug parentReceptacles"], "`parentReceptacles` needs a destination"),
    (["--goal", "Mug isClean", "--planner", "fast-downwrd"], "unknown planner `fast-downwrd` (did you mean `fast-downward`?)"),
    (["--goal", "Mug isClean", "--timeout", "0"], "--timeout: expected a positive number"),
])
def test_bad_input_is_one_line_and_exit_2(corner: Path, args: list[str], message: str) -> None:
    run = danli("plan", str(corner), *args)
    assert run.returncode == 2
    assert message in run.stderr
    assert run.stderr.count("\n") == 1 and "Traceback" not in run.stderr


def test_malformed_world_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text("{ not json")
    run = danli("plan", str(bad), "--goal", "Mug isClean")
    assert run.returncode == 2 and "bad.json:1:3: malformed JSON" in run.stderr


def test_no_plan_exits_1_with_explanation(tmp_path: Path) -> None:
    world = tmp_path / "w.json"
    world.write_text(json.dumps({"schema_version": 1, "instances": [
        {"id": "CounterTop_0", "class": "CounterTop"}, {"id": "Mug_0", "class": "Mug", "parents": ["CounterTop_0"]},
        {"id": "Toaster_0", "class": "Toaster", "parents": ["CounterTop_0"]}]}))
    run = danli("plan", str(world), "--goal", "Mug parentReceptacles Toaster")
    assert run.returncode == 1
    assert "no plan (unsolvable" in run.stdout and "kept" in run.stdout


def test_planners_lists_installed_engines() -> None:
    run = danli("planners", "--json")
    assert run.returncode == 0
    rows = {r["name"]: r for r in json.loads(run.stdout)}
    assert rows["fast-downward"]["installed"] and "CONDITIONAL_EFFECTS" in rows["fast-downward"]["features"]


def test_help_explains_every_command() -> None:
    for command in ("plan", "validate", "planners", "demo", "compare", "domain", "sim", "run", "eval", "recovery",
                    "teach", "train", "predict-subgoals", "eval-subgoals"):
        run = danli(command, "--help")
        assert run.returncode == 0 and len(run.stdout) > 200



def test_demo_plans_every_task() -> None:
    run = danli("demo", "--brief")
    assert run.returncode == 0, run.stdout + run.stderr
    lines = run.stdout.splitlines()
    assert len(lines) == 10 and all("steps, cost" in line for line in lines[:8])
    assert "kept" in lines[0] and "of 120 instances" in lines[0]
    assert lines[8].startswith("the agent in the simulator: episode unseen_0003 (Coffee")
    assert lines[9].startswith("  success: ") and "goal conditions met" in lines[9]


def test_time_out_is_one_line_and_exit_1() -> None:
    run = danli("plan", str(ROOT / "examples" / "kitchen.json"), "--goal", "Sandwich parentReceptacles DiningTable", "--no-prune", "--timeout", "0.5")
    assert run.returncode == 1
    assert "no plan (timeout, fast-downward)" in run.stdout and "Traceback" not in run.stderr


LEGACY_DOMAIN = """(define (domain legacy) (:requirements :typing)
 (:types receptacle pickupable - object mug - pickupable mug - receptacle)
 (:predicates (holding ?m - mug))
 (:action take :parameters (?m - mug) :precondition (and) :effect (holding ?m)))"""


def test_pddl_only_fast_downward_accepts_is_refused_with_the_fix(tmp_path: Path) -> None:
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(LEGACY_DOMAIN)
    problem.write_text("(define (problem p) (:domain legacy) (:objects m - mug) (:init (isClean m)) (:goal (holding m)))")
    run = danli("plan", "--domain", str(domain), "--problem", str(problem))
    assert run.returncode == 2
    assert "type `mug` has two parents, `pickupable` and `receptacle`" in run.stderr
    assert "rewrite: keep `mug - pickupable` and declare a static predicate `(isReceptacle ?x - mug)`" in run.stderr
    domain.write_text(LEGACY_DOMAIN.replace(" mug - receptacle", ""))
    run = danli("plan", "--domain", str(domain), "--problem", str(problem))
    assert run.returncode == 2
    assert "problem.pddl:1:65: undeclared predicate `isclean` (declare it in the domain's `:predicates`" in run.stderr


def test_domain_commands(tmp_path: Path) -> None:
    assert danli("domain", "new", "tidy", "--dir", str(tmp_path)).returncode == 0
    check = danli("domain", "check", str(tmp_path / "tidy"), "--no-planners")
    assert check.returncode == 0 and "0 error(s), 0 warning(s)" in check.stdout
    plan = danli("plan", str(tmp_path / "tidy" / "examples" / "example.json"), "--goal", "Book parentReceptacles Shelf")
    assert plan.returncode == 0, plan.stderr
    show = danli("domain", "show", "teach", "--json")
    data = json.loads(show.stdout)
    assert data["types"]["subtypes"][0]["type"] == "pose"
    assert {a["name"] for a in data["actions"]} >= {"Goto", "Search", "Slice", "PourToSink"}
    assert "cost (distance ?from ?to)" in danli("domain", "show", "teach").stdout
