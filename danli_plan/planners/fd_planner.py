"""Fast Downward as a danli planner: the fast runner with one search configuration."""

from __future__ import annotations

from danli_plan.planners.base import PlannerOutcome, PlanningTask
from danli_plan.planners.fast_downward import run_fast_downward


class FastDownwardPlanner:
    """Translate in a forked child, search with the `downward` binary; see `fast_downward`."""

    def __init__(self, name: str, search: str, memory_mb: int = 4096, translate_options: tuple[str, ...] = ()) -> None:
        self.name = name
        self.search = search
        self.memory_mb = memory_mb
        self.translate_options = translate_options

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        result = run_fast_downward(task.domain_pddl, task.problem_pddl, self.search,
                                   timeout_s=timeout_s, memory_mb=self.memory_mb, translate_options=self.translate_options)
        return PlannerOutcome(result.status, tuple(f"({step})" for step in result.plan), result.cost,
                              result.translate_s + result.search_s, result.message,
                              {"translate_s": result.translate_s, "search_s": result.search_s})
