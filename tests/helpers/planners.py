"""Planners for tests of the failure paths, loaded by name (`tests.helpers.planners:CrashingPlanner`)."""

from __future__ import annotations

from danli_plan.planners.base import PlannerOutcome, PlanningTask


class CrashingPlanner:
    """A planner whose every call raises, as a buggy plug-in would."""

    name = "crash"

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        raise RuntimeError("the planner fell over")
