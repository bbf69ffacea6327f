"""Fast Downward as a danli planner: one search configuration, with danli's grounder or FD's translator.

danli's grounder (`pddl/grounder.py`) joins on static preconditions instead of enumerating every
`forall` variable, which is several times faster on household problems; it runs in a forked child under
the time-out, except for a problem of at most `INLINE_OBJECTS` objects (a pruned subgoal's), which grounds in
a few milliseconds: there the child's start and the copy of the task to it cost ten times the grounding.
Fast Downward's own translator remains available for comparison and as the fallback for a condition too
large to normalise.
"""

from __future__ import annotations

import time

from danli_plan.pddl.grounder import ConditionTooLarge, Grounder
from danli_plan.pddl.sas import to_sas
from danli_plan.pddl.syntax import Domain, Problem
from danli_plan.planners.base import PlannerOutcome, PlanningTask
from danli_plan.planners.fast_downward import (
    FastDownwardResult,
    run_fast_downward,
    run_search,
)
from danli_plan.planners.features import Feature, Route, RouteKind
from danli_plan.sandbox import FailureKind, SandboxFailure, run_isolated

GROUNDERS = ("danli", "translator")
INLINE_OBJECTS = 16
"""Problems with at most this many objects are grounded in this process (bounded work, no sandbox needed)."""
_STATUS_OF_FAILURE = {FailureKind.MEMORY: "memout", FailureKind.RAISED: "error", FailureKind.DIED: "error",
                      FailureKind.TIMEOUT: "timeout"}


def _ground_to_sas(domain: Domain, problem: Problem) -> str | bool:
    """The SAS+ text, or the goal's truth value when the static facts decide it."""
    task = Grounder(domain, problem).ground()
    return task.goal if isinstance(task.goal, bool) else to_sas(task)


class FastDownwardPlanner:
    """Fast Downward's `downward` search with `search`, on a task grounded by `grounder`."""

    def __init__(self, name: str, search: str, grounder: str = "danli", memory_mb: int = 4096,
                 translate_options: tuple[str, ...] = ()) -> None:
        assert grounder in GROUNDERS
        self.name = name
        self.search = search
        self.grounder = grounder
        self.memory_mb = memory_mb
        self.translate_options = translate_options

    def supported_features(self) -> frozenset[Feature]:
        return frozenset(Feature)

    def route(self) -> Route:
        return Route(RouteKind.FD_TRANSLATOR if self.grounder == "translator" else RouteKind.SAS)

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        if self.grounder == "translator":
            return _outcome(run_fast_downward(task.domain_pddl, task.problem_pddl, self.search, timeout_s=timeout_s,
                                              memory_mb=self.memory_mb, translate_options=self.translate_options))
        start = time.perf_counter()
        try:
            sas = self._ground(task, timeout_s)
        except SandboxFailure as failure:
            if failure.kind is FailureKind.TIMEOUT:
                return PlannerOutcome("timeout", plan_s=time.perf_counter() - start, message=f"grounding ran past {timeout_s:g} s")
            if isinstance(failure.failure.error, ConditionTooLarge):
                return self._translate(task, timeout_s - (time.perf_counter() - start))
            return PlannerOutcome(_STATUS_OF_FAILURE[failure.kind], plan_s=time.perf_counter() - start,
                                  message=f"grounding failed: {failure}")
        except ConditionTooLarge:
            return self._translate(task, timeout_s - (time.perf_counter() - start))
        except Exception as error:  # noqa: BLE001 - a grounding crash in this process is a failed plan, as in the child
            return PlannerOutcome("error", plan_s=time.perf_counter() - start, message=f"grounding failed: {type(error).__name__}: {error}")
        ground_s = time.perf_counter() - start
        if sas is True:
            return PlannerOutcome("solved", (), 0.0, ground_s, "the goal already holds", {"ground_s": ground_s})
        if sas is False:
            return PlannerOutcome("unsolvable", plan_s=ground_s, message="the goal needs static facts that are false (e.g. an item that fits no "
                                                                         "such receptacle)")
        remaining = max(0.01, timeout_s - ground_s)
        result = run_search(sas, self.search, timeout_s=remaining, memory_mb=self.memory_mb)
        outcome = _outcome(result)
        return PlannerOutcome(outcome.status, outcome.plan, outcome.cost, ground_s + result.search_s, outcome.message,
                              {"ground_s": ground_s, "search_s": result.search_s})

    def _ground(self, task: PlanningTask, timeout_s: float) -> str | bool:
        """Ground in this process when the problem is small, else in a sandboxed child (SandboxFailure)."""
        if len(task.problem.objects) > INLINE_OBJECTS:
            return run_isolated(_ground_to_sas, (task.domain, task.problem), timeout_s, self.memory_mb)
        return _ground_to_sas(task.domain, task.problem)

    def _translate(self, task: PlanningTask, left_s: float) -> PlannerOutcome:
        """Fast Downward's translator, for a condition too large for danli's grounder."""
        return _outcome(run_fast_downward(task.domain_pddl, task.problem_pddl, self.search, timeout_s=max(0.01, left_s),
                                          memory_mb=self.memory_mb))


def _outcome(result: FastDownwardResult) -> PlannerOutcome:
    return PlannerOutcome(result.status, tuple(f"({step})" for step in result.plan), result.cost,
                          result.translate_s + result.search_s, result.message,
                          {"translate_s": result.translate_s, "search_s": result.search_s})
