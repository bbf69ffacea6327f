"""Pass 5, build facts: objects with types, the initial state (states, parents, class facts, links,
derived facts) and the distances that Goto costs."""

from __future__ import annotations

import math
from itertools import product

from danli_plan.compiler.draft import Draft
from danli_plan.compiler.goal_formula import pddl_name
from danli_plan.domain import DomainSpec, LiteralTemplate, Rule
from danli_plan.pddl.syntax import Atom
from danli_plan.world import Instance, Vector, WorldState, horizontal_distance

LINK_SLACK = 1.0
"""Metres beyond the nearest target within which the nearest target of another linked class is linked too."""


def state_atoms(instances: list[Instance], world: WorldState, domain: DomainSpec) -> set[Atom]:
    """What the world says of these instances: true physical states, parents, what is held, observed."""
    predicates = domain.pddl.predicates
    ids = {i.id for i in instances}
    parent, holding, observed = (domain.fact(r).lower() for r in ("parent", "holding", "observed"))
    atoms: set[Atom] = set()
    for instance in instances:
        name = pddl_name(instance.id)
        for state, value in instance.states.items():
            if value and state.lower() in predicates and len(predicates[state.lower()]) == 1 and state.lower() != holding:
                atoms.add(Atom(state.lower(), (name,)))
        atoms.update(Atom(parent, (name, pddl_name(p))) for p in instance.parents if p in ids)
        if instance.observed:
            atoms.add(Atom(observed, (name,)))
    if world.agent.holding in ids:
        atoms.add(Atom(holding, (pddl_name(world.agent.holding),)))
    return atoms


def build_objects(draft: Draft) -> dict[str, str]:
    domain = draft.domain
    objects = {domain.agent_object: domain.agent_type}
    objects.update((pddl_name(i.id), domain.type_of(i.class_name)) for i in draft.instances())
    return objects


def build_init(draft: Draft) -> set[Atom]:
    domain, world = draft.domain, draft.world
    instances = draft.instances()
    atoms = state_atoms(instances, world, domain) | draft.assumed
    atoms.add(Atom(domain.fact("at").lower(), (domain.agent_object,)))
    dummy = domain.fact("dummy").lower()
    atoms.update(Atom(dummy, (pddl_name(i),)) for i in draft.searchable)
    if "slice_of" in domain.facts:
        atoms.update(Atom(domain.fact("slice_of").lower(), (pddl_name(s), pddl_name(w))) for s, w in draft.slice_of.items())
    removed: set[Atom] = set()
    for link in domain.links:
        for source, target in link_pairs(link.sources, link.targets, instances):
            atoms.add(Atom(link.fact.lower(), (pddl_name(source.id), pddl_name(target.id))))
            if link.removes:
                removed.add(Atom(link.removes.lower(), (pddl_name(target.id),)))
    for fact, classes in domain.class_facts.items():
        atoms.update(Atom(fact.lower(), (pddl_name(i.id),)) for i in instances if i.class_name in classes)
    atoms -= removed
    if "compatible" in domain.facts:
        compatible = domain.fact("compatible").lower()
        receptacles = [i for i in instances if domain.ontology.affords(i.class_name, "receptacle")]
        for item in instances:
            allowed = domain.ontology.classes[item.class_name].receptacles
            atoms.update(Atom(compatible, (pddl_name(item.id), pddl_name(r.id)))
                         for r in receptacles if r.class_name in allowed and r.id != item.id)
    return derive_all(domain.derived, atoms, [pddl_name(i.id) for i in instances])


def derive_all(rules: tuple[Rule, ...], atoms: set[Atom], objects: list[str]) -> set[Atom]:
    """Apply the rules in order until nothing new is derived, so that a rule may use what it derives
    (blocked inside something blocked); a negated literal sees the atoms derived so far."""
    while True:
        index: dict[str, list[tuple[str, ...]]] = {}
        for atom in atoms:
            index.setdefault(atom.predicate, []).append(atom.args)
        new = set().union(*(derive(rule, atoms, objects, index) for rule in rules)) - atoms if rules else set()
        if not new:
            return atoms
        atoms |= new


def link_pairs(sources: frozenset[str], targets: frozenset[str], instances: list[Instance]) -> list[tuple[Instance, Instance]]:
    """Each source with its nearest target, and with the nearest target of each other target class that is
    at most LINK_SLACK further (a faucet feeds the sink and its basin, whichever of the two a perceived box
    puts nearer); a source or targets without a position link to every target."""
    pairs = []
    candidates = [i for i in instances if i.class_name in targets]
    placed = [t for t in candidates if t.centroid is not None]
    for source in (i for i in instances if i.class_name in sources):
        origin = source.centroid
        if origin is None or not placed:
            pairs += [(source, t) for t in candidates]
            continue
        nearest: dict[str, tuple[float, Instance]] = {}
        for target in placed:
            distance = math.dist(origin, target.centroid or origin)
            if target.class_name not in nearest or distance < nearest[target.class_name][0]:
                nearest[target.class_name] = (distance, target)
        closest = min(d for d, _ in nearest.values())
        pairs += [(source, t) for d, t in sorted(nearest.values(), key=lambda e: (e[0], e[1].id)) if d <= closest + LINK_SLACK]
    return pairs


def derive(rule: Rule, atoms: set[Atom], objects: list[str], index: dict[str, list[tuple[str, ...]]]) -> set[Atom]:
    """Ground `rule` over the atoms: positive literals bind variables by matching, head variables left
    unbound range over all objects, and a negative literal holds when no binding of its own free
    variables makes it true. `index`: the atoms' arguments by predicate (`derive_all` builds it once a round)."""
    positives = [t for t in rule.body if not t.negated]
    negatives = [t for t in rule.body if t.negated]
    bindings: list[dict[str, str]] = [{}]
    for template in positives:
        bindings = [b2 for b in bindings for args in index.get(template.predicate.lower(), ())
                    if (b2 := _match(template, args, b)) is not None]
    head_free = sorted(rule.head.variables() - {v for t in positives for v in t.variables()})
    if head_free:
        bindings = [{**b, **dict(zip(head_free, combo, strict=False))} for b in bindings for combo in product(objects, repeat=len(head_free))]
    result = set()
    for binding in bindings:
        if all(not _exists(t, binding, index, atoms) for t in negatives):
            result.add(Atom(rule.head.predicate.lower(), tuple(binding.get(a, a) for a in rule.head.args)))
    return result


def _match(template: LiteralTemplate, args: tuple[str, ...], binding: dict[str, str]) -> dict[str, str] | None:
    if len(args) != len(template.args):
        return None
    result = dict(binding)
    for pattern, value in zip(template.args, args, strict=False):
        if pattern.startswith("?"):
            if result.setdefault(pattern, value) != value:
                return None
        elif pattern.lower() != value:
            return None
    return result


def _exists(template: LiteralTemplate, binding: dict[str, str], index: dict[str, list[tuple[str, ...]]], atoms: set[Atom]) -> bool:
    if all(a in binding for a in template.args if a.startswith("?")):  # one look-up rather than a match per atom
        return Atom(template.predicate.lower(), tuple(binding[a] if a.startswith("?") else a.lower() for a in template.args)) in atoms
    return any(_match(template, args, binding) is not None for args in index.get(template.predicate.lower(), ()))


def build_distances(draft: Draft) -> dict[Atom, float]:
    """Goto costs between every pair of objects (a full matrix, so every engine sees them defined):
    decimetres on the floor, rounded, plus an offset; `unknown` where a position is not known
    (dummies), so real instances are preferred."""
    domain = draft.domain
    by_id = draft.by_id()
    positions: dict[str, Vector | None] = {domain.agent_object: draft.world.agent.position}
    for instance in draft.instances():
        source = by_id.get(draft.slice_of.get(instance.id, ""), instance)
        positions[pddl_name(instance.id)] = source.centroid
    function = domain.distance_function.lower()
    result: dict[Atom, float] = {}
    for a, pa in positions.items():
        for b, pb in positions.items():
            if a == b:
                value = 0.0
            elif pa is None or pb is None:
                value = domain.unknown_distance
            else:
                value = round(horizontal_distance(pa, pb) * domain.per_metre) + domain.distance_offset
            result[Atom(function, (a, b))] = float(value)
    return result
