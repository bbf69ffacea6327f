"""unified-planning engines as danli planners: convert the problem, compile away what an engine lacks,
solve in an isolated process, and hand back the plan in PDDL names."""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Any

from danli_plan.planners.base import PlannerOutcome, PlanningTask
from danli_plan.sandbox import FailureKind, SandboxFailure, run_isolated

if TYPE_CHECKING:
    import unified_planning.model

# Which compilation removes which problem feature, in the order they are tried.
COMPILATIONS = (
    ("QUANTIFIERS_REMOVING", {"EXISTENTIAL_CONDITIONS", "UNIVERSAL_CONDITIONS", "FORALL_EFFECTS"}),
    ("DISJUNCTIVE_CONDITIONS_REMOVING", {"DISJUNCTIVE_CONDITIONS"}),
    ("CONDITIONAL_EFFECTS_REMOVING", {"CONDITIONAL_EFFECTS"}),
    ("NEGATIVE_CONDITIONS_REMOVING", {"NEGATIVE_CONDITIONS"}),
    ("GROUNDING", {"EQUALITIES", "STATIC_FLUENTS_IN_ACTIONS_COST", "HIERARCHICAL_TYPING"}),
)

COST_FEATURES = {"ACTIONS_COST", "STATIC_FLUENTS_IN_ACTIONS_COST", "FLUENTS_IN_ACTIONS_COST", "INT_NUMBERS_IN_ACTIONS_COST",
                 "REAL_NUMBERS_IN_ACTIONS_COST", "INT_NUMBERS", "REAL_NUMBERS"}
"""Features that go away when the action costs are dropped (the plan is then only valid, not cheap)."""


def quiet_environment() -> Any:
    """unified-planning's environment with the credits banner off."""
    from unified_planning.shortcuts import get_environment

    env = get_environment()
    env.credits_stream = None
    return env


def register_engine(name: str, module: str, class_name: str) -> str:
    """Make a unified-planning engine class known to the factory under `name` (once) and return the name."""
    factory = quiet_environment().factory
    if name not in factory.engines:
        factory.add_engine(name, module, class_name)
    return name


def to_up_problem(domain_pddl: str, problem_pddl: str) -> unified_planning.model.Problem:
    """Read PDDL text with unified-planning's reader."""
    from unified_planning.io import PDDLReader

    quiet_environment()
    return PDDLReader().parse_problem_string(domain_pddl, problem_pddl)


def missing_features(engine_name: str, problem: unified_planning.model.Problem) -> set[str]:
    """Features of the problem that the engine does not declare support for.

    Real-valued action costs are not counted: the reader types every PDDL function as real, but danli
    writes integral costs, which engines that take only integer costs read correctly.
    """
    engine = quiet_environment().factory.engine(engine_name)
    return set(problem.kind.features) - set(engine.supported_kind().features) - {"REAL_NUMBERS_IN_ACTIONS_COST"}


def engine_features(engine_name: str) -> set[str]:
    return set(quiet_environment().factory.engine(engine_name).supported_kind().features)


def _drop_costs(problem: unified_planning.model.Problem) -> unified_planning.model.Problem:
    plain = problem.clone()
    plain.clear_quality_metrics()
    return plain


def _solve_in_child(engine_name: str, params: dict[str, Any], domain_pddl: str, problem_pddl: str,
                    timeout_s: float) -> tuple[str, list[str], float | None, str]:
    from unified_planning.engines import CompilationKind, PlanGenerationResultStatus
    from unified_planning.shortcuts import Compiler, OneshotPlanner

    problem = to_up_problem(domain_pddl, problem_pddl)
    notes: list[str] = []
    maps = []
    for kind_name, features in COMPILATIONS:
        missing = missing_features(engine_name, problem)
        if not missing:
            break
        if not missing & features:
            continue
        kind = getattr(CompilationKind, kind_name)
        with Compiler(problem_kind=problem.kind, compilation_kind=kind) as compiler:
            compiled = compiler.compile(problem, kind)
        problem = compiled.problem
        maps.append(compiled.map_back_action_instance)
        notes.append(kind_name.lower())
    missing = missing_features(engine_name, problem)
    if missing and missing <= COST_FEATURES:
        problem = _drop_costs(problem)
        notes.append("action costs ignored")
        missing = missing_features(engine_name, problem)
    if missing:
        message = f"{engine_name} does not support {', '.join(sorted(missing))} even after {', '.join(notes) or 'no compilation'}"
        return "unsupported", [], None, message
    with OneshotPlanner(name=engine_name, params=params) as planner:
        result = planner.solve(problem, timeout=timeout_s)
    status = result.status
    if status in (PlanGenerationResultStatus.SOLVED_SATISFICING, PlanGenerationResultStatus.SOLVED_OPTIMALLY):
        plan = result.plan
        for back in reversed(maps):
            plan = plan.replace_action_instances(back)
        steps = [f"({a.action.name} {' '.join(str(p) for p in a.actual_parameters)})".replace(" )", ")") for a in plan.actions]
        return "solved", steps, None, "; ".join(notes)
    if status in (PlanGenerationResultStatus.UNSOLVABLE_PROVEN, PlanGenerationResultStatus.UNSOLVABLE_INCOMPLETELY):
        return "unsolvable", [], None, f"{engine_name}: {status.name.lower()}"
    if status == PlanGenerationResultStatus.TIMEOUT:
        return "timeout", [], None, f"{engine_name} timed out"
    if status == PlanGenerationResultStatus.MEMOUT:
        return "memout", [], None, f"{engine_name} ran out of memory"
    log = " ".join(str(m.message) for m in result.log_messages or [])[-300:]
    return "error", [], None, f"{engine_name}: {status.name.lower()} {log}".strip()


class UnifiedPlanningPlanner:
    """Any unified-planning engine by name, e.g. `symk`, `enhsp` or `pyperplan`."""

    def __init__(self, name: str, engine: str, params: dict[str, Any] | None = None, memory_mb: int = 4096) -> None:
        self.name = name
        self.engine = engine
        self.params = params or {}
        self.memory_mb = memory_mb

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        start = time.perf_counter()
        try:
            status, plan, cost, message = run_isolated(
                _solve_in_child, (self.engine, self.params, task.domain_pddl, task.problem_pddl, timeout_s),
                timeout_s, self.memory_mb)
        except SandboxFailure as failure:
            if failure.kind is FailureKind.TIMEOUT:
                return PlannerOutcome("timeout", plan_s=time.perf_counter() - start, message=f"{self.name} ran past {timeout_s:g} s and was killed")
            status = "memout" if failure.kind is FailureKind.MEMORY else "error"
            return PlannerOutcome(status, plan_s=time.perf_counter() - start, message=f"{self.name}: {failure}")
        return PlannerOutcome(status, tuple(plan), cost, time.perf_counter() - start, message)
