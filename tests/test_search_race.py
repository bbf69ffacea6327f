"""The race of the in-process A* against Fast Downward (danli_plan.planners.fd_planner): a search resumed after
giving up finds the plan of one uninterrupted run; whichever side answers first gives a plan that validates, and
the other side is stopped; a head start of the whole budget is the A* alone, without a race."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from danli_plan.compiler import compile_problem
from danli_plan.pddl.grounder import STATIC_GROUNDINGS, Grounder
from danli_plan.pddl.syntax import Problem
from danli_plan.planners import fd_planner
from danli_plan.planners.fast_downward import RunningSearch, start_search
from danli_plan.planners.ground_search import GroundSearch, SearchEnd
from danli_plan.planners.registry import get_planner
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import parse_subgoal
from danli_plan.world_io import load_world_and_domain

KITCHEN = Path(__file__).resolve().parent.parent / "examples" / "kitchen.json"
DOMAIN, WORLD = load_world_and_domain(KITCHEN)
SLOW = "Pot isFilledWithLiquid"
"""A subgoal the in-process A* solves optimally in some 250 expansions."""


class Idle:
    """A rival that never ends: records whether it was cancelled."""

    def __init__(self, sas: str) -> None:
        self.sas = sas
        self.cancelled = False

    def ended(self) -> bool:
        return False

    def cancel(self) -> None:
        self.cancelled = True


def _problem(text: str) -> Problem:
    return compile_problem(DOMAIN, WORLD, parse_subgoal(text)).problem


def test_a_search_resumed_after_giving_up_finds_the_plan_of_one_run() -> None:
    task = Grounder(DOMAIN.pddl, _problem(SLOW)).ground()
    whole = GroundSearch(task).run()
    search = GroundSearch(task)
    assert search.run(max_expansions=20).end is SearchEnd.GAVE_UP
    assert search.run(max_expansions=60).end is SearchEnd.GAVE_UP
    resumed = search.run()
    assert whole.end is resumed.end is SearchEnd.SOLVED
    assert (resumed.plan, resumed.cost, resumed.expanded) == (whole.plan, whole.cost, whole.expanded)


def test_a_search_gives_up_when_asked_to_stop() -> None:
    task = Grounder(DOMAIN.pddl, _problem(SLOW)).ground()
    search = GroundSearch(task)
    asked: list[int] = []

    def stop() -> bool:
        asked.append(search.expanded)
        return len(asked) == 3

    found = search.run(stop=stop)
    assert found.end is SearchEnd.GAVE_UP and asked == [0, 8, 16] and found.expanded == 16
    assert search.run().end is SearchEnd.SOLVED


def test_when_the_in_process_search_wins_fast_downward_is_cancelled() -> None:
    rivals: list[Idle] = []

    def rival(sas: str) -> Idle:
        rivals.append(Idle(sas))
        return rivals[-1]

    alone = fd_planner.ground(DOMAIN.pddl, _problem(SLOW), inline_s=60)
    raced = fd_planner.ground(DOMAIN.pddl, _problem(SLOW), inline_s=60, rival=rival, head_start_s=0)  # type: ignore[arg-type]
    assert [r.cancelled for r in rivals] == [True] and rivals[0].sas.startswith("begin_version")
    assert raced.found is not None and alone.found is not None and raced.running is None
    assert (raced.found.plan, raced.found.cost) == (alone.found.plan, alone.found.cost)


def _ended_search(started: list[RunningSearch], search: str | None = None) -> Callable[..., RunningSearch]:
    """A `start_search` that returns once Fast Downward has exited (with `search` in place of the planner's, if
    given), noting each search in `started`: Fast Downward is done before the A* asks."""
    def start(sas: str, default: str, *, timeout_s: float, memory_mb: int) -> RunningSearch:
        running = start_search(sas, search or default, timeout_s=timeout_s, memory_mb=memory_mb)
        while not running.ended():
            pass
        started.append(running)
        return running
    return start


def test_when_fast_downward_ends_first_its_plan_is_the_answer(monkeypatch: pytest.MonkeyPatch) -> None:
    started: list[RunningSearch] = []
    monkeypatch.setattr(fd_planner, "start_search", _ended_search(started))
    STATIC_GROUNDINGS.clear()
    result, _ = plan_subgoals(DOMAIN, WORLD, parse_subgoal(SLOW), get_planner("fast-downward@head_start_s=0"))
    assert len(started) == 1 and not started[0].workdir.exists()
    assert result.solved and "in this process" not in result.message  # solved: the plan validated


def test_when_fast_downward_fails_first_the_in_process_search_goes_on(monkeypatch: pytest.MonkeyPatch) -> None:
    started: list[RunningSearch] = []
    monkeypatch.setattr(fd_planner, "start_search", _ended_search(started, "astar(no_such_heuristic())"))
    STATIC_GROUNDINGS.clear()
    result, _ = plan_subgoals(DOMAIN, WORLD, parse_subgoal(SLOW), get_planner("fast-downward@head_start_s=0@inline_s=60"))
    alone, _ = plan_subgoals(DOMAIN, WORLD, parse_subgoal(SLOW), get_planner("fast-downward@head_start_s=60@inline_s=60"))
    assert len(started) == 1 and started[0].result().status == "error" and not started[0].workdir.exists()
    assert result.solved and result.message.startswith("optimal: A* h^max in this process")
    assert (result.plan, result.cost) == (alone.plan, alone.cost)


def test_a_head_start_of_the_whole_budget_is_the_search_alone(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_race(sas: str, search: str, *, timeout_s: float, memory_mb: int) -> RunningSearch:
        raise AssertionError("Fast Downward started")

    monkeypatch.setattr(fd_planner, "start_search", no_race)
    result, _ = plan_subgoals(DOMAIN, WORLD, parse_subgoal(SLOW), get_planner("fast-downward@head_start_s=60@inline_s=60"))
    assert result.solved and result.message.startswith("optimal: A* h^max in this process")
