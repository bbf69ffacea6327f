"""Where the executor gets a plan for a subgoal: the `PlanSource` protocol and DANLI's, which compiles the
subgoal on the agent's world representation (dummies for unseen things, relevance pruning; the unknown states
the goal depends on taken against it, `unknown_states.py`) and plans it."""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from danli_plan.agent.memory import WorldMemory
from danli_plan.agent.unknown_states import planning_world
from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError
from danli_plan.plan import Plan
from danli_plan.planners import DEFAULT_PLANNER
from danli_plan.planning import plan_subgoals
from danli_plan.subgoal import Subgoal

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PlanAttempt:
    """A plan for one subgoal, or why there is none: `no_plan` (unsolvable, bad subgoal) or
    `planner_error` (a crash or a time-out)."""

    status: str
    steps: Plan = ()
    message: str = ""
    time_s: float = 0.0

    @property
    def solved(self) -> bool:
        return self.status == "solved"


@runtime_checkable
class PlanSource(Protocol):
    """Makes a plan of high-level steps (the domain's actions on instance ids) for a subgoal."""

    name: str

    def plan(self, memory: WorldMemory, subgoal: Subgoal) -> PlanAttempt: ...


class DanliPlanner:
    """Compile and plan with a PDDL planner, as DANLI does; any failure becomes a PlanAttempt."""

    name = "danli"

    def __init__(self, domain: DomainSpec, planner: str = DEFAULT_PLANNER, prune: bool = True, timeout_s: float = 10.0) -> None:
        self.domain, self.planner, self.prune, self.timeout_s = domain, planner, prune, timeout_s

    def plan(self, memory: WorldMemory, subgoal: Subgoal) -> PlanAttempt:
        return self.plan_together(memory, [subgoal], self.timeout_s)

    def plan_together(self, memory: WorldMemory, subgoals: Sequence[Subgoal], timeout_s: float) -> PlanAttempt:
        """One plan for all the subgoals (each achieved by the end), within `timeout_s`."""
        start = time.perf_counter()
        try:
            result, _ = plan_subgoals(self.domain, planning_world(self.domain, memory, subgoals, known=True), list(subgoals), self.planner,
                                      prune=self.prune, timeout_s=timeout_s)
        except DanliError as error:
            return PlanAttempt("no_plan", message=str(error), time_s=time.perf_counter() - start)
        except Exception as error:  # noqa: BLE001 - a crashing planner is an exception the agent handles
            log.warning("planner crashed on `%s`: %s", ", ".join(map(str, subgoals)), error)
            return PlanAttempt("planner_error", message=f"{type(error).__name__}: {error}", time_s=time.perf_counter() - start)
        elapsed = time.perf_counter() - start
        if result.solved:
            return PlanAttempt("solved", result.plan, time_s=elapsed)
        status = "no_plan" if result.status == "unsolvable" else "planner_error"
        return PlanAttempt(status, message=f"{result.status}: {result.message.splitlines()[0] if result.message else ''}", time_s=elapsed)
