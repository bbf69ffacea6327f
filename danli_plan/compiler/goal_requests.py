"""Pass 1, resolve goals: subgoals -> goal requests, each a list of parts over candidate classes."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from danli_plan.domain import DomainSpec, LiteralTemplate, PredicateSpec
from danli_plan.subgoal import Subgoal, check_subgoal, instance_class


@dataclass(frozen=True)
class Part:
    """`count` instances of `classes` (or the one `instance`) for which `literals` hold.

    A part with `on_first` must sit on the request's first part (the anchor): `Sandwich` is a plate
    with toast and lettuce on it.
    """

    classes: tuple[str, ...]
    literals: tuple[LiteralTemplate, ...]
    predicates: tuple[PredicateSpec, ...]
    count: int = 1
    on_first: bool = False
    instance: str | None = None


@dataclass(frozen=True)
class GoalRequest:
    subgoal: Subgoal
    parts: tuple[Part, ...]
    destination_classes: tuple[str, ...] = ()
    destination_instance: str | None = None


def resolve_goals(subgoals: list[Subgoal], domain: DomainSpec) -> list[GoalRequest]:
    """Check each subgoal, expand special patients, and merge repeats into counts (two toasts)."""
    canonical = [check_subgoal(s, domain) for s in subgoals]
    counts = Counter(canonical)
    requests = []
    for subgoal in dict.fromkeys(canonical):
        requests.append(_request(subgoal, counts[subgoal], domain))
    return requests


def _request(subgoal: Subgoal, count: int, domain: DomainSpec) -> GoalRequest:
    spec = domain.predicates[subgoal.predicate]
    ontology = domain.ontology
    if subgoal.patient in domain.special_patients and subgoal.patient not in ontology.classes:
        parts = []
        for k, p in enumerate(domain.special_patients[subgoal.patient]):
            own = domain.predicates[p.predicate] if p.predicate else None
            predicates = tuple(x for x in (own, spec if k == 0 else None) if x is not None)
            literals = tuple(dict.fromkeys(literal for x in predicates for literal in x.goal_of((p.class_name,), ontology)))
            parts.append(Part((p.class_name,), literals, predicates, p.count * (count if k == 0 else 1), p.on_first))
    else:
        instance = subgoal.patient if instance_class(subgoal.patient) else None
        classes = (instance_class(subgoal.patient),) if instance else ontology.members(subgoal.patient)
        members = tuple(c for c in classes if c)
        parts = [Part(members, spec.goal_of(members, ontology), (spec,), count, False, instance)]
    destination_classes: tuple[str, ...] = ()
    destination_instance = None
    if subgoal.destination:
        cls = instance_class(subgoal.destination)
        if cls:
            destination_classes, destination_instance = (cls,), subgoal.destination
        else:
            destination_classes = tuple(c for c in ontology.members(subgoal.destination) if ontology.affords(c, "receptacle"))
    return GoalRequest(subgoal, tuple(parts), destination_classes, destination_instance)


def relevant_classes(request: GoalRequest, domain: DomainSpec) -> dict[str, str]:
    """Class -> why it matters: patients, destinations, tools of the predicates, wholes of slices."""
    result: dict[str, str] = {}
    for part in request.parts:
        for cls in part.classes:
            result.setdefault(cls, f"patient class of `{request.subgoal}`")
            for predicate in part.predicates:
                for tool in predicate.tools_of(cls):
                    result.setdefault(tool, f"tool for {predicate.name}")
            whole = domain.whole_of(cls)
            if whole is not None:
                result.setdefault(whole.whole, f"{cls} comes from slicing a {whole.whole}")
                slicing = domain.predicates.get(domain.slice_predicate or "")
                for tool in slicing.tools_of(whole.whole) if slicing else ():
                    result.setdefault(tool, f"tool for slicing a {whole.whole}")
    for cls in request.destination_classes:
        result.setdefault(cls, f"destination of `{request.subgoal}`")
    return result


def needed_groups(request: GoalRequest, domain: DomainSpec) -> list[tuple[tuple[str, ...], str]]:
    """Groups of alternative classes of which at least one instance must exist, with the reason."""
    groups: list[tuple[tuple[str, ...], str]] = []
    for part in request.parts:
        for cls in part.classes:
            for predicate in part.predicates:
                groups += [(g, f"{predicate.name} needs a {' or '.join(g)}") for g in predicate.needs_of(cls)]
            whole = domain.whole_of(cls)
            slicing = domain.predicates.get(domain.slice_predicate or "")
            if whole is not None and slicing is not None:
                groups += [(g, f"slicing a {whole.whole} needs a {' or '.join(g)}") for g in slicing.needs_of(whole.whole)]
    if request.destination_classes and request.destination_instance is None:
        groups.append((request.destination_classes, f"the destination of `{request.subgoal}`"))
    return groups
