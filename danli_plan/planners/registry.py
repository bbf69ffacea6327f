"""Planners by name: the built-in Fast Downward configurations, unified-planning engines, and custom
planners named as `package.module:Class` or registered under the entry-point group `danli.planners`
(the `PLANNERS` registry of danli_plan.registry, with options, package hints and unified-planning engines)."""

from __future__ import annotations

import importlib
import importlib.util
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from importlib.metadata import EntryPoint
from typing import Any

from danli_plan.errors import PlannerError, did_you_mean
from danli_plan.planners.base import Planner
from danli_plan.registry import Entry, Registry

DEFAULT_PLANNER = "fast-downward"
REFERENCE_PLANNER = "fast-downward-first"
"""The planner of the episode generator's oracle: no time budget inside its search (the default's anytime
phases stop on the clock), so a generated episode is the same file on any machine, under any load."""
DEFAULT_INLINE_S = 0.05
"""The default planner's time for the in-process optimal search before it hands a task to Fast Downward."""
DEFAULT_PHASE_S = 0.01
"""The default planner's time for each of anytime LAMA's phases after the first (50, 20 and 10 ms gave the same
plans within 0.1% on the plan-quality benchmark's 60 problems; 10 ms takes 20 to 35 ms less on the largest subgoals)."""
DEFAULT_WEIGHTS = (5, 3)
"""The weights of the default's weighted-A* phases: LAMA's w = 2 and 1 cost 60% more p95 time for 0.5% of cost."""


@dataclass(frozen=True)
class PlannerInfo(Entry[Planner]):
    """A named planner: how to build it (the factory's keyword arguments are the options of `NAME@key=value`),
    which package provides it, what it is."""

    package: str = "?"
    module: str = ""
    """The import that tells whether the package is installed."""
    engine: str | None = None
    """The unified-planning engine behind it, whose declared features `danli planners` lists."""

    def installed(self) -> bool:
        return self.import_error() is None

    def import_error(self) -> str | None:
        """Why the package cannot be used (not installed, or it fails to import), or None when it can."""
        if importlib.util.find_spec(self.module) is None:
            return "is not installed"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                importlib.import_module(self.module)
        except Exception as error:  # noqa: BLE001 - a broken third-party package must not break the registry
            return f"fails to import ({type(error).__name__}: {error})"
        return None


def _fd(name: str, search: str, grounder: str = "danli", inline_s: float = 0.0, phase_s: float | None = None) -> Callable[..., Planner]:
    """Fast Downward on `search`; with `phase_s`, the search is anytime LAMA and `@phase_s=` sets its phases' time."""
    def build(**options: str) -> Planner:
        from danli_plan.planners import fast_downward as fd
        from danli_plan.planners.fd_planner import GROUNDERS, HEAD_START_S, FastDownwardPlanner

        _known(name, options, {"search", "grounder", "inline_s", "head_start_s"} | ({"phase_s"} if phase_s is not None else set()))
        chosen = options.get("grounder", grounder)
        if chosen not in GROUNDERS:
            raise PlannerError(f"planner `{name}`: unknown grounder `{chosen}`; known: {', '.join(GROUNDERS)}")
        chosen_search = search
        if phase_s is not None and "phase_s" in options:
            chosen_search = fd.lama_anytime(_seconds(name, "phase_s", options["phase_s"], phase_s), DEFAULT_WEIGHTS)
        return FastDownwardPlanner(name, options.get("search", chosen_search), chosen,
                                   inline_s=_seconds(name, "inline_s", options.get("inline_s"), inline_s),
                                   head_start_s=_seconds(name, "head_start_s", options.get("head_start_s"), HEAD_START_S))
    return build


def _seconds(name: str, key: str, text: str | None, default: float) -> float:
    if text is None:
        return default
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not value >= 0:
        raise PlannerError(f"planner `{name}`: option `{key}` expects seconds (a number >= 0, 0 for none), found `{text}`")
    return value


GROUND_TRANSLATE_OPTIONS = ("--invariant-generation-max-candidates", "0")
"""For Fast Downward's translator inside up-fast-downward and SymK on danli's ground route: its invariant
synthesis, quadratic in the action schemas, takes seconds on a ground problem (every action a schema of its own:
10.7 s of 10.8 s for 270 actions) and finds only complement pairs there; without it the task is the same."""
_SYMK_GROUND = {"symk_translate_options": list(GROUND_TRANSLATE_OPTIONS)}


def _up(name: str, engine: str, params: dict[str, Any] | None = None, ground_params: dict[str, Any] | None = None,
        costs: str = "keep", complete_params: dict[str, Any] | None = None) -> Callable[..., Planner]:
    """A unified-planning engine; `ground_params` are added on danli's ground route only; `complete_params` replace
    `params` where their search claims unsolvable, unless the options set them."""
    def build(**options: str) -> Planner:
        from danli_plan.planners.up_bridge import UnifiedPlanningPlanner, engine_parameters

        _known(name, options, engine_parameters(engine) | {"route", "costs"})
        route = options.pop("route", "ground")
        chosen_costs = options.pop("costs", costs if route == "ground" else "keep")
        chosen = {**(params or {}), **((ground_params or {}) if route == "ground" else {}), **options}
        complete = None if complete_params is None or set(complete_params) & set(options) else {**chosen, **complete_params}
        return UnifiedPlanningPlanner(name, engine, chosen, route=route, costs=chosen_costs, complete_params=complete)
    return build


def _known(name: str, options: dict[str, str], known: set[str]) -> None:
    unknown = sorted(set(options) - known)
    if unknown:
        raise PlannerError(f"planner `{name}`: unknown option `{unknown[0]}`{did_you_mean(unknown[0], known)}; "
                           f"known: {', '.join(sorted(known))}")


def _builtin() -> list[PlannerInfo]:
    from danli_plan.planners import fast_downward as fd
    from danli_plan.planners.fd_planner import HEAD_START_S

    entries = [
        PlannerInfo("fast-downward", "the default: on danli's grounding, a small task is solved optimally in this process (A* h^max, "
                                     f"inline_s={DEFAULT_INLINE_S:g}; Fast Downward races it after head_start_s={HEAD_START_S:g}), a larger one by "
                                     "Fast Downward's anytime LAMA (then w = "
                                     f"{', '.join(map(str, DEFAULT_WEIGHTS))}, each phase {DEFAULT_PHASE_S:g} s at most)",
                    _fd("fast-downward", fd.lama_anytime(DEFAULT_PHASE_S, DEFAULT_WEIGHTS), inline_s=DEFAULT_INLINE_S,
                        phase_s=DEFAULT_PHASE_S),
                    "up-fast-downward", "up_fast_downward", "fast-downward"),
        PlannerInfo("fast-downward-first", "Fast Downward lama-first (approximate negative axioms) on danli's grounding: the first plan, "
                                           "fast, not optimal, the same on any machine (no time budget inside); the episode "
                                           "generator's oracle, and the default before issue #19",
                    _fd("fast-downward-first", fd.LAMA_FIRST), "up-fast-downward", "up_fast_downward", "fast-downward"),
        PlannerInfo("fast-downward-translator", "the same search on Fast Downward's own translator (slower on household domains)",
                    _fd("fast-downward-translator", fd.LAMA_FIRST, "translator"), "up-fast-downward", "up_fast_downward", "fast-downward"),
        PlannerInfo("fast-downward-opt", "Fast Downward, A* with h^max: optimal, as DANLI ran it",
                    _fd("fast-downward-opt", fd.ASTAR_HMAX), "up-fast-downward", "up_fast_downward", "fast-downward-opt"),
        PlannerInfo("fast-downward-blind", "Fast Downward, blind A*: optimal, a baseline",
                    _fd("fast-downward-blind", fd.ASTAR_BLIND), "up-fast-downward", "up_fast_downward", "fast-downward-opt"),
        PlannerInfo("up-fast-downward", "Fast Downward through unified-planning's own engine (its default configuration)",
                    _up("up-fast-downward", "fast-downward", ground_params={"fast_downward_translate_options": list(GROUND_TRANSLATE_OPTIONS)}),
                    "up-fast-downward", "up_fast_downward", "fast-downward"),
        PlannerInfo("symk", "SymK symbolic search without the action costs (satisficing: the shortest plan, not the cheapest)",
                    _up("symk", "symk", ground_params=_SYMK_GROUND, costs="drop"), "up-symk", "up_symk", "symk"),
        PlannerInfo("symk-opt", "SymK symbolic search (optimal)", _up("symk-opt", "symk-opt", ground_params=_SYMK_GROUND),
                    "up-symk", "up_symk", "symk-opt"),
        PlannerInfo("enhsp", "ENHSP with sat-hmrphj (Java); where that search, pruned to helpful actions, claims unsolvable, "
                             "sat-hmrp (complete) in the time left",
                    _up("enhsp", "enhsp", {"params": "-planner sat-hmrphj"}, complete_params={"params": "-planner sat-hmrp"}),
                    "up-enhsp", "up_enhsp", "enhsp"),
        PlannerInfo("pyperplan", "pyperplan, in Python: greedy best-first search with h^FF",
                    _up("pyperplan", "pyperplan", {"search": "gbf", "heuristic": "hff"}),
                    "up-pyperplan", "up_pyperplan", "pyperplan"),
        PlannerInfo("lpg", "LPG local search", _up("lpg", "lpg"), "up-lpg", "up_lpg", "lpg"),
        PlannerInfo("aries", "Aries (constraint-based, Rust)", _up("aries", "aries"), "up-aries", "up_aries", "aries"),
        PlannerInfo("tamer", "Tamer", _up("tamer", "tamer"), "up-tamer", "up_tamer", "tamer"),
    ]
    return entries


class PlannerRegistry(Registry[Planner]):
    """The planner registry: entries carry their package; `package.module:Class` may also name a
    unified-planning engine, and a custom planner is built with the options as keyword arguments."""

    def from_entry_point(self, point: EntryPoint) -> PlannerInfo:
        return PlannerInfo(point.name, f"registered by {point.value}", self.custom(point.value),
                           point.dist.name if point.dist else "?", point.module)

    def custom(self, spec: str) -> Callable[..., Planner]:
        def build(**options: str) -> Planner:
            target = self.load(spec)
            if isinstance(target, type) and _is_up_engine(target):
                return _engine_planner(spec, options)
            try:
                planner = target(**options) if isinstance(target, type) else target
            except TypeError as error:
                raise PlannerError(f"planner `{spec}`: cannot build it with options {options}: {error}") from None
            return self.checked(spec, planner)
        return build


PLANNERS = PlannerRegistry("planner", "danli.planners", Planner, "`name` and `solve(task, timeout_s)` (the danli Planner protocol)",
                           _builtin, PlannerError)


def planner_infos() -> dict[str, PlannerInfo]:
    """Built-in planners and those registered through the `danli.planners` entry-point group."""
    return {name: entry for name, entry in PLANNERS.entries().items() if isinstance(entry, PlannerInfo)}


def installed_planners() -> list[str]:
    """The names of every planner that can run here (the built-in ones whose package imports, and registered ones)."""
    return [name for name, info in planner_infos().items() if info.installed()]


def get_planner(spec: str = DEFAULT_PLANNER) -> Planner:
    """A planner by registered name or `package.module:Class`, with options as `NAME@key=value@...`
    (`fast-downward@search=astar(blind())`); a clear PlannerError otherwise."""
    name, options = parse_planner_spec(spec)
    if ":" in name:
        return PLANNERS.custom(name)(**options)
    info = planner_infos().get(name)
    if info is None:
        raise PLANNERS.unknown(name)
    problem = info.import_error()
    if problem is not None:
        raise PlannerError(f"planner `{name}` {problem}: pip install {info.package}")
    planner = info.factory(**options)
    if options:
        planner.name = spec
    return planner


def parse_planner_spec(spec: str) -> tuple[str, dict[str, str]]:
    """`name@key=value@key2=value2` -> (name, {key: value, ...})."""
    name, *parts = spec.split("@")
    options = {}
    for part in parts:
        key, sep, value = part.partition("=")
        if not sep or not key:
            raise PlannerError(f"planner `{spec}`: expected options as `@key=value`, found `@{part}`")
        options[key] = value
    return name, options


def _engine_planner(spec: str, options: dict[str, str]) -> Planner:
    """A planner running the unified-planning engine class `package.module:Class`."""
    from danli_plan.planners.up_bridge import UnifiedPlanningPlanner, register_engine

    module_name, _, attribute = spec.partition(":")
    return UnifiedPlanningPlanner(spec, register_engine(spec, module_name, attribute), options)


def _is_up_engine(cls: type) -> bool:
    """Whether `cls` is a unified-planning engine class (checked without importing it eagerly)."""
    if not any(base.__module__.startswith("unified_planning") for base in cls.__mro__):
        return False
    from unified_planning.engines import Engine

    return issubclass(cls, Engine)
