"""Plan subgoals on a world state, or a PDDL domain/problem pair: compile, solve, validate, map back.

This is the library's front door; `danli plan` is a thin layer over these two functions.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path

from danli_plan.compiler import CompiledProblem, compile_problem
from danli_plan.compiler.explanation import Explanation
from danli_plan.domain import DomainSpec
from danli_plan.errors import PDDLError, PlanFileError
from danli_plan.files import read_text
from danli_plan.pddl import writer
from danli_plan.pddl.parser import parse_domain, parse_problem
from danli_plan.pddl.syntax import Domain, Problem
from danli_plan.plan import Plan, PlanStep, merge_moves, parse_plan
from danli_plan.planners import DEFAULT_PLANNER, Planner, PlanningTask, get_planner
from danli_plan.planners.base import PlannerOutcome
from danli_plan.planners.paused_gc import paused_gc
from danli_plan.subgoal import Subgoal
from danli_plan.validate import validate_plan
from danli_plan.world import WorldState


@dataclass(frozen=True)
class PlanResult:
    """A planner's answer after validation: status, plan (instance ids), cost, times and sizes."""

    status: str
    planner: str
    plan: Plan = ()
    cost: float | None = None
    compile_s: float = 0.0
    plan_s: float = 0.0
    validate_s: float = 0.0
    kept_objects: int = 0
    total_objects: int = 0
    message: str = ""
    explanation: Explanation | None = None
    details: dict[str, float] = field(default_factory=dict)

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    def to_dict(self) -> dict[str, object]:
        return {
            "status": self.status, "planner": self.planner, "plan": [str(s) for s in self.plan], "cost": self.cost,
            "times": {"compile_s": self.compile_s, "plan_s": self.plan_s, "validate_s": self.validate_s, **self.details},
            "sizes": {"kept_objects": self.kept_objects, "total_objects": self.total_objects},
            "message": self.message,
            "explanation": self.explanation.to_dict() if self.explanation else None,
        }


def _resolve(planner: Planner | str) -> Planner:
    return _named_planner(planner) if isinstance(planner, str) else planner


@lru_cache(maxsize=32)
def _named_planner(spec: str) -> Planner:
    """A planner by name, made once per process: looking it up reads the installed packages' entry points,
    which cost more than a small plan's search (a package installed later needs a new process)."""
    return get_planner(spec)


def solve_task(domain: Domain, problem: Problem, domain_pddl: str, planner: Planner | str = DEFAULT_PLANNER,
               timeout_s: float = 60.0, names: dict[str, str] | None = None, move_action: str | None = None) -> PlanResult:
    """Solve a parsed problem and validate the plan against it before returning it.

    An answer that comes after `timeout_s` is a time-out, whatever the planner says, so that every planner gets
    the same limit.

    With `move_action`, consecutive moves are merged first (see `merge_moves`) when the result is valid.
    """
    engine = _resolve(planner)
    task = PlanningTask(domain, problem, domain_pddl, writer.problem(problem))
    started = time.perf_counter()
    outcome = engine.solve(task, timeout_s)
    answered_s = time.perf_counter() - started
    if answered_s > timeout_s and outcome.status != "timeout":  # one limit for every planner: late is a time-out
        outcome = PlannerOutcome("timeout", plan_s=answered_s, details=outcome.details,
                                 message=f"{engine.name} answered after {answered_s:.2f} s, past the {timeout_s:g} s limit")
    if outcome.status != "solved":
        return PlanResult(outcome.status, engine.name, plan_s=outcome.plan_s, message=outcome.message, details=outcome.details)
    start = time.perf_counter()
    try:
        raw = parse_plan("\n".join(outcome.plan), f"<plan from {engine.name}>")
        verdict = validate_plan(domain, problem, raw)
        if move_action and verdict.valid:
            shorter = merge_moves(raw, move_action)
            merged = validate_plan(domain, problem, shorter)
            if merged.valid and merged.cost <= verdict.cost:
                raw, verdict = shorter, merged
    except PlanFileError as error:
        return PlanResult("error", engine.name, plan_s=outcome.plan_s, message=f"{engine.name} returned a plan that does not fit the problem: "
                                                                               f"{error}")
    validate_s = time.perf_counter() - start
    if not verdict.valid:
        return PlanResult("error", engine.name, plan_s=outcome.plan_s, validate_s=validate_s,
                          message=f"{engine.name} returned an invalid plan: {verdict.reason}")
    mapping = names or {}
    plan = tuple(PlanStep(domain.actions[s.action.lower()].display_name, tuple(mapping.get(a.lower(), a) for a in s.args)) for s in raw)
    return PlanResult("solved", engine.name, plan, verdict.cost, plan_s=outcome.plan_s, validate_s=validate_s,
                      message=outcome.message, details=outcome.details)


def plan_subgoals(domain: DomainSpec, world: WorldState, subgoals: list[Subgoal], planner: Planner | str = DEFAULT_PLANNER,
                  prune: bool = True, timeout_s: float = 60.0) -> tuple[PlanResult, CompiledProblem]:
    """Compile the subgoals on the world state and plan them together, with no automatic garbage collection
    from the compilation to the validated plan (`paused_gc`: the planner's search alone left three full ones)."""
    with paused_gc():
        compiled = compile_problem(domain, world, subgoals, prune=prune)
        result = solve_task(domain.pddl, compiled.problem, domain.pddl_text, planner, timeout_s, compiled.names,
                            domain.goto_action)
    return replace(result, compile_s=compiled.compile_s, kept_objects=compiled.kept_instances,
                   total_objects=compiled.total_instances, explanation=compiled.explanation), compiled


def read_pddl_pair(domain_path: Path, problem_path: Path) -> tuple[Domain, Problem, str]:
    """Parse a PDDL domain and problem file; errors name file:line:col."""
    texts = [read_text(path, PDDLError, what) for path, what in ((domain_path, "PDDL domain"), (problem_path, "PDDL problem"))]
    domain = parse_domain(texts[0], str(domain_path))
    return domain, parse_problem(texts[1], domain, str(problem_path)), texts[0]


def plan_pddl(domain_path: Path, problem_path: Path, planner: Planner | str = DEFAULT_PLANNER, timeout_s: float = 60.0) -> PlanResult:
    """Plan any PDDL pair (in the ADL subset the parser reads)."""
    start = time.perf_counter()
    domain, problem, text = read_pddl_pair(domain_path, problem_path)
    parsed_s = time.perf_counter() - start
    result = solve_task(domain, problem, text, planner, timeout_s)
    return replace(result, compile_s=parsed_s, kept_objects=len(problem.objects), total_objects=len(problem.objects))
