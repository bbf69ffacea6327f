"""Pass 2, relevance pruning: keep the instances a subgoal can need and drop the rest.

Kept: instances of patient and destination classes, the nearest `tools_per_class` instances of each
tool class (planning.json), their ancestors, the contents of
kept instances that move with them or fill a single slot, partners of links (knob and burner), the
held instance, and one free surface to put things down.
"""

from __future__ import annotations

from danli_plan.compiler.draft import Draft
from danli_plan.compiler.facts import link_pairs
from danli_plan.compiler.goal_requests import relevant_classes
from danli_plan.domain import DomainSpec


def select_relevant(draft: Draft) -> None:
    world, domain, why = draft.world, draft.domain, draft.explanation
    if not draft.prune:
        for instance in world.instances:
            why.keep(instance.id, "pruning is off")
        draft.kept = list(world.instances)
        return
    classes: dict[str, str] = {}
    named: dict[str, str] = {}
    for request in draft.requests:
        for cls, reason in relevant_classes(request, domain).items():
            classes.setdefault(cls, reason)
        for part in request.parts:
            if part.instance:
                named[part.instance] = f"patient of `{request.subgoal}`"
        if request.destination_instance:
            named[request.destination_instance] = f"destination of `{request.subgoal}`"
    patients = {c for r in draft.requests for p in r.parts for c in p.classes} | {c for r in draft.requests for c in r.destination_classes}
    frontier: list[str] = []
    tools_kept: dict[str, int] = {}
    for instance in world.nearest_first(world.instances):
        reason = named.get(instance.id) or classes.get(instance.class_name) or ""
        if not reason:
            continue
        if instance.id not in named and instance.class_name not in patients:
            if tools_kept.get(instance.class_name, 0) >= domain.tools_per_class:
                continue
            tools_kept[instance.class_name] = tools_kept.get(instance.class_name, 0) + 1
        if why.keep(instance.id, reason):
            frontier.append(instance.id)
    held = world.agent.holding
    if held and why.keep(held, "held by the agent"):
        frontier.append(held)
    _close(draft, frontier)
    _free_surface(draft)
    draft.kept = [i for i in world.instances if i.id in why.kept]
    for instance in world.instances:
        if instance.id not in why.kept:
            why.pruned[instance.id] = "no subgoal needs its class"


def _close(draft: Draft, frontier: list[str]) -> None:
    """Add ancestors, contents that matter, and link partners until nothing changes."""
    world, domain, why = draft.world, draft.domain, draft.explanation
    single_slot = domain.classes_of("single_slot")
    partners: dict[str, list[str]] = {}
    for link in domain.links:
        for source, target in link_pairs(link.sources, link.targets, list(world.instances)):
            partners.setdefault(source.id, []).append(target.id)
            partners.setdefault(target.id, []).append(source.id)
    while frontier:
        current = world.by_id[frontier.pop()]
        related: list[tuple[str, str]] = [(p, f"holds {current.id}") for p in current.parents]
        if _holdable(domain, current.class_name) or current.class_name in single_slot:
            related += [(c, f"inside {current.id}") for c in world.children.get(current.id, ())]
        related += [(p, f"linked to {current.id}") for p in partners.get(current.id, ())]
        for other, reason in related:
            if other in world.by_id and why.keep(other, reason):
                frontier.append(other)


def _free_surface(draft: Draft) -> None:
    """Keep the nearest free surface (unless one is kept already), so that the hand can always be freed;
    when something is held, one it may be put on."""
    world, domain, why = draft.world, draft.domain, draft.explanation
    surfaces = [i for i in world.instances if i.class_name in domain.free_surfaces and not i.parents]
    held = world.by_id.get(world.agent.holding or "")
    if held is not None:
        allowed = domain.ontology.classes[held.class_name].receptacles
        surfaces = [s for s in surfaces if s.class_name in allowed] or surfaces
    if not surfaces or any(s.id in why.kept for s in surfaces):
        return
    best = world.nearest_first(surfaces)[0]
    if why.keep(best.id, "a free surface to put things down"):
        _close(draft, [best.id])


def _holdable(domain: DomainSpec, class_name: str) -> bool:
    """Whether instances of the class can be held, so that their contents move with them."""
    held_type = domain.pddl.predicates[domain.fact("holding").lower()][0][1]
    return held_type in domain.pddl.ancestors(domain.type_of(class_name))

