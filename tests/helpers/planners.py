"""Planners for tests of the failure paths, loaded by name (`tests.helpers.planners:CrashingPlanner`)."""

from __future__ import annotations

import time

from danli_plan.planners.base import PlannerOutcome, PlanningTask


class CrashingPlanner:
    """A planner whose every call raises, as a buggy plug-in would."""

    name = "crash"

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        raise RuntimeError("the planner fell over")


class LatePlanner:
    """Answers "solved" just after the limit it was given: a result past the limit is a time-out."""

    name = "late"

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        time.sleep(timeout_s + 0.2)
        return PlannerOutcome("solved", (), 0.0, plan_s=0.0)


class UnsolvablePlanner:
    """Claims every problem unsolvable (as ENHSP did on problems another planner solved)."""

    name = "says-unsolvable"

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        return PlannerOutcome("unsolvable", message="no plan exists")


class GarbagePlanner:
    """Answers "solved" with steps that are no actions of the problem."""

    name = "garbage"

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        return PlannerOutcome("solved", ("(fly mug_0 moon)",), 1.0)
