"""unified-planning engines as danli planners: danli's grounding compiled for what the engine declares (or the
lifted problem through unified-planning's compilers), solved in an isolated process, the plan handed back in
the original problem's PDDL names."""

from __future__ import annotations

import inspect
import os
import shutil
import tempfile
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from danli_plan.errors import PlannerError
from danli_plan.pddl.grounder import Grounder
from danli_plan.pddl.syntax import Domain, Problem
from danli_plan.planners.base import PlannerOutcome, PlanningTask
from danli_plan.planners.features import Feature, Route, RouteKind, ground_route
from danli_plan.planners.ground_compile import SplitTooLarge, compile_ground
from danli_plan.planners.up_ground import to_up_ground_problem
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


def engine_class(engine_name: str) -> Any:
    """The engine class unified-planning's factory knows by that name; the warnings of the engine packages'
    imports (up-lpg's `pkg_resources`) are not shown."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return quiet_environment().factory.engine(engine_name)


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
    engine = engine_class(engine_name)
    return set(problem.kind.features) - set(engine.supported_kind().features) - {"REAL_NUMBERS_IN_ACTIONS_COST"}


def engine_features(engine_name: str) -> set[str]:
    return set(engine_class(engine_name).supported_kind().features)


def _drop_costs(problem: unified_planning.model.Problem) -> unified_planning.model.Problem:
    plain = problem.clone()
    plain.clear_quality_metrics()
    return plain


@dataclass(frozen=True)
class _Answer:
    """What the child process hands back."""

    status: str
    plan: tuple[str, ...] = ()
    message: str = ""
    details: dict[str, float] = field(default_factory=dict)


LIFTED_FEATURES = {"UNIVERSAL_CONDITIONS", "FORALL_EFFECTS", "CONDITIONAL_EFFECTS", "HIERARCHICAL_TYPING", "NEGATIVE_CONDITIONS",
                   "DISJUNCTIVE_CONDITIONS", "EQUALITIES", "ACTIONS_COST"}
"""What an engine must read to take a household domain as it is."""


def declared_features(engine_name: str) -> frozenset[Feature]:
    """danli's features, from what the engine declares to unified-planning."""
    kind = engine_features(engine_name)
    found = {Feature.LIFTED_ADL} if kind >= LIFTED_FEATURES else set()
    found |= {f for f, name in ((Feature.CONDITIONAL_EFFECTS, "CONDITIONAL_EFFECTS"), (Feature.NEGATIVE_CONDITIONS, "NEGATIVE_CONDITIONS"),
                                (Feature.DISJUNCTIVE_CONDITIONS, "DISJUNCTIVE_CONDITIONS")) if name in kind}
    if {"ACTIONS_COST", "INT_NUMBERS_IN_ACTIONS_COST"} <= kind:
        found.add(Feature.ACTION_COSTS)
    return frozenset(found)


def engine_parameters(engine_name: str) -> set[str]:
    """The keyword parameters the engine's constructor takes (its options)."""
    engine = engine_class(engine_name)
    return {name for name, p in inspect.signature(engine.__init__).parameters.items()
            if name != "self" and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}


def _log(result: Any) -> str:
    return " ".join(str(m.message) for m in result.log_messages or [])


def _claims_unsolvable(result: Any) -> bool:
    """The engine says there is no plan, and its log shows no crash (up-enhsp reads "no plan" as unsolvable, even after
    an exception)."""
    from unified_planning.engines import PlanGenerationResultStatus as Status

    log = _log(result)
    return result.status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY) and not ("Exception" in log or "Grammar is violated" in log)


def _solve_once(engine_name: str, params: dict[str, Any], problem: unified_planning.model.Problem, timeout_s: float) -> Any:
    from unified_planning.shortcuts import OneshotPlanner

    quiet_environment()
    with OneshotPlanner(name=engine_name, params=params) as planner, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "does not support timeout" and the like: the sandbox enforces the limit
        return planner.solve(problem, timeout=max(0.01, timeout_s))


def _solve_checked(engine_name: str, params: dict[str, Any], complete_params: dict[str, Any] | None,
                   problem: unified_planning.model.Problem, deadline: float, notes: list[str]) -> Any:
    """The engine's result; where it claims unsolvable and `complete_params` are given, the result of the engine's
    complete search in the time left instead: a search that prunes (ENHSP's helpful actions) calls the pruned space
    exhausted "unsolvable", which is no proof."""
    result = _solve_once(engine_name, params, problem, deadline - time.perf_counter())
    if complete_params is None or not _claims_unsolvable(result):
        return result
    notes.append(f"{engine_name} with {_options(params)} claimed {result.status.name.lower()}, "
                 f"so its complete search ({_options(complete_params)}) ran in the time left")
    return _solve_once(engine_name, complete_params, problem, deadline - time.perf_counter())


def _options(params: dict[str, Any]) -> str:
    return " ".join(f"{value}" if key == "params" else f"{key}={value}" for key, value in params.items()) or "its defaults"


def _answer(engine_name: str, result: Any, steps: Any, notes: list[str], details: dict[str, float]) -> _Answer:
    """The engine's result as an answer; `steps(plan)` maps a plan to `(action arg ...)` strings of the original problem."""
    from unified_planning.engines import PlanGenerationResultStatus as Status

    status = result.status
    log = _log(result)
    if status in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY):
        return _Answer("solved", tuple(steps(result.plan)), "; ".join(notes), details)
    if status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY):
        if not _claims_unsolvable(result):
            return _Answer("error", message=f"{engine_name} failed without a plan and reported {status.name.lower()}: {_tail(log)}",
                           details=details)
        return _Answer("unsolvable", message="; ".join([f"{engine_name}: {status.name.lower()}", *notes]), details=details)
    if status == Status.TIMEOUT:
        return _Answer("timeout", message=f"{engine_name} timed out", details=details)
    if status == Status.MEMOUT:
        return _Answer("memout", message=f"{engine_name} ran out of memory", details=details)
    return _Answer("error", message=f"{engine_name}: {status.name.lower()} {_tail(log)}".strip(), details=details)


def _tail(log: str) -> str:
    return " ".join(log.split())[-300:]


def _fit_java(memory_mb: int) -> None:
    """Give a Java engine (ENHSP) a heap that fits the child's address-space limit: by default the JVM reserves a
    quarter of the machine's memory and fails to start under the limit ("Native memory allocation failed"); and no
    `hsperfdata_USER` folder in /tmp (its performance counters)."""
    crash_log = os.path.join(tempfile.gettempdir(), "danli-java-crash-%p.log")  # not hs_err_pid*.log in the working folder
    os.environ.setdefault("JAVA_TOOL_OPTIONS", f"-Xmx{memory_mb // 2}m -XX:ReservedCodeCacheSize=64m -XX:CompressedClassSpaceSize=64m "
                                               f"-XX:ErrorFile={crash_log} -XX:-UsePerfData")


ENGINE_LOGS = ("aries-*",)
"""The logs engines write into the scratch folder (up-aries: its gRPC server's output, the only trace of a crash
of the server, which the client reports as `_InactiveRpcError`)."""


OUT_OF_MEMORY = ("memory allocation of",)
"""What an engine's log says when it ran out of memory (a Rust server such as aries' aborts with "memory
allocation of N bytes failed" at the solve's address-space limit, and its client then sees a closed socket)."""


def failure_status(kind: FailureKind, log: str) -> str:
    """`memout` for a child that ran out of memory, or whose engine's log says it did; `error` otherwise."""
    return "memout" if kind is FailureKind.MEMORY or any(m in log for m in OUT_OF_MEMORY) else "error"


def engine_log_tail(scratch: str, chars: int = 400) -> str:
    """`; its log ends: ...` with the end of the engine's own log in `scratch`, or "" where it left none."""
    tails = []
    for pattern in ENGINE_LOGS:
        for path in sorted(Path(scratch).glob(pattern)):
            text = " ".join(path.read_text(errors="replace").split())
            if text:
                tails.append(text[-chars:])
    return f"; its log ends: {' | '.join(tails)}" if tails else ""


def _use_scratch(scratch: str) -> None:
    """Send the engine's temporary files to `scratch`, and run it there, a folder the parent removes whatever becomes
    of this child: up-aries leaves its server's log as `aries-PORT.*` in the temporary folder, a killed PDDL engine
    its working folder, and a killed SymK its `output.sas` in the current folder."""
    os.environ["TMPDIR"] = scratch
    tempfile.tempdir = scratch
    os.chdir(scratch)


def _solve_ground_in_child(engine_name: str, params: dict[str, Any], complete_params: dict[str, Any] | None, reads: frozenset[Feature],
                           domain: Domain, problem: Problem, timeout_s: float, memory_mb: int, scratch: str) -> _Answer:
    """danli's grounding, compiled for what the engine `reads`, solved by the engine, mapped back."""
    _use_scratch(scratch)
    _fit_java(memory_mb)
    start = time.perf_counter()
    task = Grounder(domain, problem).ground()
    if isinstance(task.goal, bool):
        ground_s = time.perf_counter() - start
        return _Answer("solved", message="the goal already holds", details={"ground_s": ground_s}) if task.goal else \
            _Answer("unsolvable", message="the goal needs static facts that are false", details={"ground_s": ground_s})
    try:
        compiled = compile_ground(task, reads)
    except SplitTooLarge as error:
        return _Answer("unsupported", message=f"{engine_name} reads no conditional effects, and {error}")
    ground_s = time.perf_counter() - start
    up_problem = to_up_ground_problem(compiled)
    up_s = time.perf_counter() - start - ground_s
    notes = list(compiled.notes)
    result = _solve_checked(engine_name, params, complete_params, up_problem, start + timeout_s, notes)
    details = {"ground_s": ground_s, "up_problem_s": up_s, "search_s": time.perf_counter() - start - ground_s - up_s,
               "actions": float(len(compiled.actions))}
    return _answer(engine_name, result, lambda plan: compiled.lifted_plan([a.action.name for a in plan.actions]), notes, details)


def _solve_lifted_in_child(engine_name: str, params: dict[str, Any], complete_params: dict[str, Any] | None, domain_pddl: str,
                           problem_pddl: str, timeout_s: float, memory_mb: int, scratch: str) -> _Answer:
    """The lifted problem through unified-planning's reader and compilers (exponential on household domains)."""
    from unified_planning.engines import CompilationKind
    from unified_planning.shortcuts import Compiler

    start = time.perf_counter()
    _use_scratch(scratch)
    _fit_java(memory_mb)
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
        return _Answer("unsupported", message=message)
    result = _solve_checked(engine_name, params, complete_params, problem, start + timeout_s, notes)

    def steps(plan: Any) -> list[str]:
        for back in reversed(maps):
            plan = plan.replace_action_instances(back)
        return [f"({a.action.name} {' '.join(str(p) for p in a.actual_parameters)})".replace(" )", ")") for a in plan.actions]
    return _answer(engine_name, result, steps, notes, {})


ROUTES = ("ground", "lifted")
COSTS = ("keep", "drop")
"""`drop`: plan without the action costs even where the engine reads them (a valid plan, not a cheap one)."""


class UnifiedPlanningPlanner:
    """Any unified-planning engine by name, e.g. `symk`, `enhsp` or `pyperplan`: by default on danli's grounding,
    compiled for the features the engine declares (`route="lifted"`: unified-planning's own compilers)."""

    def __init__(self, name: str, engine: str, params: dict[str, Any] | None = None, memory_mb: int = 4096,
                 route: str = "ground", costs: str = "keep", complete_params: dict[str, Any] | None = None) -> None:
        """`complete_params`: the engine's options for a complete search, run in the time left where the search of
        `params` claims unsolvable (it may prune, as ENHSP's helpful actions do)."""
        for option, value, known in (("route", route, ROUTES), ("costs", costs, COSTS)):
            if value not in known:
                raise PlannerError(f"planner `{name}`: unknown {option} `{value}`; known: {', '.join(known)}")
        if route == "lifted" and costs == "drop":
            raise PlannerError(f"planner `{name}`: costs=drop is for the ground route; the lifted route keeps what the engine reads")
        self.name = name
        self.engine = engine
        self.params = params or {}
        self.memory_mb = memory_mb
        self.route_name = route
        self.costs = costs
        self.complete_params = complete_params

    def supported_features(self) -> frozenset[Feature]:
        return declared_features(self.engine)

    def reads(self) -> frozenset[Feature]:
        """What the ground route hands the engine: its declaration, less the costs when they are dropped."""
        return self.supported_features() - ({Feature.ACTION_COSTS} if self.costs == "drop" else set())

    def route(self) -> Route:
        return Route(RouteKind.LIFTED_UP) if self.route_name == "lifted" else ground_route(self.reads())

    def solve(self, task: PlanningTask, timeout_s: float) -> PlannerOutcome:
        start = time.perf_counter()
        scratch = tempfile.mkdtemp(prefix="danli-up-")
        if self.route_name == "lifted":
            job: tuple[Any, tuple[Any, ...]] = (_solve_lifted_in_child, (self.engine, self.params, self.complete_params, task.domain_pddl,
                                                                      task.problem_pddl, timeout_s, self.memory_mb, scratch))
        else:
            job = (_solve_ground_in_child, (self.engine, self.params, self.complete_params, self.reads(), task.domain, task.problem,
                                            timeout_s, self.memory_mb, scratch))
        try:
            answer = run_isolated(job[0], job[1], timeout_s, self.memory_mb)
        except SandboxFailure as failure:
            if failure.kind is FailureKind.TIMEOUT:
                return PlannerOutcome("timeout", plan_s=time.perf_counter() - start,
                                      message=f"{self.name} ran past {timeout_s:g} s and was killed{engine_log_tail(scratch)}")
            log = engine_log_tail(scratch)
            status = failure_status(failure.kind, log)
            flat = " ".join(str(failure).split())[:300]  # one line: a comparison's record keeps only the first
            return PlannerOutcome(status, plan_s=time.perf_counter() - start, message=f"{self.name}: {flat}{log}")
        else:
            if answer.status in ("error", "memout"):
                answer = _Answer(answer.status, answer.plan, answer.message + engine_log_tail(scratch), answer.details)
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
        return PlannerOutcome(answer.status, answer.plan, None, time.perf_counter() - start, answer.message, answer.details)
