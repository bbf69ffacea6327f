"""The goal formulas of requests over explicit candidate instances (ground, so any planner reads them).

A request is a disjunction over which candidates fill it; a count of k is a disjunction over k-subsets,
so two toasts must be two different slices.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations
from math import comb

from danli_plan.compiler.goal_requests import GoalRequest, Part
from danli_plan.domain import DomainSpec, LiteralTemplate
from danli_plan.pddl.syntax import And, Atom, Formula, Not, Or

MAX_COMBINATIONS = 2000
"""Above this many k-subsets only the first candidates (nearest first) are combined."""


def pddl_name(instance_id: str) -> str:
    return instance_id.lower()


def literal(template: LiteralTemplate, binding: dict[str, str]) -> Formula:
    atom = Atom(template.predicate.lower(), tuple(binding.get(a, pddl_name(a)) for a in template.args))
    return Not(atom) if template.negated else atom


def part_formula(part: Part, x: str, destinations: Sequence[str], objects: Sequence[str]) -> Formula:
    """The literals of `part` for instance `x`; `?d` ranges over destinations (a disjunction), any other
    variable over all objects (a conjunction: `isClear` says no object is in `?p`)."""
    fixed = [t for t in part.literals if "?d" not in t.args and not (t.variables() - {"?p"})]
    universal = [t for t in part.literals if t.variables() - {"?p", "?d"}]
    with_destination = [t for t in part.literals if "?d" in t.args]
    conjuncts: list[Formula] = [literal(t, {"?p": x}) for t in fixed]
    for t in universal:
        (var,) = t.variables() - {"?p", "?d"}
        conjuncts += [literal(t, {"?p": x, var: o}) for o in objects if o != x]
    if with_destination:
        conjuncts.append(Or(tuple(And(tuple(literal(t, {"?p": x, "?d": d}) for t in with_destination))
                                  for d in destinations if d != x)))
    return _and(conjuncts)


def subsets(candidates: Sequence[str], k: int) -> list[tuple[str, ...]]:
    """The k-subsets of the candidates, capped at MAX_COMBINATIONS (nearest candidates first)."""
    m = len(candidates)
    while m > k and comb(m, k) > MAX_COMBINATIONS:
        m -= 1
    return list(combinations(candidates[:m], k))


def anchor_formula(request: GoalRequest, anchor: str, candidates: dict[int, list[str]],
                   destinations: Sequence[str], objects: Sequence[str], parent: str) -> Formula:
    """The request's conditions on one anchor instance, with its parts sitting on it."""
    conjuncts = [part_formula(request.parts[0], anchor, destinations, objects)]
    for k, part in enumerate(request.parts[1:], start=1):
        options = []
        for group in subsets([c for c in candidates.get(k, []) if c != anchor], part.count):
            members: list[Formula] = []
            for x in group:
                members.append(part_formula(part, x, destinations, objects))
                if part.on_first:
                    members.append(Atom(parent, (x, anchor)))
            options.append(_and(members))
        conjuncts.append(Or(tuple(options)))
    return _and(conjuncts)


def request_formula(request: GoalRequest, candidates: dict[int, list[str]], destinations: Sequence[str],
                    objects: Sequence[str], parent: str) -> Formula:
    anchors = candidates.get(0, [])
    return Or(tuple(_and([anchor_formula(request, a, candidates, destinations, objects, parent) for a in group])
                    for group in subsets(anchors, request.parts[0].count)))


def _and(parts: list[Formula]) -> Formula:
    return parts[0] if len(parts) == 1 else And(tuple(parts))


def parent_predicate(domain: DomainSpec) -> str:
    return domain.fact("parent").lower()
