"""The in-process A* (danli_plan.planners.ground_search) and the default planner built on it: its plans validate,
reach the goal and cost what Fast Downward's optimal A* finds; an exhausted task is unsolvable; a search that
runs out of expansions hands the task to Fast Downward, whose plan validates too."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from danli_plan.compiler import compile_problem
from danli_plan.errors import PlannerError
from danli_plan.pddl.grounder import Grounder, GroundTask
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.pddl.syntax import Problem
from danli_plan.plan import parse_plan
from danli_plan.planners import fd_planner
from danli_plan.planners.ground_search import GroundSearch, SearchEnd
from danli_plan.planners.registry import get_planner
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.validate import validate_plan
from danli_plan.world_io import load_world_and_domain

KITCHEN = Path(__file__).resolve().parent.parent / "examples" / "kitchen.json"
SUBGOALS = ("Mug isPickedUp", "Plate isClean", "Mug simbotIsFilledWithCoffee", "Apple parentReceptacles Plate",
            "Bread isSliced", "Potato isCooked", "Pot isFilledWithLiquid", "Fork parentReceptacles Tables",
            "Potato parentReceptacles Fridge", "SinkBasin_0 isClear", "Cup isFilledWithLiquid")
DOMAIN, WORLD = load_world_and_domain(KITCHEN)

LOCKED = """
(define (domain locked)
  (:requirements :strips :negative-preconditions :conditional-effects)
  (:predicates (at-a) (at-b) (key) (spare) (door-open))
  (:action walk :parameters () :precondition (at-a) :effect (and (not (at-a)) (at-b) (when (not (spare)) (not (key)))))
  (:action open :parameters () :precondition (and (at-b) (key)) :effect (door-open)))
"""
"""Walking to the door loses the key unless there is a spare: reachable when relaxed, unsolvable without the spare."""


def _ground(texts: list[str]) -> tuple[Problem, GroundTask]:
    subgoals = [s for text in texts for s in parse_subgoal(text)]
    problem = compile_problem(DOMAIN, WORLD, subgoals).problem
    return problem, Grounder(DOMAIN.pddl, problem).ground()


@pytest.mark.parametrize("text", SUBGOALS)
def test_each_subgoal_is_solved_optimally_in_a_few_expansions(text: str) -> None:
    problem, task = _ground([text])
    found = GroundSearch(task).run(max_expansions=1_000)
    optimal, _ = plan_subgoals(DOMAIN, WORLD, parse_subgoal(text), "fast-downward-opt")
    assert found.end is SearchEnd.SOLVED and optimal.solved
    verdict = validate_plan(DOMAIN.pddl, problem, parse_plan("\n".join(f"({step})" for step in found.plan), "<search>"))
    assert verdict.valid and verdict.cost == found.cost == optimal.cost


@settings(max_examples=8, deadline=None, derandomize=True)
@given(texts=st.lists(st.sampled_from(SUBGOALS), min_size=2, max_size=2, unique=True))
def test_a_finished_search_agrees_with_fast_downwards_optimal_one(texts: list[str]) -> None:
    """Pairs of subgoals: some need 100,000 expansions (over a minute in Python); those the bound stops are
    Fast Downward's in the default planner, so only a search that finished is compared."""
    problem, task = _ground(texts)
    found = GroundSearch(task).run(max_expansions=20_000)
    assume(found.end is not SearchEnd.GAVE_UP)
    optimal, _ = plan_subgoals(DOMAIN, WORLD, [s for text in texts for s in parse_subgoal(text)], "fast-downward-opt")
    assert (found.end is SearchEnd.SOLVED) == optimal.solved
    if optimal.solved:
        verdict = validate_plan(DOMAIN.pddl, problem, parse_plan("\n".join(f"({step})" for step in found.plan), "<search>"))
        assert verdict.valid and verdict.cost == found.cost == optimal.cost


def test_a_task_without_a_plan_is_exhausted_as_unsolvable() -> None:
    domain = parse_domain(LOCKED, "<locked>")
    problem = parse_problem("(define (problem p) (:domain locked) (:init (at-a) (key)) (:goal (door-open)))", domain, "<p>")
    assert GroundSearch(Grounder(domain, problem).ground()).run().end is SearchEnd.UNSOLVABLE
    spare = parse_problem("(define (problem p) (:domain locked) (:init (at-a) (key) (spare)) (:goal (door-open)))", domain, "<p>")
    found = GroundSearch(Grounder(domain, spare).ground()).run()
    assert found.end is SearchEnd.SOLVED and found.plan == ("walk", "open")


@pytest.mark.parametrize("text", ["Potato isCooked", "Mug simbotIsFilledWithCoffee"])
def test_the_defaults_fast_downward_part_plans_no_dearer_than_lama_first(text: str) -> None:
    subgoals = parse_subgoal(text)
    anytime, _ = plan_subgoals(DOMAIN, WORLD, subgoals, get_planner("fast-downward@inline_s=0"))
    first, _ = plan_subgoals(DOMAIN, WORLD, subgoals, "fast-downward-first")
    assert anytime.solved and first.solved and anytime.cost is not None and first.cost is not None
    assert anytime.cost <= first.cost


def test_a_search_out_of_expansions_gives_up() -> None:
    _, task = _ground(["Potato isCooked"])
    assert GroundSearch(task).run(max_expansions=1).end is SearchEnd.GAVE_UP


def test_the_default_plans_small_problems_here_and_hands_the_rest_to_fast_downward(monkeypatch: pytest.MonkeyPatch) -> None:
    subgoals = parse_subgoal("Plate isClean")
    here, _ = plan_subgoals(DOMAIN, WORLD, subgoals, get_planner("fast-downward"))
    assert here.solved and here.message.startswith("optimal: A* h^max in this process")
    with_fd, _ = plan_subgoals(DOMAIN, WORLD, subgoals, get_planner("fast-downward@inline_s=0"))
    assert with_fd.solved and "in this process" not in with_fd.message
    assert here.cost is not None and with_fd.cost is not None and here.cost <= with_fd.cost
    monkeypatch.setattr(fd_planner, "INLINE_ACTIONS", 0)
    handed, _ = plan_subgoals(DOMAIN, WORLD, subgoals, get_planner("fast-downward"))
    assert handed.solved and "in this process" not in handed.message


def test_a_bad_inline_budget_is_named_in_the_error() -> None:
    with pytest.raises(PlannerError, match=r"option `inline_s` expects seconds .* found `soon`"):
        get_planner("fast-downward@inline_s=soon")


def test_the_anytime_phases_time_is_an_option_of_the_default_only() -> None:
    planner = get_planner("fast-downward@phase_s=0.01")
    assert isinstance(planner, fd_planner.FastDownwardPlanner) and "max_time=0.01)" in planner.search
    solved, _ = plan_subgoals(DOMAIN, WORLD, parse_subgoal("Plate isClean"), get_planner("fast-downward@phase_s=0.01@inline_s=0"))
    assert solved.solved
    with pytest.raises(PlannerError, match=r"option `phase_s` expects seconds .* found `later`"):
        get_planner("fast-downward@phase_s=later")
    with pytest.raises(PlannerError, match=r"unknown option `phase_s`"):
        get_planner("fast-downward-first@phase_s=0.01")
