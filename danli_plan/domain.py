"""A domain folder: `domain.pddl`, `ontology.json` and `planning.json`, loaded into one checked value.

`planning.json` holds everything the compiler must know about a domain (how instances become facts, how
subgoals become goals, which actions search and move), so a new domain needs no Python code.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from danli_plan.errors import OntologyError, did_you_mean
from danli_plan.files import read_json_object, read_text
from danli_plan.ontology import Ontology, load_ontology
from danli_plan.pddl.parser import parse_domain
from danli_plan.pddl.syntax import Domain

BUILTIN_DOMAINS = Path(__file__).resolve().parent.parent / "domains"
SCHEMA_VERSION = 1


@dataclass(frozen=True)
class LiteralTemplate:
    """`not isDirty ?p`: a predicate over variables (`?p` patient, `?d` destination) or names."""

    predicate: str
    args: tuple[str, ...]
    negated: bool = False

    @staticmethod
    def parse(text: str, where: str) -> LiteralTemplate:
        words = text.split()
        negated = bool(words) and words[0] == "not"
        words = words[1:] if negated else words
        if not words:
            raise OntologyError(f"{where}: expected a literal such as `not isDirty ?p`, found `{text}`")
        return LiteralTemplate(words[0], tuple(words[1:]), negated)

    def variables(self) -> set[str]:
        return {a for a in self.args if a.startswith("?")}


@dataclass(frozen=True)
class Rule:
    """A derived initial fact: `head` holds for every binding that satisfies `body` (negation as failure)."""

    head: LiteralTemplate
    body: tuple[LiteralTemplate, ...]


@dataclass(frozen=True)
class Link:
    """A static relation from each instance of `sources` to the nearest instance of `targets`."""

    fact: str
    sources: frozenset[str]
    targets: frozenset[str]
    removes: str | None = None
    """A class fact the target loses (a burner with a knob is not toggled directly)."""


@dataclass(frozen=True)
class PredicateSpec:
    """A subgoal predicate: its goal literals and the tool classes planning it may need."""

    name: str
    goal: tuple[LiteralTemplate, ...]
    tools: tuple[str, ...] = ()
    need: tuple[tuple[str, ...], ...] = ()
    tools_for: dict[str, tuple[str, ...]] = field(default_factory=dict)
    need_for: dict[str, tuple[tuple[str, ...], ...]] = field(default_factory=dict)
    destination: bool = False
    recovery_only: bool = False
    goal_for: dict[str, tuple[LiteralTemplate, ...]] = field(default_factory=dict)
    """Class (or semantic class) of the patient -> goal literals added for it (food goes on a clean dish)."""

    def goal_of(self, patient_classes: Iterable[str], ontology: Ontology) -> tuple[LiteralTemplate, ...]:
        """The goal literals for a patient of these classes: `goal`, then those of each `goal_for` entry whose
        members include every one of the classes."""
        classes = set(patient_classes)
        extra = [t for key, templates in self.goal_for.items() if classes and classes <= set(ontology.members(key)) for t in templates]
        return tuple(dict.fromkeys((*self.goal, *extra)))

    def tools_of(self, patient_class: str) -> tuple[str, ...]:
        return self.tools + self.tools_for.get(patient_class, ())

    def needs_of(self, patient_class: str) -> tuple[tuple[str, ...], ...]:
        return self.need_for.get(patient_class, self.need)


@dataclass(frozen=True)
class PartSpec:
    """One component of a special patient: `count` instances of `class_name` meeting `predicate`."""

    class_name: str
    predicate: str | None = None
    count: int = 1
    on_first: bool = False


@dataclass(frozen=True)
class SliceSpec:
    whole: str
    slice: str
    max: int


@dataclass(frozen=True)
class DomainSpec:
    """Everything about one domain that the compiler, the validator and the command need."""

    name: str
    folder: Path
    pddl: Domain
    pddl_text: str
    ontology: Ontology
    agent_object: str
    agent_type: str
    type_rules: tuple[tuple[str | None, str], ...]
    facts: dict[str, str]
    goto_action: str
    search_action: str
    distance_function: str
    per_metre: float
    distance_offset: float
    unknown_distance: float
    class_facts: dict[str, frozenset[str]]
    links: tuple[Link, ...]
    derived: tuple[Rule, ...]
    free_surfaces: tuple[str, ...]
    tools_per_class: int
    slices: dict[str, SliceSpec]
    slice_predicate: str | None
    predicates: dict[str, PredicateSpec]
    predicate_aliases: dict[str, str]
    special_patients: dict[str, tuple[PartSpec, ...]]

    def type_of(self, class_name: str) -> str:
        """The PDDL type of an instance of `class_name` (first matching affordance rule)."""
        for affordance, type_name in self.type_rules:
            if affordance is None or self.ontology.affords(class_name, affordance):
                return type_name
        return "object"

    def whole_of(self, slice_class: str) -> SliceSpec | None:
        return next((s for s in self.slices.values() if s.slice == slice_class), None)

    def fact(self, role: str) -> str:
        return self.facts[role]

    def classes_of(self, role: str) -> frozenset[str]:
        """The classes of the class fact that plays `role` in `facts` (`single_slot`: the receptacles that hold one
        thing); none when the domain gives the role no fact."""
        return self.class_facts.get(self.facts.get(role, ""), frozenset())


def find_domain(name_or_path: str | Path) -> Path:
    """A domain folder given as a path or as the name of a built-in domain (`teach`)."""
    path = Path(name_or_path)
    if (path / "domain.pddl").is_file():
        return path
    builtin = BUILTIN_DOMAINS / str(name_or_path)
    if (builtin / "domain.pddl").is_file():
        return builtin
    known = sorted(p.name for p in BUILTIN_DOMAINS.glob("*") if (p / "domain.pddl").is_file())
    raise OntologyError(f"{name_or_path}: not a domain folder (no domain.pddl there) and not a built-in domain; "
                        f"built-in: {', '.join(known) or 'none'}{did_you_mean(str(name_or_path), known)}")


@lru_cache(maxsize=8)
def load_domain(name_or_path: str | Path = "teach") -> DomainSpec:
    """Load and check a domain folder; cached, since parsing is done once per process."""
    folder = find_domain(name_or_path)
    pddl_path = folder / "domain.pddl"
    text = read_text(pddl_path, OntologyError, "PDDL domain")
    pddl = parse_domain(text, str(pddl_path))
    ontology = load_ontology(folder / "ontology.json")
    plan_path = folder / "planning.json"
    data = read_json_object(plan_path, OntologyError, "planning settings", "a domain folder needs planning.json")
    return _build(folder, pddl, text, ontology, data, _Where(str(plan_path), pddl, ontology))


class _Where:
    """Checks names in planning.json against the PDDL domain and the ontology."""

    def __init__(self, source: str, pddl: Domain, ontology: Ontology) -> None:
        self.source, self.pddl, self.ontology = source, pddl, ontology

    def predicate(self, name: str, path: str) -> str:
        if name.lower() not in self.pddl.predicates:
            raise OntologyError(f"{self.source}: {path}: `{name}` is not a predicate of the domain{did_you_mean(name.lower(), self.pddl.predicates)}")
        return name

    def classes(self, names: list[str], path: str) -> tuple[str, ...]:
        for n, name in enumerate(names):
            if not self.ontology.has_class(name):
                raise OntologyError(f"{self.source}: {path}[{n}]: unknown class `{name}`{did_you_mean(name, self.ontology.classes)}")
        return tuple(names)

    def literal(self, text: str, path: str) -> LiteralTemplate:
        template = LiteralTemplate.parse(text, f"{self.source}: {path}")
        self.predicate(template.predicate, path)
        return template


def _build(folder: Path, pddl: Domain, text: str, ontology: Ontology, data: dict[str, Any], w: _Where) -> DomainSpec:
    if data.get("schema_version") != SCHEMA_VERSION:
        raise OntologyError(f"{w.source}: schema_version: expected {SCHEMA_VERSION}, found {data.get('schema_version')!r}")
    facts = {role: w.predicate(name, f"facts.{role}") for role, name in data.get("facts", {}).items()}
    for role in ("at", "holding", "observed", "dummy", "parent"):
        if role not in facts:
            raise OntologyError(f"{w.source}: facts.{role}: missing; the compiler needs the predicate for this role")
    class_facts: dict[str, frozenset[str]] = {}
    for fact, rule in data.get("class_facts", {}).items():
        w.predicate(fact, f"class_facts.{fact}")
        if "affordance" in rule:
            class_facts[fact] = frozenset(c for c, cls in ontology.classes.items() if rule["affordance"] in cls.affordances)
        else:
            class_facts[fact] = frozenset(w.classes(rule.get("classes", []), f"class_facts.{fact}.classes"))
    links = tuple(
        Link(w.predicate(link["fact"], f"links[{n}].fact"),
             frozenset(w.classes(link["from"], f"links[{n}].from")),
             frozenset(w.classes(link["to"], f"links[{n}].to")),
             link.get("removes"))
        for n, link in enumerate(data.get("links", []))
    )
    derived = tuple(
        Rule(w.literal(rule["fact"], f"derived[{n}].fact"),
             tuple(w.literal(b, f"derived[{n}].if[{k}]") for k, b in enumerate(rule.get("if", []))))
        for n, rule in enumerate(data.get("derived", []))
    )
    predicates = {name: _predicate(name, spec, w) for name, spec in data.get("predicates", {}).items()}
    special = {
        name: tuple(PartSpec(w.classes([p["class"]], f"special_patients.{name}[{k}].class")[0], p.get("predicate"),
                             int(p.get("count", 1)), bool(p.get("on_first", False)))
                    for k, p in enumerate(parts))
        for name, parts in data.get("special_patients", {}).items()
    }
    for name, parts in special.items():
        for k, part in enumerate(parts):
            if part.predicate is not None and part.predicate not in predicates:
                raise OntologyError(f"{w.source}: special_patients.{name}[{k}].predicate: unknown predicate "
                                    f"`{part.predicate}`{did_you_mean(part.predicate, predicates)}")
    slices = {whole: SliceSpec(whole, spec["slice"], int(spec.get("max", 1))) for whole, spec in data.get("slices", {}).items()}
    for whole, spec in slices.items():
        w.classes([whole, spec.slice], f"slices.{whole}")
    agent = data.get("agent", {})
    actions = data.get("actions", {})
    for role in ("goto", "search"):
        if actions.get(role, "").lower() not in pddl.actions:
            raise OntologyError(f"{w.source}: actions.{role}: `{actions.get(role)}` is not an action of the "
                                f"domain{did_you_mean(str(actions.get(role, '')).lower(), pddl.actions)}")
    distance = data.get("distance", {})
    return DomainSpec(
        name=pddl.name, folder=folder, pddl=pddl, pddl_text=text, ontology=ontology,
        agent_object=agent.get("object", "start"), agent_type=agent.get("type", "object"),
        type_rules=tuple((r.get("affordance"), r["type"]) for r in data.get("types", [])),
        facts=facts, goto_action=actions["goto"], search_action=actions["search"],
        distance_function=distance.get("function", "distance"), per_metre=float(distance.get("per_metre", 10)),
        distance_offset=float(distance.get("offset", 1)), unknown_distance=float(distance.get("unknown", 100)),
        class_facts=class_facts, links=links, derived=derived,
        free_surfaces=w.classes(data.get("free_surfaces", []), "free_surfaces"),
        tools_per_class=int(data.get("tools_per_class", 2)),
        slices=slices, slice_predicate=data.get("slice_predicate"), predicates=predicates,
        predicate_aliases=_aliases(data.get("predicate_aliases", {}), predicates, w), special_patients=special,
    )


def _predicate(name: str, spec: dict[str, Any], w: _Where) -> PredicateSpec:
    where = f"predicates.{name}"
    return PredicateSpec(
        name=name,
        goal=tuple(w.literal(g, f"{where}.goal[{k}]") for k, g in enumerate(spec.get("goal", []))),
        tools=w.classes(spec.get("tools", []), f"{where}.tools"),
        need=tuple(w.classes(group, f"{where}.need[{k}]") for k, group in enumerate(spec.get("need", []))),
        tools_for={c: w.classes(t, f"{where}.tools_for.{c}") for c, t in spec.get("tools_for", {}).items()},
        need_for={c: tuple(w.classes(g, f"{where}.need_for.{c}") for g in groups) for c, groups in spec.get("need_for", {}).items()},
        destination=bool(spec.get("destination", False)),
        recovery_only=bool(spec.get("recovery_only", False)),
        goal_for=_goal_for(spec.get("goal_for", {}), f"{where}.goal_for", w),
    )


def _goal_for(entries: dict[str, list[str]], where: str, w: _Where) -> dict[str, tuple[LiteralTemplate, ...]]:
    """Per class or semantic class, the goal literals added for a patient of it."""
    known = {*w.ontology.classes, *w.ontology.semantic_classes}
    for name in entries:
        if name not in known:
            raise OntologyError(f"{w.source}: {where}: unknown class or semantic class `{name}`{did_you_mean(name, known)}")
    return {c: tuple(w.literal(g, f"{where}.{c}[{k}]") for k, g in enumerate(goals)) for c, goals in entries.items()}


def _aliases(aliases: dict[str, str], predicates: dict[str, PredicateSpec], w: _Where) -> dict[str, str]:
    for alias, target in aliases.items():
        if target not in predicates:
            raise OntologyError(f"{w.source}: predicate_aliases.{alias}: unknown predicate `{target}`{did_you_mean(target, predicates)}")
    return dict(aliases)
