"""`danli domain check`: everything that can be found wrong with a domain before planning with it.

Checks, in order: danli's parser (syntax, undeclared names, arities, type cycles, several parents),
unified-planning's reader, Fast Downward's translator, predicates no action uses, the folder's
ontology.json and planning.json, actions that can never apply from the example world states (relaxed
reachability with danli's grounder), and which installed planners support the domain's features.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

from danli_plan.domain import DomainSpec
from danli_plan.errors import DanliError, PDDLError
from danli_plan.files import read_text
from danli_plan.pddl.parser import parse_domain
from danli_plan.pddl.syntax import Action, And, Atom, Domain, Effect, ForallEffect, Formula, Imply, Literal, Not, Or, Quantified, When

LOG = logging.getLogger(__name__)
LEVELS = ("error", "warning", "info")


@dataclass(frozen=True)
class Finding:
    level: str
    message: str
    """Starts with `file:line:col:` where the finding has a place."""


@dataclass
class DomainCheck:
    findings: list[Finding] = field(default_factory=list)
    planners: dict[str, str] = field(default_factory=dict)
    """Planner name -> `supported`, or what it lacks and the compilations that would make it work."""

    def add(self, level: str, message: str) -> None:
        self.findings.append(Finding(level, message))

    @property
    def exit_status(self) -> int:
        """0 clean, 1 warnings, 2 errors."""
        levels = {f.level for f in self.findings}
        return 2 if "error" in levels else 1 if "warning" in levels else 0


def check_domain(path: Path, examples: list[Path] | None = None, planners: bool = True) -> DomainCheck:
    """Check a domain folder (domain.pddl with ontology.json and planning.json) or a bare domain.pddl.

    `examples` are world states for the reachability check (default: the folder's examples/*.json); the
    first one, compiled, also gives the problem features that decide which planners can run.
    """
    report = DomainCheck()
    folder = path if path.is_dir() else None
    pddl_path = path / "domain.pddl" if folder else path
    try:
        text = read_text(pddl_path, PDDLError, "PDDL domain", "expected a domain folder or a domain.pddl file")
    except DanliError as error:
        report.add("error", str(error))
        return report
    domain = None
    try:
        domain = parse_domain(text, str(pddl_path))
    except DanliError as error:
        report.add("error", str(error))
    name = domain.name if domain else _domain_name(text)
    minimal = f"(define (problem check) (:domain {name}) (:init) (:goal (and)) (:metric minimize (total-cost)))"
    if domain is not None and "total-cost" not in domain.functions:
        minimal = minimal.replace(" (:metric minimize (total-cost))", "")
    features = _unified_planning(text, minimal, pddl_path, report)
    _fast_downward(text, minimal, pddl_path, report)
    if domain is None:
        return report
    _unused_predicates(domain, report)
    if folder is not None and (folder / "planning.json").is_file():
        if examples is None:
            examples = sorted((folder / "examples").glob("*.json"))
        features = _folder(folder, domain, examples, report) or features
    if planners and features is not None:
        report.planners = planner_support(features)
    return report


def _unified_planning(text: str, problem: str, path: Path, report: DomainCheck) -> set[str] | None:
    """The features of an empty problem as unified-planning reads it, or None when it cannot read the domain."""
    from danli_plan.planners.up_bridge import to_up_problem

    try:
        return set(to_up_problem(text, problem).kind.features)
    except Exception as error:  # noqa: BLE001 - any reader failure is a finding, not a crash
        report.add("error", f"{path}: unified-planning cannot read it: {str(error).splitlines()[0] if str(error) else type(error).__name__}")
        return None


def _fast_downward(text: str, problem: str, path: Path, report: DomainCheck) -> None:
    from danli_plan.planners.fast_downward import ASTAR_BLIND, run_fast_downward

    result = run_fast_downward(text, problem, ASTAR_BLIND, timeout_s=60)
    if result.status == "error" and result.search_s == 0.0:
        report.add("error", f"{path}: Fast Downward's translator cannot read it: "
                            f"{result.message.strip().splitlines()[-1] if result.message.strip() else 'no message'}")


def _domain_name(text: str) -> str:
    words = text.replace("(", " ").replace(")", " ").split()
    return words[words.index("domain") + 1] if "domain" in words[:-1] else "unknown"


def _unused_predicates(domain: Domain, report: DomainCheck) -> None:
    used: set[str] = set()
    for action in domain.actions.values():
        used |= _predicates_of(action)
    for name in domain.predicates:
        if name not in used:
            line, col = domain.locations.get(name, (0, 0))
            report.add("warning", f"{domain.source}:{line}:{col}: predicate `{name}` is never used by an action; "
                                  "remove it, or use it in a precondition or effect")


def _predicates_of(action: Action) -> set[str]:
    found: set[str] = set()

    def formula(f: Formula) -> None:
        if isinstance(f, Atom):
            found.add(f.predicate)
        elif isinstance(f, Not):
            formula(f.formula)
        elif isinstance(f, (And, Or)):
            for p in f.parts:
                formula(p)
        elif isinstance(f, Imply):
            formula(f.condition)
            formula(f.consequence)
        elif isinstance(f, Quantified):
            formula(f.formula)

    def effects(es: tuple[Effect, ...]) -> None:
        for e in es:
            if isinstance(e, Literal):
                found.add(e.atom.predicate)
            elif isinstance(e, When):
                formula(e.condition)
                effects(e.effects)
            elif isinstance(e, ForallEffect):
                effects(e.effects)

    formula(action.precondition)
    effects(action.effects)
    return found


def _folder(folder: Path, domain: Domain, examples: list[Path], report: DomainCheck) -> set[str] | None:
    """ontology.json and planning.json against the domain, and reachability from the examples; the
    features of the first example's problem."""
    from danli_plan.domain import load_domain

    try:
        spec = load_domain(folder.resolve())
    except DanliError as error:
        report.add("error", str(error))
        return None
    for state in spec.ontology.states:
        if state.lower() not in domain.predicates:
            report.add("info", f"{folder / 'ontology.json'}: states.{state}: not a predicate of domain.pddl: world states "
                               "may set it and the planner ignores it (declare it to plan with it)")
    return _reachability(folder, spec, examples, report)


def _reachability(folder: Path, spec: DomainSpec, examples: list[Path], report: DomainCheck) -> set[str] | None:
    from danli_plan.compiler import compile_problem
    from danli_plan.pddl.grounder import Grounder
    from danli_plan.world_io import load_world

    if not examples:
        report.add("info", f"{folder}: no example world states (examples/*.json or --examples): cannot check which actions can apply")
        return None
    applicable: set[str] = set()
    features = None
    for path in examples:
        try:
            world = load_world(path, spec.ontology)
        except DanliError as error:
            report.add("error", str(error))
            continue
        compiled = compile_problem(spec, world, [], prune=False)
        if features is None:
            try:
                features = set(compile_problem(spec, world, []).to_unified_planning().kind.features)
            except Exception as error:  # noqa: BLE001 - the reader's failure is a finding
                report.add("error", f"{path}: unified-planning cannot read the compiled problem: {error}")
        applicable |= {a.name.split()[0] for a in Grounder(spec.pddl, compiled.problem).ground().actions}
    for name, action in spec.pddl.actions.items():
        if name not in applicable:
            report.add("warning", f"{spec.pddl.source}:{action.line}:1: action `{action.display_name}` can never apply in "
                                  f"any of the {len(examples)} example world state(s) (relaxed reachability); check its preconditions")
    return features


def planner_support(features: set[str]) -> dict[str, str]:
    """For each installed planner: the route the domain's problems take to it (danli grounds them for every
    planner but `fast-downward-translator` and a planner asked for `route=lifted`), or what unified-planning's
    compilers must remove on the lifted route."""
    from danli_plan.planners import planner_infos
    from danli_plan.planners.features import RouteKind, route_of
    from danli_plan.planners.up_bridge import COMPILATIONS, COST_FEATURES, engine_features

    result = {}
    for info in planner_infos().values():
        if not info.installed() or info.engine is None:
            continue
        route = route_of(info.factory())
        if route is not None and route.kind is not RouteKind.FD_TRANSLATOR:
            result[info.name] = f"supported: {route.describe()}"
            continue
        missing = features - engine_features(info.engine) - {"REAL_NUMBERS_IN_ACTIONS_COST"}
        if not missing:
            result[info.name] = "supported"
            continue
        fixes = [kind.lower() for kind, covered in COMPILATIONS if missing & covered]
        uncovered = missing - set().union(*(covered for _, covered in COMPILATIONS)) - COST_FEATURES
        notes = [f"lacks {', '.join(sorted(f.lower() for f in missing))}"]
        if missing & COST_FEATURES:
            notes.append("action costs are ignored")
        if fixes:
            notes.append(f"danli compiles with {', '.join(fixes)} first (conditional-effect removal can blow up)")
        if uncovered:
            notes.append(f"nothing removes {', '.join(sorted(f.lower() for f in uncovered))}: unsupported")
        result[info.name] = "; ".join(notes)
    return result
