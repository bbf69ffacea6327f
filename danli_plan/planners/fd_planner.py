"""Fast Downward as a danli planner: one search configuration, with danli's grounder or FD's translator,
and, for a small ground task, an optimal search in this process first.

danli's grounder (`pddl/grounder.py`) joins on static preconditions instead of enumerating every
`forall` variable, which is several times faster on household problems; it runs in a forked child under
the time-out, except for a problem of at most `INLINE_OBJECTS` objects (a pruned subgoal's), which grounds in
a few to a hundred milliseconds: there the child's start and the copy of the task back cost up to as much again
as the grounding, and in this process the static part of the grounding is reused across replans
(`pddl/static_cache.py`).
Fast Downward's own translator remains available for comparison and as the fallback for a condition too
large to normalise.

With `inline_s` > 0, a ground task of at most `INLINE_ACTIONS` actions is first searched by A* with h^max
(`ground_search.py`) for up to `inline_s` seconds of its CPU time, next to the grounding: an optimal plan in a
few milliseconds where the search process would take 30 to 60 ms to start. On a problem grounded here, a task it
has not finished after `HEAD_START_S` gets Fast Downward's search started beside it: the two race, the first plan
wins and the other is stopped, so a task the A* will not finish loses only the head start to it (it lost all of
`inline_s`); a Fast Downward that exits without a plan leaves the A* the rest of its budget. Automatic garbage
collection is off during a solve (`paused_gc`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from danli_plan.pddl.grounder import ConditionTooLarge, Grounder
from danli_plan.pddl.sas import to_sas
from danli_plan.pddl.syntax import Domain, Problem
from danli_plan.planners.base import PlannerOutcome, PlanningTask
from danli_plan.planners.fast_downward import (
    FastDownwardResult,
    RunningSearch,
    run_fast_downward,
    run_search,
    start_search,
)
from danli_plan.planners.features import Feature, Route, RouteKind
from danli_plan.planners.ground_search import GroundSearch, SearchEnd, SearchResult
from danli_plan.planners.paused_gc import paused_gc
from danli_plan.sandbox import FailureKind, SandboxFailure, run_isolated

GROUNDERS = ("danli", "translator")
INLINE_OBJECTS = 40
"""Problems with at most this many objects are grounded in this process (bounded work, no sandbox needed; the
example kitchen's pruned subgoals keep up to 35, its unpruned problem has 120)."""
INLINE_ACTIONS = 400
"""Ground tasks with at most this many actions are searched in this process first (when `inline_s` > 0)."""
HEAD_START_S = 0.025
"""The in-process A* searches alone this long (CPU time of the calling thread, as its budget `inline_s`); then, on
a problem grounded in this process, Fast Downward races it (`@head_start_s=` sets it; at least `inline_s`: no
race, the A* alone for its whole budget, as before the race)."""
_STATUS_OF_FAILURE = {FailureKind.MEMORY: "memout", FailureKind.RAISED: "error", FailureKind.DIED: "error",
                      FailureKind.TIMEOUT: "timeout"}


@dataclass(frozen=True)
class Grounded:
    """What grounding gave: the goal's truth value when the static facts decide it, else the in-process
    search's answer when it finished, else the SAS+ text for Fast Downward (and its search when it is running)."""

    decided: bool | None = None
    found: SearchResult | None = None
    sas: str = ""
    running: RunningSearch | None = field(default=None, compare=False)
    """Fast Downward's search on `sas`, started while the in-process search ran (only in this process)."""
    search_s: float = field(default=0.0, compare=False)
    """The in-process search's time (a measurement, not part of the answer)."""


def ground(domain: Domain, problem: Problem, inline_s: float = 0.0,
           rival: Callable[[str], RunningSearch] | None = None, head_start_s: float = HEAD_START_S) -> Grounded:
    """Ground the problem, and search it here for up to `inline_s` seconds of CPU time when it is small; with
    `rival` (which starts Fast Downward on a SAS+ text), a task not solved after `head_start_s` is raced against it."""
    task = Grounder(domain, problem).ground()
    if isinstance(task.goal, bool):
        return Grounded(task.goal)
    if inline_s > 0 and len(task.actions) <= INLINE_ACTIONS:
        start, cpu_start = time.perf_counter(), time.thread_time()
        search = GroundSearch(task)
        found = search.run(inline_s if rival is None else min(inline_s, head_start_s))
        if found.end is SearchEnd.GAVE_UP and rival is not None and head_start_s < inline_s:
            return _race(search, to_sas(task), rival, inline_s - (time.thread_time() - cpu_start), start)
        if found.end is not SearchEnd.GAVE_UP:
            return Grounded(found=found, search_s=time.perf_counter() - start)
    return Grounded(sas=to_sas(task))


def _race(search: GroundSearch, sas: str, rival: Callable[[str], RunningSearch], left_s: float, start: float) -> Grounded:
    """The in-process search goes on while Fast Downward searches the same task: its answer when it comes first
    (Fast Downward is stopped), else Fast Downward's search. A Fast Downward that exits first without a plan (it
    failed, or its incomplete search gave up) leaves the in-process search the rest of its budget alone; its
    failure is the answer only when that search does not finish either."""
    running = rival(sas)
    deadline = time.thread_time() + left_s
    try:
        found = search.run(left_s, stop=running.ended)
        if found.end is SearchEnd.GAVE_UP and running.ended() and not running.result().solved:
            found = search.run(deadline - time.thread_time())
    except BaseException:
        running.cancel()
        raise
    if found.end is SearchEnd.GAVE_UP:
        return Grounded(sas=sas, running=running, search_s=time.perf_counter() - start)
    running.cancel()
    return Grounded(found=found, search_s=time.perf_counter() - start)


class FastDownwardPlanner:
    """Fast Downward's `downward` search with `search`, on a task grounded by `grounder`; with `inline_s` > 0,
    a small ground task is searched optimally in this process first."""

    def __init__(self, name: str, search: str, grounder: str = "danli", memory_mb: int = 4096,
                 translate_options: tuple[str, ...] = (), inline_s: float = 0.0, head_start_s: float = HEAD_START_S) -> None:
        assert grounder in GROUNDERS
        self.name = name
        self.search = search
        self.grounder = grounder
        self.inline_s = inline_s
        self.head_start_s = head_start_s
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
        with paused_gc():
            return self._solve_grounded(task, timeout_s)

    def _solve_grounded(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        """Ground with danli's grounder (here or in a sandboxed child), then search (here, by Fast Downward, or both)."""
        start = time.perf_counter()
        try:
            grounded = self._ground(task, timeout_s)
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
        if grounded.decided is True:
            return PlannerOutcome("solved", (), 0.0, ground_s, "the goal already holds", {"ground_s": ground_s})
        if grounded.decided is False:
            return PlannerOutcome("unsolvable", plan_s=ground_s, message="the goal needs static facts that are false (e.g. an item that fits no "
                                                                         "such receptacle)")
        if grounded.found is not None:
            return _inline_outcome(grounded, ground_s)
        if grounded.running is not None:
            result = grounded.running.result()
        else:
            result = run_search(grounded.sas, self.search, timeout_s=max(0.01, timeout_s - ground_s), memory_mb=self.memory_mb)
        outcome = _outcome(result)
        return PlannerOutcome(outcome.status, outcome.plan, outcome.cost, time.perf_counter() - start, outcome.message,
                              {"ground_s": ground_s - grounded.search_s, "search_s": result.search_s})

    def _ground(self, task: PlanningTask, timeout_s: float) -> Grounded:
        """Ground in this process when the problem is small (Fast Downward racing the in-process search), else in a
        sandboxed child (SandboxFailure)."""
        inline_s = min(self.inline_s, timeout_s / 2)
        if len(task.problem.objects) > INLINE_OBJECTS:
            return run_isolated(ground, (task.domain, task.problem, inline_s), timeout_s, self.memory_mb)
        deadline = time.perf_counter() + timeout_s

        def rival(sas: str) -> RunningSearch:
            return start_search(sas, self.search, timeout_s=max(0.01, deadline - time.perf_counter()), memory_mb=self.memory_mb)

        return ground(task.domain, task.problem, inline_s, rival, self.head_start_s)

    def _translate(self, task: PlanningTask, left_s: float) -> PlannerOutcome:
        """Fast Downward's translator, for a condition too large for danli's grounder."""
        return _outcome(run_fast_downward(task.domain_pddl, task.problem_pddl, self.search, timeout_s=max(0.01, left_s),
                                          memory_mb=self.memory_mb))


def _inline_outcome(grounded: Grounded, ground_s: float) -> PlannerOutcome:
    """The in-process search's answer: an optimal plan, or a proof that there is none."""
    found = grounded.found
    assert found is not None
    details = {"ground_s": ground_s - grounded.search_s, "search_s": grounded.search_s, "expanded": float(found.expanded)}
    if found.end is SearchEnd.UNSOLVABLE:
        return PlannerOutcome("unsolvable", plan_s=ground_s, message=f"A* h^max in this process exhausted the task ({found.expanded} "
                                                                     "states): no plan reaches the goal", details=details)
    return PlannerOutcome("solved", tuple(f"({step})" for step in found.plan), found.cost, ground_s,
                          f"optimal: A* h^max in this process ({found.expanded} states expanded)", details)


def _outcome(result: FastDownwardResult) -> PlannerOutcome:
    return PlannerOutcome(result.status, tuple(f"({step})" for step in result.plan), result.cost,
                          result.translate_s + result.search_s, result.message,
                          {"translate_s": result.translate_s, "search_s": result.search_s})
