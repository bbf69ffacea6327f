"""The planner protocol: what a planner receives, and what it must hand back."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

from danli_plan.pddl.syntax import Domain, Problem

STATUSES = ("solved", "unsolvable", "timeout", "memout", "unsupported", "error")


@dataclass(frozen=True)
class PlanningTask:
    """A problem in both forms: parsed (for validation and analysis) and as PDDL text (for planners)."""

    domain: Domain
    problem: Problem
    domain_pddl: str
    problem_pddl: str


@dataclass(frozen=True)
class PlannerOutcome:
    """What a planner found: a status from STATUSES, the plan as `(action arg ...)` strings in PDDL
    names, its cost as the planner reports it, the search time, and a reason when not solved."""

    status: str
    plan: tuple[str, ...] = ()
    cost: float | None = None
    plan_s: float = 0.0
    message: str = ""
    details: dict[str, float] = field(default_factory=dict)


@runtime_checkable
class Planner(Protocol):
    """Anything with a name and `solve`; register it by name, or pass `package.module:Class`."""

    name: str

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        """Solve the task within `timeout_s` seconds (wall clock), leaving no process behind."""
        ...
