"""Planners by name: the built-in Fast Downward configurations, unified-planning engines, and custom
planners named as `package.module:Class` or registered under the entry-point group `danli.planners`."""

from __future__ import annotations

import importlib
import importlib.util
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from importlib.metadata import entry_points

from danli_plan.errors import PlannerError, did_you_mean
from danli_plan.planners.base import Planner

DEFAULT_PLANNER = "fast-downward"


@dataclass(frozen=True)
class PlannerInfo:
    """A named planner: how to build it, which package provides it, what it is."""

    name: str
    description: str
    package: str
    module: str
    """The import that tells whether the package is installed."""
    factory: Callable[..., Planner]
    """Builds the planner; keyword arguments are the options of `NAME@key=value`."""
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
        except Exception as error:  # a broken third-party package must not break the registry
            return f"fails to import ({type(error).__name__}: {error})"
        return None


def _fd(name: str, search: str, grounder: str = "danli") -> Callable[..., Planner]:
    def build(**options: str) -> Planner:
        from danli_plan.planners.fd_planner import GROUNDERS, FastDownwardPlanner

        _known(name, options, {"search", "grounder"})
        chosen = options.get("grounder", grounder)
        if chosen not in GROUNDERS:
            raise PlannerError(f"planner `{name}`: unknown grounder `{chosen}`; known: {', '.join(GROUNDERS)}")
        return FastDownwardPlanner(name, options.get("search", search), chosen)
    return build


def _up(name: str, engine: str, params: dict[str, str] | None = None) -> Callable[..., Planner]:
    def build(**options: str) -> Planner:
        from danli_plan.planners.up_bridge import UnifiedPlanningPlanner

        return UnifiedPlanningPlanner(name, engine, {**(params or {}), **options})
    return build


def _known(name: str, options: dict[str, str], known: set[str]) -> None:
    unknown = sorted(set(options) - known)
    if unknown:
        raise PlannerError(f"planner `{name}`: unknown option `{unknown[0]}`{did_you_mean(unknown[0], known)}; "
                           f"known: {', '.join(sorted(known))}")


def _builtin() -> dict[str, PlannerInfo]:
    from danli_plan.planners import fast_downward as fd

    entries = [
        PlannerInfo("fast-downward", "Fast Downward lama-first (approximate negative axioms) on danli's grounding: the default, fast, not optimal",
                    "up-fast-downward", "up_fast_downward", _fd("fast-downward", fd.LAMA_FIRST), "fast-downward"),
        PlannerInfo("fast-downward-translator", "the same search on Fast Downward's own translator (slower on household domains)",
                    "up-fast-downward", "up_fast_downward", _fd("fast-downward-translator", fd.LAMA_FIRST, "translator"), "fast-downward"),
        PlannerInfo("fast-downward-opt", "Fast Downward, A* with h^max: optimal, as DANLI ran it",
                    "up-fast-downward", "up_fast_downward", _fd("fast-downward-opt", fd.ASTAR_HMAX), "fast-downward-opt"),
        PlannerInfo("fast-downward-blind", "Fast Downward, blind A*: optimal, a baseline",
                    "up-fast-downward", "up_fast_downward", _fd("fast-downward-blind", fd.ASTAR_BLIND), "fast-downward-opt"),
        PlannerInfo("up-fast-downward", "Fast Downward through unified-planning's own engine (its default configuration)",
                    "up-fast-downward", "up_fast_downward", _up("up-fast-downward", "fast-downward"), "fast-downward"),
        PlannerInfo("symk", "SymK symbolic search (satisficing)", "up-symk", "up_symk", _up("symk", "symk"), "symk"),
        PlannerInfo("symk-opt", "SymK symbolic search (optimal)", "up-symk", "up_symk", _up("symk-opt", "symk-opt"), "symk-opt"),
        PlannerInfo("enhsp", "ENHSP with sat-hmrphj (Java)", "up-enhsp", "up_enhsp",
                    _up("enhsp", "enhsp", {"params": "-planner sat-hmrphj"}), "enhsp"),
        PlannerInfo("pyperplan", "pyperplan, in Python (after compiling away ADL features; on household domains that compilation can outlast the time-out)", "up-pyperplan", "up_pyperplan",
                    _up("pyperplan", "pyperplan"), "pyperplan"),
        PlannerInfo("lpg", "LPG local search (after compiling away ADL features; on household domains that compilation can outlast the time-out)", "up-lpg", "up_lpg", _up("lpg", "lpg"), "lpg"),
        PlannerInfo("aries", "Aries (after compiling away ADL features)", "up-aries", "up_aries", _up("aries", "aries"), "aries"),
        PlannerInfo("tamer", "Tamer (after compiling away ADL features; on household domains that compilation can outlast the time-out)", "up-tamer", "up_tamer", _up("tamer", "tamer"), "tamer"),
    ]
    return {e.name: e for e in entries}


def planner_infos() -> dict[str, PlannerInfo]:
    """Built-in planners and those registered through the `danli.planners` entry-point group."""
    infos = _builtin()
    for entry in entry_points(group="danli.planners"):
        infos.setdefault(entry.name, PlannerInfo(entry.name, f"registered by {entry.value}", entry.dist.name if entry.dist else "?",
                                                 entry.module, _custom(entry.value, entry.name)))
    return infos


def get_planner(spec: str = DEFAULT_PLANNER) -> Planner:
    """A planner by registered name or `package.module:Class`, with options as `NAME@key=value@...`
    (`fast-downward@search=astar(blind())`); a clear PlannerError otherwise."""
    name, options = parse_planner_spec(spec)
    if ":" in name:
        return _custom(name, name)(**options)
    infos = planner_infos()
    info = infos.get(name)
    if info is None:
        raise PlannerError(f"unknown planner `{name}`{did_you_mean(name, infos)}; known: {', '.join(infos)} "
                           "(or name a class as package.module:Class)")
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


def _custom(spec: str, name: str) -> Callable[..., Planner]:
    def build(**options: str) -> Planner:
        module_name, _, attribute = spec.partition(":")
        try:
            module = importlib.import_module(module_name)
        except ImportError as error:
            raise PlannerError(f"planner `{spec}`: cannot import module `{module_name}` ({error}); check the name and PYTHONPATH") from None
        target = getattr(module, attribute, None)
        if target is None:
            raise PlannerError(f"planner `{spec}`: module `{module_name}` has no `{attribute}`{did_you_mean(attribute, dir(module))}")
        if isinstance(target, type) and _is_up_engine(target):
            from danli_plan.planners.up_bridge import UnifiedPlanningPlanner, register_engine

            return UnifiedPlanningPlanner(spec, register_engine(spec, module_name, attribute), options)
        try:
            planner = target(**options) if isinstance(target, type) else target
        except TypeError as error:
            raise PlannerError(f"planner `{spec}`: cannot build it with options {options}: {error}") from None
        if not isinstance(planner, Planner):
            raise PlannerError(f"planner `{spec}`: expected a class with `name` and `solve(task, timeout_s)` (the danli Planner protocol), "
                               f"found {type(planner).__name__}")
        return planner
    return build


def _is_up_engine(cls: type) -> bool:
    """Whether `cls` is a unified-planning engine class (checked without importing it eagerly)."""
    if not any(base.__module__.startswith("unified_planning") for base in cls.__mro__):
        return False
    from unified_planning.engines import Engine

    return issubclass(cls, Engine)
